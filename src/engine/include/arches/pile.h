// The granular pile: N disks (of one size, or each of its own) in a box with a floor, two side walls and
// an open top, integrated with velocity Verlet in double precision.
//
// Box2D 2.4.1 (b2BroadPhase / b2DynamicTree) finds candidate pairs; grain state,
// contact history and integration belong to the pile. No Box2D type appears in
// this header.
//
// Usage:
//   arches::PileDef def;              // the paper's defaults
//   arches::Pile pile(def);
//   pile.add_grain({x, z});           // or arches::deposit_dilute(pile, seed)
//   pile.step(10000);
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "arches/box_motion.h"
#include "arches/chronology.h"
#include "arches/configuration.h"
#include "arches/contact_law.h"
#include "arches/pile_memory.h"

namespace arches {

/// Definition of a pile. Defaults are the paper's N = 512 system.
struct PileDef {
    double box_width = 12.39;       ///< L [d], inner distance between the side walls
    double grain_diameter = 1.0;    ///< d [d]
    double grain_mass = 1.0;        ///< m [m]; inertia I = m d^2 / 8 (a disk)
    double gravity_x = 0.0;         ///< horizontal gravity [g] (tilted-gravity tests)
    double gravity_z = -1.0;        ///< vertical gravity [g]
    double time_step = 1.0e-4;      ///< dt [sqrt(d/g)]
    ContactLawDef contact_law;      ///< Eqs. (1)-(2), shared by grain-grain and grain-wall contacts
    /// Largest overlap allowed before the run is declared blown up [d].
    double max_overlap = 0.1;
    /// Maximum steps-per-contact below which dt is rejected: a contact must last at
    /// least this many steps for the integration to resolve it [-].
    double min_steps_per_contact = 10.0;
    /// Every this many steps the engine re-sorts the grains in memory by position
    /// (rows of one diameter, bottom to top, then left to right), so that
    /// neighbours sit close in memory; 0 never re-sorts [steps]. Grain indices seen
    /// through the API never change. It changes the order in which contact forces
    /// are summed (so the last bits of a trajectory), not the model
    /// (docs/performance.md, "Spatial re-sort": +15% at N = 8192, none at 2048).
    int64_t reorder_interval = 10000;
    /// From this many candidate pairs on, the contact law takes the sign of F_s by
    /// a mask instead of a branch (arches::SignSelect); 0: always by the mask
    /// [pairs]. Not a model choice: both give the same bits. The default sits
    /// between N = 2048 (~5.5e3 candidates; the branch is 4-6% faster) and N = 8192
    /// (~2.2e4; the mask is 5% faster at rest and 60% during a tap), as measured in
    /// docs/performance.md ("The sign of F_s without a branch").
    int64_t sign_mask_min_pairs = 12000;
};

/// Throws InvalidParameter naming the first bad field of `def`.
void validate(const PileDef& def);

/// The time-step checks of validate() for a pile whose lightest grain has mass
/// `smallest_mass` [m]: the stiffest contact is that of two such grains (m_eff =
/// m/2 normal, m/6 tangential with rotation), and it must span
/// def.min_steps_per_contact steps. Throws InvalidParameter("time_step", ...) or
/// the damping's. validate(def) is this with def.grain_mass.
void validate_time_step(const PileDef& def, double smallest_mass);

/// Initial condition of one grain.
struct GrainInit {
    double x = 0.0, z = 0.0;             ///< [d]
    double vx = 0.0, vz = 0.0;           ///< [sqrt(gd)]
    double omega = 0.0;                  ///< [sqrt(g/d)]
    double theta = 0.0;                  ///< [rad]
    /// The grain's own diameter [d] and mass [m]; 0: the pile's grain_diameter,
    /// grain_mass. Its inertia is m d^2 / 8. A pile with any grain unlike
    /// PileDef's is polydisperse (its snapshots carry every grain's size).
    double diameter = 0.0;
    double mass = 0.0;
};

/// Aggregate diagnostics of the last completed step. Cheap: computed on request
/// from the state, never changes it.
struct PileStats {
    int32_t grains = 0;
    int32_t contacts = 0;              ///< touching contacts, grain-grain + grain-wall
    int32_t wall_contacts = 0;
    int32_t sliding_contacts = 0;      ///< at the Coulomb limit in the last step
    int32_t rattlers = 0;              ///< grains with fewer than 2 contacts
    double kinetic_energy = 0.0;       ///< total, translational + rotational [mgd]
    double kinetic_energy_non_rattlers = 0.0;  ///< same, over grains with >= 2 contacts [mgd]
    double max_speed = 0.0;            ///< [sqrt(gd)]
    double max_net_force = 0.0;        ///< over non-rattlers, incl. gravity [mg]
    double max_net_torque = 0.0;       ///< over non-rattlers [mgd]
    double max_overlap = 0.0;          ///< [d]
    int64_t births_total = 0;          ///< contact births since creation
    int64_t deaths_total = 0;          ///< contact deaths since creation
};

/// Everything needed to continue a run bit for bit (checkpoint content).
struct PileState {
    int64_t step = 0;
    double time = 0.0;
    uint64_t next_order = 0;
    int64_t births_total = 0, deaths_total = 0;
    BoxPulse pulse;
    std::vector<double> x, z, theta, vx, vz, omega;   ///< full-step values
    std::vector<double> fx, fz, torque;                ///< forces of the last evaluation
    struct AnchorBox { float lo_x, lo_z, hi_x, hi_z; };
    std::vector<AnchorBox> anchors;                    ///< tight AABB at the last broadphase insertion
    std::vector<ContactState> contacts;                ///< touching contacts with history
    /// Internal storage order (PileDef::reorder_interval): slot k holds grain
    /// storage_order[k]. Empty means the identity (states saved before it existed).
    std::vector<int32_t> storage_order;
    /// Per-grain diameters [d] and masses [m] of a polydisperse pile, by grain
    /// index; both empty: every grain the pile's grain_diameter and grain_mass.
    std::vector<double> diameters, masses;
};

/// The broadphase anchor of a grain of radius `radius` [d] centred at (x, z) [d]:
/// its tight box rounded outwards to float, so that it contains the disk. What
/// Pile::add_grain stores and PileState::anchors holds; for a PileState built by
/// hand (place_configuration in arches/scene.h).
PileState::AnchorBox anchor_box(double x, double z, double radius);

class Pile {
public:
    explicit Pile(const PileDef& def);
    ~Pile();
    Pile(const Pile&) = delete;
    Pile& operator=(const Pile&) = delete;
    Pile(Pile&&) noexcept;
    Pile& operator=(Pile&&) noexcept;

    const PileDef& def() const;

    /// Adds a grain; returns its index. Must lie inside the box (throws otherwise).
    int32_t add_grain(const GrainInit& init);
    int32_t grain_count() const;

    /// Advances `steps` time steps.
    void step(int64_t steps = 1);

    /// The box trajectory; the pulse's start time is absolute. The box's position
    /// and exact velocity enter the wall contacts at every step.
    void set_box_pulse(const BoxPulse& pulse);
    const BoxPulse& box_pulse() const;

    int64_t step_count() const;
    double time() const;

    GrainState grain(int32_t i) const;
    /// Net force [mg] and torque [mgd] on grain i from the last force evaluation.
    void net_force(int32_t i, double& fx, double& fz, double& torque) const;
    /// Number of touching contacts of grain i (grains and walls).
    int32_t contact_count(int32_t i) const;

    /// Full read-only snapshot.
    Configuration configuration() const;
    /// Touching contacts of grain i, oldest first (formation order).
    std::vector<ContactState> contacts_in_formation_order(int32_t i) const;
    PileStats stats() const;

    /// Observer of contact births and deaths (not owned; nullptr to detach). It is
    /// called inside step(); a snapshot taken there shows the contact forces F_n, F_t
    /// stored by the last step of the previous step() call (only that step stores them).
    void set_contact_observer(ContactObserver* observer);

    /// 64-bit hash of the complete dynamical state (positions, velocities,
    /// angles, forces, contact histories and formation order).
    uint64_t state_hash() const;

    PileState save_state() const;
    /// Replaces the pile's state; the continuation is bit-identical to the run
    /// that saved it.
    void restore_state(const PileState& state);

    /// Candidate pairs currently tracked by the broadphase (diagnostics).
    int32_t candidate_pair_count() const;
    /// The candidate list's layout invariants checked (diagnostics, O(pairs)): "" if
    /// they hold, else the first that fails. A debug build (no NDEBUG) also checks
    /// them after every update of the list and throws std::logic_error on a failure.
    std::string validate_candidate_list() const;
    /// Broadphase re-insertions since creation (diagnostics).
    int64_t broadphase_moves() const;
    /// Allocated bytes of the pile's containers, by group (src/engine/include/arches/pile_memory.h).
    PileMemory memory_usage() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace arches
