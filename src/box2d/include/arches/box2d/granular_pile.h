// A granular pile living inside an application's b2World (Box2D 2.4.1).
//
// The application keeps its world and its own bodies; the pile adds grain bodies
// (one circle fixture each) and, optionally, law-driven walls. It installs itself
// as the world's b2ContactListener:
//   - grain-grain and grain-wall contacts: BeginContact / EndContact feed the
//     contact registry and the chronology (ContactObserver); PreSolve disables
//     Box2D's solver for the contact (every step: Box2D re-enables contacts at
//     each update) and applies the spring-dashpot force of arches::evaluate_contact
//     with b2Body::ApplyForce / ApplyTorque;
//   - every other contact (a grain and an application body, or two application
//     bodies) keeps Box2D's own solver and is forwarded to the application's
//     listener, if any (set_application_listener).
//
// Forces applied in PreSolve act in the same b2World::Step: Step runs the
// contact update (PreSolve) before it integrates, so the law sees the positions
// and velocities at the start of the step and the integration is Box2D's
// symplectic Euler (v += F/m dt, then x += v dt). See docs/embedding.md.
//
// Requirements this class enforces (a violation corrupts the granular contacts):
// continuous physics off (set by the constructor: a TOI sub-step would update
// the contacts a second time in the step and integrate their history twice),
// automatic clearing of forces on, grains never sleep, grains are not bullets,
// law-driven walls are edges (their skin radius is part of the wall surface).
//
// Usage:
//   b2World world(b2Vec2(0.0f, -1.0f));
//   arches::box2d::GranularPile pile(&world, {});
//   pile.add_box({});                 // floor and side walls of the paper
//   pile.add_grain({x, z});
//   pile.step();                      // instead of world.Step(...)
//   arches::Configuration c = pile.configuration();
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "arches/box2d/game_loop.h"
#include "arches/box2d/granular_def.h"
#include "arches/box_motion.h"
#include "arches/chronology.h"
#include "arches/configuration.h"

class b2World;
class b2Body;
class b2Fixture;
class b2ContactListener;

namespace arches::box2d {

/// Cheap aggregate diagnostics computed on request from the bodies.
struct GranularStats {
    int32_t grains = 0;
    int32_t contacts = 0;           ///< touching law-driven contacts (grain-grain + grain-wall)
    int32_t wall_contacts = 0;
    int32_t sliding_contacts = 0;
    double kinetic_energy = 0.0;    ///< grains only, translational + rotational [mgd]
    double max_speed = 0.0;         ///< [sqrt(gd)]
    double max_overlap = 0.0;       ///< [d]
    int64_t births_total = 0;
    int64_t deaths_total = 0;
};

class GranularPile {
public:
    /// `world` is not owned and must outlive the pile. Turns continuous physics off.
    GranularPile(b2World* world, const GranularDef& def);
    ~GranularPile();
    GranularPile(const GranularPile&) = delete;
    GranularPile& operator=(const GranularPile&) = delete;

    const GranularDef& def() const;
    b2World* world() const;

    /// The paper's box on a new kinematic body; returns it. At most one box.
    b2Body* add_box(const BoxDef& box);
    /// Makes an application's edge fixture a law-driven wall with id `wall_id`
    /// (< 0, unique; kFloor/kLeftWall/kRightWall are taken by add_box).
    void add_wall(b2Fixture* edge_fixture, int32_t wall_id);

    /// Adds a grain body; returns its index (ids in contacts and configurations).
    int32_t add_grain(const GrainDef& grain);
    /// Adds the grains of a saved configuration (e.g. one written by a run of the
    /// double-precision engine) and keeps the histories of its contacts: a
    /// contact that Box2D reports as touching in the first step keeps its zeta
    /// and formation order. The pile must be empty. The box floor is expected at z = 0.
    /// step_count() goes on from config.step and time() from config.time (if > 0;
    /// else config.step times the pile's dt), so a configuration made at another dt
    /// keeps its time.
    void add_configuration(const Configuration& config);
    /// Removes grain i (between steps): its contacts end (End events), and the
    /// last grain takes index i, its contacts reported as ended under the old
    /// index and begun under the new one (new formation numbers, tangential
    /// springs kept). Indices above i other than the last are unchanged.
    void remove_grain(int32_t i);
    int32_t grain_count() const;
    b2Body* grain_body(int32_t i) const;
    /// Grain index of a body, or -1 if it is not a grain of this pile.
    int32_t grain_index(const b2Body* body) const;

    /// Box trajectory (absolute start time); the box body follows it exactly:
    /// its velocity is set before each step so that its position lands on z(t + dt).
    void set_box_pulse(const BoxPulse& pulse);

    /// Switches the live pile to another contact law between steps (a preset
    /// slider: paper_preset(), soft_preset(), granular_from_preset(...)): adopts
    /// law.contact_law, law.time_step and law.max_overlap and keeps everything
    /// else (bodies, contact histories and formation order, iterations, the
    /// sub-step cap). time() goes on from its value: later steps add the new dt.
    /// The accumulator's fraction of a sub-step (< one old dt) is dropped. Throws
    /// InvalidParameter, changing nothing, if law's grain_diameter or grain_mass
    /// differs from the pile's, if the pile's def with the new law fails
    /// validate(GranularDef) (e.g. dt too large for the contact), or inside Step.
    void set_contact_law(const GranularDef& law);

    /// One b2World::Step of def().time_step, with the checks listed above.
    void step(int64_t steps = 1);
    int64_t step_count() const;
    double time() const;

    /// Game loop (arches/box2d/game_loop.h): frame_dt [time] of the application's
    /// frame, taken as whole sub-steps of def().time_step, at most
    /// def().max_substeps_per_frame of them. Same checks as step(), plus the
    /// positions and angles before the frame's last sub-step for fill_positions.
    FrameReport advance(double frame_dt);
    int64_t dropped_steps_total() const;

    /// Bulk buffers for rendering, index i = grain i, written to caller-owned
    /// arrays: xz[2i], xz[2i+1] (2 grain_count() floats) [length]; angle[i] [rad];
    /// each prev + alpha (curr - prev) over the last sub-step of the last advance
    /// (alpha = 1: the current state; a grain added since: its current state).
    void fill_positions(float* xz, double alpha = 1.0) const;
    void fill_angles(float* angle, double alpha = 1.0) const;
    enum class GrainScalar {
        Speed,        ///< |v| [velocity]
        StressTrace,  ///< Tr sigma of arches/stress.h (grain_stresses of configuration()) [force/length]
        ArchId        ///< index of the grain's arch (find_arches of configuration()), -1 in none [-]
    };
    /// grain_count() floats; StressTrace and ArchId build a configuration()
    /// and run the analysis (O(contacts log contacts)): call them per frame, not per sub-step.
    void fill_scalars(GrainScalar scalar, float* out) const;

    /// Receives Box2D callbacks for contacts that are not law-driven (not owned).
    void set_application_listener(b2ContactListener* listener);
    /// Receives granular contact births and deaths (not owned; nullptr detaches).
    void set_contact_observer(ContactObserver* observer);

    /// Snapshot in the conventions of arches/configuration.h (positions widened
    /// from float). Contacts with application bodies are not in it.
    Configuration configuration() const;
    GranularStats stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace arches::box2d
