// The fast path of the b2World embedding (issue 17 part 2): grains stepped in
// double precision beside the application's b2World, which stays the world of
// its rigid bodies.
//
// A GrainField is not a set of b2Bodies. Its grains are the engine's: an
// arches::GrainKernel (arches/grain_kernel.h) holds them (the engine's grain store:
// double x, z, theta, v, omega, force, torque), integrates them by the engine's
// scheme (velocity Verlet: half kick, drift, forces, half kick), finds their
// neighbours with the engine's b2BroadPhase and candidate list (fat AABBs whose
// margin is GrainFieldDef::fat_margin grain diameters: the tree works in its own
// length unit, so Box2D's fixed b2_aabbExtension is that margin in a world of metres
// too) and computes the grain-grain contacts in the engine's pair loop (SSE2/AVX
// lanes). The grain-fixture contacts are the field's own. Every contact,
// grain-grain or grain-fixture, goes through arches::evaluate_contact (one law,
// with tangential history) and the kinematics of arches/contact_kinematics.h.
//
// The application's bodies: every fixture of the world (circle, polygon, edge,
// chain through its child edges; not sensors; filtered by GrainFieldDef's filter
// against the fixture's b2Filter as Box2D filters its own pairs) touches grains
// through the same law. A fixture's surface is Box2D's: its core shape grown by
// b2Shape::m_radius (polygons carry b2_polygonRadius of skin). One-sided edges
// (chains' children) act only on their right side and leave a shared vertex to
// one edge, by Box2D's own rule in b2CollideEdgeAndCircle, so a grain at a chain
// corner gets one contact, not two. The reaction acts on the b2Body at the
// contact point (a force and its torque about the body's centre of mass).
//
// Coupling order, one coupling step of T = K dt (K = GrainFieldDef::
// substeps_per_body_step, dt the grains' step):
//   1. the bodies' poses and velocities are read from the world;
//   2. K grain steps; in step k (1..K) a body is at its pose extrapolated to
//      t0 + k dt with its velocity held (c = c0 + v k dt, angle = a0 + w k dt);
//      each grain-fixture force F on a grain adds -F dt to the body's linear
//      impulse and -(p - c) x F dt to its angular impulse;
//   3. each dynamic body gets ApplyForceToCenter(J / T) and ApplyTorque(L / T);
//   4. b2World::Step(T, velocity_iterations, position_iterations): the bodies
//      move, collide with each other and with joints as usual, under Box2D.
// The bodies are therefore integrated by Box2D's symplectic Euler at T, with the
// grains' force of the interval: stable while a body's contact frequency
// omega_b = sqrt(sum of k_n of its grain contacts / M) has omega_b T < 2
// (docs/embedding.md, "The fast path"). K = 1, the default, couples every step.
//
// Usage (reduced units or metres, as GranularPile):
//   b2World world(b2Vec2(0.0f, -9.81f));
//   ... the application's bodies, a static ground with an edge chain ...
//   arches::box2d::GrainField field(&world, {to_si(game_preset(), units)});  // or soft_preset()
//   field.add_grain({x, z});
//   while (running) {
//       const FrameReport r = field.advance(frame_seconds);  // grains and world
//       field.fill_positions(xz.data(), r.alpha);
//   }
// The application must not call world.Step itself while the field is live: the
// field's advance() steps the world (a direct Step moves the bodies without the
// grains' reaction, and leaves the grains behind). The field's next step() or
// advance() after such a Step throws InvalidParameter("b2World::Step", ...), once.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "arches/box2d/game_loop.h"
#include "arches/box2d/granular_def.h"
#include "arches/box2d/granular_pile.h"
#include "arches/box_motion.h"
#include "arches/chronology.h"
#include "arches/configuration.h"

class b2World;
class b2Body;
class b2Fixture;

namespace arches::box2d {

/// Ids of grain-fixture contacts in ContactEvent::j and ContactState::j:
/// kFirstFixtureContact - k for the field's k-th fixture child (numbered as the field
/// first meets them); arches/configuration.h's body ids (is_body_contact).
constexpr int32_t kFirstFixtureContact = kFirstBodyContact;

/// Which surface of a polygon or an edge the grains touch.
enum class FixtureSurface {
    /// Box2D's: the core shape grown by b2_polygonRadius (0.01 length units), the
    /// surface Box2D's own bodies collide with, so grains and rigid bodies rest at the
    /// same height on it. In a world of metres a grain rests 1 cm above the drawn line.
    Box2D,
    /// The drawn outline: the core shape alone (polygon vertices, edge segment), as a
    /// renderer draws it. Circles are the same either way (their radius is their skin).
    Drawn
};

/// Sleeping grains (off by default; docs/embedding.md "Sleeping"), as Box2D's bodies
/// sleep, but grain by grain instead of island by island: a pile is one island
/// (every grain touches its neighbours), so Box2D's rule would keep all of it awake
/// while anything on it moves. A grain falls asleep when its speed and its rim speed
/// |omega| d/2 have stayed below `speed` for `time`: it stops (velocity zero), is not
/// integrated, and its contacts with other sleeping grains are not evaluated (both
/// are at rest, so their force is constant). Its contacts with awake grains and with
/// the application's fixtures are evaluated as always, so a body resting on a
/// sleeping pile keeps its support and the floor keeps carrying the pile. It wakes,
/// at rest, when one of its contacts (grain or fixture) begins or ends, when a grain
/// it touches moves faster than `wake_speed`, when a fixture it touches moves at the
/// contact faster than `wake_speed` (or its overlap changes by more than wake_speed
/// dt in a step: a teleported body), and on wake_grains(), remove_grain of a grain
/// it touches, forget_body of a body it touches and set_contact_law. What it
/// changes: a load that grows slower than the wake rules see (a grain or body
/// pressing at less than wake_speed) is carried by sleeping grains as by grains
/// fixed in place, so a sleeping pile does not creep; a body that keeps pushing
/// that slowly squeezes them until the max_overlap guard throws, so call
/// wake_grains() when such a move starts (a slow platform or piston). Speeds in
/// sqrt(|g| d), times in sqrt(d / |g|), with g the world's gravity when the field is
/// made (so a world in metres with 5 cm grains sleeps a grain slower than 7 mm/s
/// for 0.71 s, about Box2D's b2_linearSleepTolerance of 1 cm/s and b2_timeToSleep
/// of 0.5 s).
struct GrainSleepDef {
    bool enabled = false;
    double speed = 0.01;       ///< a grain slower than this may fall asleep [sqrt(|g| d)], > 0
    double time = 10.0;        ///< ... once it has been so for this long [sqrt(d / |g|)], > 0
    double wake_speed = 0.02;  ///< a partner faster than this wakes it [sqrt(|g| d)], >= speed
    /// A fixture contact whose normal force has changed by more than this since its
    /// grain fell asleep wakes the grain [its own weight m |g|], > 0: a body pressing
    /// slower than wake_speed (a slow piston) is seen before it squeezes the grains.
    double wake_force = 0.25;
};

struct GrainFieldDef {
    /// The law, the grains' d and m, dt, max_overlap, the world's solver iterations,
    /// the sub-step cap of advance(); validated as for GranularPile.
    GranularDef granular;
    /// K: grain steps per b2World::Step [-]; the world steps at K dt.
    int32_t substeps_per_body_step = 1;
    /// Margin of the grains' fat AABBs, in grain diameters [d]: a grain is re-inserted
    /// in the broadphase when it has moved this far; pairs closer than twice this
    /// are candidates. (The tree's length unit is set so that Box2D's fixed
    /// b2_aabbExtension is this margin.)
    double fat_margin = 0.1;
    /// Motion-predictive fat boxes, Box2D's prediction (b2DynamicTree::MoveProxy's
    /// displacement) for the grains: a re-inserted grain's fat box reaches further on
    /// the side it moves towards, by this many grain steps of its motion (|v| dt
    /// motion_lead_steps per axis) [grain steps, in [0, 1e6]]. A grain that keeps
    /// moving one way (a collapsing lattice, a pile flowing under a body) is then
    /// re-inserted less often. 0 (the default): the fixed margin alone. The physics
    /// does not depend on it (the candidates are a superset of the contacts either
    /// way): trajectories keep their bits.
    double motion_lead_steps = 0.0;
    /// The lead's cap per axis, in grain diameters [d], > 0: a grain in flight does not
    /// get a fat box across the world.
    double motion_lead_cap = 0.5;
    /// The grains' collision filter, tested against each fixture's b2Filter with
    /// Box2D's rule (group index, then category and mask bits).
    uint16_t category_bits = 0x0001;
    uint16_t mask_bits = 0xFFFF;
    int16_t group_index = 0;
    /// configuration() lists the grain-fixture contacts after the grain-grain ones (j a
    /// body id, kFirstFixtureContact - k), so the analysis (supports, arches, stress,
    /// fill_scalars' ArchId and StressTrace) sees a grain held by a body as supported.
    /// false: grain-grain contacts only (body_contacts() has the others).
    bool fixture_contacts_in_configuration = true;
    /// The surface of polygons and edges the grains touch (FixtureSurface).
    FixtureSurface fixture_surface = FixtureSurface::Box2D;
    /// Sleeping grains (GrainSleepDef): off by default, as it changes the physics.
    /// Needs a world with gravity (its speeds are in sqrt(|g| d)).
    GrainSleepDef sleep;
};

/// Throws InvalidParameter naming the first bad field.
void validate(const GrainFieldDef& def);

/// One grain-fixture contact, in the conventions of arches/configuration.h with
/// the fixture in place of grain j.
struct BodyContact {
    int32_t grain = 0;
    const b2Fixture* fixture = nullptr;
    int32_t child = 0;          ///< child index of the fixture (a chain's edge) [-]
    int32_t id = 0;             ///< its ContactEvent::j (kFirstFixtureContact - k)
    double nx = 0.0, nz = 0.0;  ///< unit normal from the grain towards the fixture [-]
    double px = 0.0, pz = 0.0;  ///< contact point [length]
    double overlap = 0.0;       ///< [length]
    double zeta = 0.0;          ///< tangential spring [length]
    double normal_force = 0.0, tangential_force = 0.0;  ///< on the grain, as ContactState [force]
    bool sliding = false;
    int64_t formed_step = 0;
    uint64_t formed_order = 0;
};

class GrainField {
public:
    /// `world` is not owned and must outlive the field; the field adds one body to it, a
    /// kinematic sentinel without fixtures that reports a b2World::Step not made by the field.
    GrainField(b2World* world, const GrainFieldDef& def);
    ~GrainField();
    GrainField(const GrainField&) = delete;
    GrainField& operator=(const GrainField&) = delete;

    const GrainFieldDef& def() const;
    b2World* world() const;

    /// Adds a grain (between steps); returns its index.
    int32_t add_grain(const GrainDef& grain);
    /// Adds the grains of a saved configuration, shifted by (dx, dz) [length]: a
    /// run's configurations.bin frame, a dump, or another field's configuration(),
    /// in the field's units (a run's are d, m and sqrt(d/g): a world in metres scales
    /// them first). The field must be empty. Each grain keeps its position,
    /// velocity, angle, diameter and mass (the configuration's d and m if it has no
    /// per-grain ones). Its grain-grain contacts keep their tangential springs,
    /// forces and formation order, and so do its grain-fixture contacts (j a body id)
    /// whose fixture child has the same id here and touches the grain now: a world
    /// built in the same order as the one that saved it gives the same ids. The
    /// paper box's wall contacts (j = -1, -2, -3) keep theirs too, as the contacts with
    /// the fixture child that touches the grain now along the saved normal (within
    /// 2.6 degrees): the application's wall in the box wall's place. The other
    /// contacts begin afresh in the first step. Each grain's first half kick takes its weight plus
    /// the restored contacts' forces, so a saved pile at rest starts at rest. The
    /// restored contacts are reported as births now, in formation order (step
    /// config.step); step_count() goes on from config.step and time() from
    /// config.time (if > 0; else config.step dt). Throws InvalidParameter naming the
    /// part: a field with grains, per-grain sizes of the wrong length, a contact out
    /// of range or between grains that cannot touch.
    void add_configuration(const Configuration& config, double dx = 0.0, double dz = 0.0);
    /// Removes grain i (between steps; not from an observer): its contacts end (End
    /// events, in formation order), and the last grain takes index i, its contacts
    /// reported as ended under the old index and begun under the new one (new
    /// formation numbers, tangential springs kept), as GranularPile::remove_grain.
    void remove_grain(int32_t i);
    int32_t grain_count() const;
    /// Whether a disk centred at (x, z) of the radius [length] overlaps a grain.
    bool overlaps_grain(double x, double z, double radius) const;
    /// Grain i in the conventions of arches/configuration.h (SI in a world of metres).
    GrainState grain(int32_t i) const;
    /// Grain i's diameter [length] and mass [mass] (its own, for grains added with
    /// other sizes; else the def's). Both throw InvalidParameter for a bad index.
    double grain_diameter(int32_t i) const;
    double grain_mass(int32_t i) const;

    /// Switches the live field to another law between steps (as GranularPile's:
    /// adopt_law of granular_def.h): contacts, histories, formation order and time
    /// kept; the accumulator's fraction of a coupling step dropped. Throws
    /// InvalidParameter, changing nothing, on a refused law.
    void set_contact_law(const GranularDef& law);

    /// Taps: drives a kinematic body (the application's container) along a box
    /// pulse (arches/box_motion.h, e.g. BoxPulse::tap(Gamma, time() + 0.1)). Before
    /// every world step the field sets the body's vertical velocity so that it ends
    /// the step at z0 + z(t), z0 its height now minus z(time()); the grains see that
    /// velocity through the step, as they see any body's. After the pulse the body
    /// is held at z0. Its horizontal velocity and its rotation are the
    /// application's. Another call replaces the body's pulse; BoxPulse{} holds it at
    /// rest. The body must stay in the world while it is driven, or be released
    /// with clear_body_pulse first. Throws InvalidParameter for a body that is not
    /// kinematic (a dynamic one is moved by its forces, a static one never) or a
    /// pulse that is not finite.
    void set_body_pulse(b2Body* body, const BoxPulse& pulse);
    void clear_body_pulse(b2Body* body);

    /// Call before b2World::DestroyBody of a body the grains may touch (between
    /// steps): its grain contacts end now (End events), its fixtures' ids are
    /// retired, and its pulse and reaction are dropped. Box2D reuses a destroyed
    /// body's memory for the next one it creates, and the field knows fixtures by
    /// address: a body created before the field's next step could otherwise take
    /// over the old one's contacts and tangential springs. (Without the call, a
    /// body destroyed and not replaced before the next step is noticed there: its
    /// contacts end in that step.) Throws InvalidParameter for nullptr, a body of
    /// another world, or a call inside b2World::Step.
    void forget_body(const b2Body* body);

    /// `couplings` coupling steps: K grain steps and one b2World::Step each.
    void step(int64_t couplings = 1);
    /// Grain steps taken, and their time [time].
    int64_t step_count() const;
    double time() const;

    /// Game loop: frame_dt [time] as whole coupling steps of K dt (FrameClock), at
    /// most def().granular.max_substeps_per_frame of them; the positions before the
    /// frame's last grain step are kept for fill_positions' alpha (alpha is the
    /// fraction of a coupling step).
    FrameReport advance(double frame_dt);
    int64_t dropped_steps_total() const;

    /// Bulk buffers, index i = grain i, as GranularPile's: 2N floats, N floats.
    void fill_positions(float* xz, double alpha = 1.0) const;
    void fill_angles(float* angle, double alpha = 1.0) const;
    /// N floats: each grain's diameter [length] (a renderer's disk sizes; the same
    /// for all unless grains of other sizes were added).
    void fill_diameters(float* diameter) const;
    /// Speed, StressTrace (of configuration()) or ArchId (find_arches of configuration()).
    void fill_scalars(GranularPile::GrainScalar scalar, float* out) const;

    /// Receives every contact birth and death, grain-grain and grain-fixture, in
    /// formation order within a step (pairs by (i, j), then fixture contacts by
    /// (fixture id, grain)). Called from inside step(): it must not call back.
    void set_contact_observer(ContactObserver* observer);

    /// Grains, grain-grain contacts (ordered by (i, j)) and, with
    /// GrainFieldDef::fixture_contacts_in_configuration, the grain-fixture contacts
    /// (by (fixture id, grain), j = the id). box_width and box_z are 0.
    Configuration configuration() const;
    /// The touching grain-fixture contacts, by (fixture id, grain).
    std::vector<BodyContact> body_contacts() const;
    /// The grains' force on `body` over the last coupling step, its mean [force],
    /// and the torque about its centre of mass [force length]; zeros for a body
    /// the grains did not touch.
    void body_reaction(const b2Body* body, double& fx, double& fz, double& torque) const;
    /// Contacts counts include grain-fixture contacts (wall_contacts).
    GranularStats stats() const;
    /// Sleeping (GrainFieldDef::sleep): whether grain i sleeps, how many do, and how
    /// many times grains fell asleep and woke since the field was made (0 with
    /// sleeping off).
    bool grain_asleep(int32_t i) const;
    int32_t asleep_count() const;
    int64_t sleeps_total() const;
    int64_t wakes_total() const;
    /// Wakes every grain (between steps): they start at rest.
    void wake_grains();

    /// The grains' re-insertions into their broadphase since the field was made (each
    /// a fat box left by its tight box: what GrainFieldDef::fat_margin and
    /// motion_lead_steps trade against candidates).
    int64_t broadphase_moves() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace arches::box2d
