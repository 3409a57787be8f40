// The viewer's live pile on the fast path (--path field): the grains in an
// arches::box2d::GrainField (stepped by the engine's own double-precision
// machinery beside the b2World, grain_field.h), the box a kinematic b2Body with a
// chain U that set_body_pulse taps, the dropped boxes dynamic b2Bodies that the
// grains carry. Reduced units (d = m = g = 1) as the pile path, so the view and the
// mouse are the same; a 1/60 s frame of a world of 5 cm grains is
// kGameFrameTime = 0.2335 sqrt(d/g), the game preset's 25.4 steps.
//
// A fresh pile: the N grains on a triangular lattice of pitch 1.05 d (each site
// shifted by up to 0.01 d and given a velocity of up to 0.05 sqrt(gd) per
// component, from the seed), so no two overlap, then settled in the field itself
// with the live law for FieldDef::presettle_time. The lattice is ~15 % taller than
// the settled pile (its pitch, and a row or so less per wall gap), so the top
// falls ~5 d: 10 time units of the game preset settle it to ~1e-3 m g d a grain
// (N = 600; the start of 20 000 is then ~1100 steps, seconds). A dilute start
// (packing 0.35, the pile path's) would drop the top ~50 d, and the impacts at
// ~10 sqrt(gd) would hit the game preset's 0.25 d overlap guard.
//
// Mouse drag: boxes through the b2MouseJoint of mouse_drag.h. A grain is not a
// b2Body; grabbing one takes it out of the field (remove_grain) and puts a dynamic
// b2Body disk of its diameter, mass and velocity in its place, which the joint
// pulls and which touches the grains through the same law (a circle fixture); on
// release the disk becomes a grain again (add_grain, with its velocity). Its
// contacts' tangential springs restart at each change.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "arches/box2d/grain_field.h"
#include "arches/box2d/presets.h"
#include "live_scene.h"
#include "mouse_drag.h"
#include "pile_view.h"

namespace arches::viewer {

/// 1/60 s for 5 cm grains under 9.81 m/s^2, in time units sqrt(d/g) [-].
inline double game_frame_time() { return (1.0 / 60.0) / box2d::WorldUnits{}.time(); }

/// L of the fast path's box for N grains: 12.39 d at N = 512, the paper's depth
/// kept as N grows (docs/embedding.md's bench scene) [d].
inline double field_box_width(int32_t grains) { return 12.39 * grains / 512.0; }

/// The fast path's default law: game_preset() in reduced units, made once (a call
/// in the member initialiser would build a GamePresetDef temporary in every inlined
/// FieldDef(), which GCC 12 reports as a dangling pointer).
const box2d::GranularDef& default_field_law();

struct FieldDef {
    int32_t grains = 5000;         ///< N [-], >= 1
    double box_width = 0.0;        ///< L [d]; 0: field_box_width(grains). At least 3 d
    uint64_t seed = 1;             ///< the lattice's shifts and velocities
    double presettle_time = 10.0;  ///< settling in the field before the first frame [sqrt(d/g)], >= 0
    box2d::GranularDef law = default_field_law();  ///< reduced units
    /// The grains' fat-AABB margin [d]: 0.15 was the fastest for the game preset
    /// (docs/embedding.md, "Real time: what the fast path reaches").
    double fat_margin = 0.15;
    /// Motion-predictive fat boxes (GrainFieldDef::motion_lead_steps) [grain steps]:
    /// 60 halved the game preset's cost while a 20 000-grain pile collapses, and the
    /// physics keeps its bits whatever the value (docs/embedding.md).
    double motion_lead_steps = 60.0;
    /// Sleeping grains (GrainFieldDef::sleep; the viewer's --sleep): off by default,
    /// as in the library, because it changes the physics.
    box2d::GrainSleepDef sleep;
    /// A saved frame to start from (the viewer's --load): its box width, grains and
    /// contacts with their springs (GrainField::add_configuration), the floor put at
    /// z = 0. grains, box_width and seed are then not used; presettle_time is.
    std::shared_ptr<const Configuration> start;
};

/// Throws InvalidParameter naming the viewer's option (--grains, --box-width,
/// --presettle, --load), its value and the allowed range.
void validate(const FieldDef& def);

class FieldScene : public LiveScene {
public:
    explicit FieldScene(const FieldDef& def);
    ~FieldScene() override;

    const char* path() const override { return "field"; }
    void step(int64_t steps) override;
    void tap(double gamma) override;
    bool tapping() const override;
    void drop_box(double x) override;

    bool grab(b2Vec2 point) override;
    void drag_to(b2Vec2 target) override { drag_.drag_to(target); }
    void release() override;
    bool dragging() const override { return drag_.active(); }

    void set_contact_law(const box2d::GranularDef& law) override { field_->set_contact_law(law); }
    const box2d::GranularDef& law() const override { return field_->def().granular; }

    double time() const override { return field_->time(); }
    double box_width() const override { return width_; }
    /// From GrainField::stats() and the positions (no arches: the analysis of 20 000
    /// grains each frame is the colouring's, when asked for).
    SceneCounts counts() const override;
    WorldRect extent() const override;
    /// Grains from fill_positions and, for the colour, fill_scalars (Speed,
    /// StressTrace or ArchId); the arch segments and force lines of configuration()
    /// when the options ask (the viewer's default on this path: off); the
    /// container, the boxes and a dragged grain's disk from their fixtures.
    void draw(TriangleBatch& batch, const WorldToScreen& view, double wall_top, const ViewOptions& options,
              ColourScale& scale) override;

    /// For tests and the read-out.
    const box2d::GrainField& field() const { return *field_; }
    const b2Body* container() const { return container_; }
    const std::vector<b2Body*>& boxes() const { return boxes_; }
    /// Grain centres, 2N floats (x, z) [d], as of the last step.
    const std::vector<float>& positions() const { return xz_; }

private:
    void refresh_positions();
    /// The highest grain centre of the drawn positions [d]: what the view's fit and a
    /// dropped box need, without counts()' pass over the field's contacts (stats()).
    double top_z() const;
    void return_held_grain();
    b2World world_{b2Vec2(0.0f, -1.0f)};
    MouseDrag drag_{&world_};
    std::unique_ptr<box2d::GrainField> field_;
    b2Body* container_ = nullptr;  ///< kinematic, a chain U of height height_
    double width_ = 0.0, height_ = 0.0;
    std::vector<b2Body*> boxes_;
    std::vector<ScreenDisk> disks_;  ///< the grains on screen, the last draw's
    b2Body* held_ = nullptr;  ///< the disk standing in for a dragged grain
    double held_diameter_ = 0.0, held_mass_ = 0.0;  ///< the dragged grain's [d], [m]
    double tap_end_ = -1.0;
    std::vector<float> xz_, scalars_, diameters_;
};

}  // namespace arches::viewer
