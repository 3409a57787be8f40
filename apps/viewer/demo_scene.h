// The viewer's live pile: an application-style b2World with an embedded
// granular pile (arches::box2d::GranularPile) and the rigid boxes the user drops.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <string>
#include <vector>

#include "arches/box2d/granular_pile.h"
#include "arches/box2d/presets.h"
#include "arches/chronology.h"
#include "arches/configuration.h"
#include "mouse_drag.h"

namespace arches::viewer {

struct DemoDef {
    int32_t grains = 200;        ///< N of a fresh pile [-]
    double box_width = 12.39;    ///< L [d]
    uint64_t seed = 1;           ///< dilute start
    double presettle_time = 20.0;///< fresh piles settle first in the double engine, this long [sqrt(d/g)]
    box2d::GranularDef law = box2d::paper_preset();  ///< the live pile's contact law and dt
};

class DemoScene {
public:
    /// A fresh pile: dilute start, settled in the double-precision engine, then
    /// carried (with its contact histories) into the b2World.
    explicit DemoScene(const DemoDef& def);
    /// A pile from a saved configuration (e.g. a frame of a run's configurations.bin).
    DemoScene(const Configuration& saved, const box2d::GranularDef& law);

    void step(int64_t steps);
    /// Half-sine tap of intensity Gamma starting now (the paper's nu = pi/2).
    void tap(double gamma);
    bool tapping() const;
    /// A rigid box (Box2D's own solver) dropped from above the pile at x.
    void drop_box(double x);

    /// Mouse drag (mouse_drag.h) of the grain or box under `point` [d]: false if none.
    bool grab(b2Vec2 point) { return drag_.grab(point); }
    void drag_to(b2Vec2 target) { drag_.drag_to(target); }
    void release() { drag_.release(); }
    bool dragging() const { return drag_.active(); }

    /// Another contact law for the live pile (GranularPile::set_contact_law: time,
    /// contacts and bodies kept); throws InvalidParameter, changing nothing, if refused.
    void set_contact_law(const box2d::GranularDef& law) { pile_->set_contact_law(law); }
    const box2d::GranularDef& law() const { return pile_->def(); }

    const Configuration& configuration() const { return snapshot_; }
    const std::vector<b2Body*>& boxes() const { return boxes_; }
    int64_t contact_births() const { return chronology_.births(); }
    double time() const { return pile_->time(); }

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
