// The viewer's live pile on the PreSolve path (--path pile, the default): an
// application-style b2World with an embedded granular pile
// (arches::box2d::GranularPile: every grain a b2Body) and the rigid boxes the user
// drops. The fast path's scene is field_scene.h.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <string>
#include <vector>

#include "arches/box2d/granular_pile.h"
#include "arches/box2d/presets.h"
#include "arches/chronology.h"
#include "arches/configuration.h"
#include "live_scene.h"
#include "mouse_drag.h"

namespace arches::viewer {

struct DemoDef {
    int32_t grains = 200;        ///< N of a fresh pile [-]
    double box_width = 12.39;    ///< L [d]
    uint64_t seed = 1;           ///< dilute start
    double presettle_time = 20.0;///< fresh piles settle first in the double engine, this long [sqrt(d/g)]
    box2d::GranularDef law = box2d::paper_preset();  ///< the live pile's contact law and dt
};

class DemoScene : public LiveScene {
public:
    /// A fresh pile: dilute start, settled in the double-precision engine, then
    /// carried (with its contact histories) into the b2World.
    explicit DemoScene(const DemoDef& def);
    /// A pile from a saved configuration (e.g. a frame of a run's configurations.bin).
    DemoScene(const Configuration& saved, const box2d::GranularDef& law);

    const char* path() const override { return "pile"; }
    void step(int64_t steps) override;
    void tap(double gamma) override;
    bool tapping() const override;
    void drop_box(double x) override;

    /// Mouse drag (mouse_drag.h) of the grain or box under `point` [d]: false if none.
    bool grab(b2Vec2 point) override { return drag_.grab(point); }
    void drag_to(b2Vec2 target) override { drag_.drag_to(target); }
    void release() override { drag_.release(); }
    bool dragging() const override { return drag_.active(); }

    /// GranularPile::set_contact_law: time, contacts and bodies kept.
    void set_contact_law(const box2d::GranularDef& law) override { pile_->set_contact_law(law); }
    const box2d::GranularDef& law() const override { return pile_->def(); }

    const Configuration& configuration() const { return snapshot_; }
    const std::vector<b2Body*>& boxes() const { return boxes_; }
    double time() const override { return pile_->time(); }
    double box_width() const override { return snapshot_.box_width; }
    /// With the arches (find_supports and find_arches of the snapshot, every call).
    SceneCounts counts() const override;
    WorldRect extent() const override { return pile_extent(snapshot_, boxes_); }
    void draw(TriangleBatch& batch, const WorldToScreen& view, double wall_top, const ViewOptions& options,
              ColourScale& scale) override {
        draw_pile(batch, view, wall_top, snapshot_, boxes_, options, scale);
    }

private:
    void build(const Configuration& start, const box2d::GranularDef& law);
    b2World world_{b2Vec2(0.0f, -1.0f)};
    MouseDrag drag_{&world_};  // needs world_; its destructor leaves the joint (perhaps gone with a grain) to the world
    std::unique_ptr<box2d::GranularPile> pile_;
    ContactChronology chronology_{0, false};
    std::vector<b2Body*> boxes_;
    Configuration snapshot_;
    double tap_end_ = -1.0;
};

/// Reads the last frame of a LAMMPS-style dump written by a run (columns found
/// by name: x, y, vx, vy, omegaz, theta; our vertical z is the dump's y).
/// Throws InvalidParameter naming the file and what is missing.
Configuration read_dump_last_frame(const std::string& path);

}  // namespace arches::viewer
