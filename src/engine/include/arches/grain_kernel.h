// The engine's grain machinery for a host that owns the rest of the world: the
// grain store, the velocity-Verlet kick-and-drift pass (integrator.h), the
// b2BroadPhase of fat boxes with stay boxes (broadphase.h), the candidate list
// with its gap and contact index lists (candidate_list.h) and the pair force loop
// with its SSE2/AVX lanes (force_loop.h), exactly as Pile uses them, without the
// pile's box, walls, pulse, re-sorting or snapshots. box2d::GrainField steps its
// grains with it and does its grain-fixture contacts itself (issue 17 part 2).
//
// Units are the host's (a world in metres works): lengths [length], dt [time],
// forces [force]. The broadphase works in its own unit, `tree_unit` [length]:
// Box2D's fixed fat-box margin b2_aabbExtension (0.1) is 0.1 tree_unit, so a host
// in metres with 5 cm grains passes tree_unit = d to keep the pile's 0.1 d margin.
//
// Grains are stored in index order (slot = index: no re-sorting). Everything is
// deterministic: the same calls give the same bits.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "arches/contact_law.h"
#include "arches/grain_records.h"

namespace arches {

/// What the force loop reports to its host (force_loop.h's Events), i and j grain
/// indices, i < j. begin_contact: a pair starts touching (its spring already reset):
/// number it, count it, report it. end_contact: it stops (touching already cleared):
/// clear its history (zeta, fn, ft, sliding), count it, report it. overlap_fault: an
/// overlap above the max_overlap of pair_forces(), which must throw.
class KernelEvents {
public:
    virtual void begin_contact(int64_t& formed_step, uint64_t& formed_order, int32_t i, int32_t j) = 0;
    virtual void end_contact(double& zeta, double& fn, double& ft, uint8_t& sliding, uint64_t order, int32_t i,
                             int32_t j) = 0;
    [[noreturn]] virtual void overlap_fault(const char* kind, double overlap, int32_t i) = 0;

protected:
    ~KernelEvents() = default;
};

/// A grain-grain contact with its history, to restore (GrainKernel::restore_contacts):
/// i < j grain indices, zeta [length], the last stored forces fn, ft [force], the
/// sliding flag and the formation step and order.
struct KernelContact {
    int32_t i = 0, j = 0;
    double zeta = 0.0, fn = 0.0, ft = 0.0;
    bool sliding = false;
    int64_t formed_step = 0;
    uint64_t formed_order = 0;
};

class GrainKernel {
public:
    /// tree_unit [length] > 0: see the header comment. diameter [length] and mass
    /// [mass]: the grains' default shape; a grain of another shape turns the kernel
    /// polydisperse (the force loop's per-grain radii), for good.
    GrainKernel(double tree_unit, double diameter, double mass);
    ~GrainKernel();
    GrainKernel(const GrainKernel&) = delete;
    GrainKernel& operator=(const GrainKernel&) = delete;

    int32_t size() const;
    /// Adds grain size() with state g (its force fx, fz and torque tq are what its
    /// first half kick takes: the host sets its weight) and angle theta [rad].
    int32_t add(const detail::GrainDyn& g, double theta, double diameter, double mass);
    /// Removes grain i: its pairs are dropped, the last grain takes index i with its
    /// pairs (springs and formation data kept, indices renamed). The broadphase is
    /// rebuilt once, at the next query or step, whatever the number of removals.
    void remove_swap(int32_t i);

    detail::GrainDyn* dyn();
    const detail::GrainDyn* dyn() const;
    double* theta();
    const double* theta() const;
    const detail::GrainShape* shapes() const;
    bool polydisperse() const;

    /// One pass over the grains: the pending second half kick of the last step (if
    /// pending_kick), the first half kick of this one, the drift (x, z, theta) by dt
    /// [time], the force reset to the weight m (gx, gz) and the torque to zero; grains
    /// whose centre left its stay box are re-inserted in the broadphase. Throws
    /// SimulationFault naming the grain for a non-finite position.
    void kick_and_drift(double dt, double gx, double gz, bool pending_kick);
    /// The second half kick of the last step (between host steps, velocities are full-step).
    void finish_kick(double dt);
    /// The candidate list after the drift's re-insertions, then every grain-grain
    /// contact through `law` (added to the grains' forces and torques). store_forces:
    /// keep each pair's F_n, F_t in formation() (the host's last step of a call).
    void pair_forces(const ContactLawDef& law, double dt, double max_overlap, bool store_forces,
                     KernelEvents& events);

    /// Motion-predictive fat boxes (Box2D's own prediction, b2DynamicTree::MoveProxy's
    /// displacement): a grain re-inserted with velocity (vx, vz) gets a fat box that
    /// reaches further, by `steps` grain steps of its motion (vx dt steps, vz dt steps
    /// [length], each capped at `cap` [length]), on the side it moves towards. A grain
    /// that moves steadily is then re-inserted about 1 + steps / (margin / (v dt))
    /// times less often; the candidates grow a little. steps = 0 (the default): the
    /// fixed margin, the pile's. The candidates stay exactly the pairs whose fat boxes
    /// overlap, and contacts a subset of them, so the trajectories keep their bits
    /// whatever the lead. steps in [0, 1e6], cap > 0 [length].
    void set_motion_lead(double steps, double cap);
    /// Re-insertions into the broadphase since the kernel was made.
    int64_t reinsertions() const;
    /// Changes with every re-insertion, addition and removal: while it stays the
    /// same, query() of the same box gives the same grains (a host may keep them).
    uint64_t tree_version() const;
    /// Grain i's fat box in tree units (lo_x, lo_z, hi_x, hi_z): what its candidates
    /// are made of (the tests check them against every pair).
    std::array<float, 4> fat_box(int32_t i);

    /// Marks each of `contacts` touching with its history (a saved configuration
    /// loaded: box2d::GrainField::add_configuration), the candidate list made first
    /// from the grains as they are. The next pair loop continues them (no birth); one
    /// whose grains no longer touch then dies. Throws InvalidParameter naming the
    /// contact for indices out of range or not i < j, or grains whose fat boxes do
    /// not overlap (they cannot touch).
    void restore_contacts(const std::vector<KernelContact>& contacts);

    /// Sleeping (box2d::GrainField's GrainSleepDef; docs/embedding.md "Sleeping"),
    /// off until enable_sleep. A grain falls asleep when its speed |v| and its rim
    /// speed |omega| r have stayed below `speed` [length/time] for `time` [time]: its
    /// velocity is set to zero, it is not integrated, and its pairs with other
    /// sleeping grains are not evaluated (neither grain moves, so their force is
    /// constant and neither uses it). Its pairs with awake grains are evaluated as
    /// always (the awake grain feels a sleeping one as a grain at rest). It wakes
    /// (wake rules, applied by update_sleep) when one of its contacts is born or
    /// dies, when an awake grain it touches moves faster than `wake_speed` [length/
    /// time], or on request_wake. A woken grain starts at rest with no force for
    /// its next half kick (its forces were not all evaluated while it slept).
    /// speed > 0, time > 0, wake_speed >= speed, all finite.
    void enable_sleep(double speed, double time, double wake_speed);
    bool sleep_enabled() const;
    /// Wakes grain i at the next update_sleep (inside a grain step, after
    /// pair_forces: the host's contact rules). Ignored for an awake grain.
    void request_wake(int32_t i);
    /// Wakes grain i now (between grain steps). Ignored for an awake grain.
    void wake(int32_t i);
    /// Wakes every grain now (between grain steps).
    void wake_all();
    /// After a grain step's forces (the kernel's pairs and the host's contacts):
    /// the wake rules, then every awake grain's still time by dt [time] and who
    /// falls asleep. (The passes over grains visit the awake ones only; wake() zeroes
    /// a woken grain's force.)
    void update_sleep(double dt);
    bool asleep(int32_t i) const;
    int32_t asleep_count() const;
    /// Grains fallen asleep and woken since the kernel was made.
    int64_t sleeps_total() const;
    int64_t wakes_total() const;

    /// The grains whose fat boxes overlap the box [length], ascending, into out.
    void query(double lo_x, double lo_z, double hi_x, double hi_z, std::vector<int32_t>& out);

    /// The candidate pairs (holes included: i == j, never touching) sorted by (i, j),
    /// and their formation data and last stored forces, parallel.
    const std::vector<detail::Pair>& pairs() const;
    const std::vector<detail::PairFormation>& formation() const;
    detail::PairFormation* formation_data();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace arches
