// Scene builders shared by the CLI, tests, benchmarks and demos.
#pragma once

#include <cstdint>
#include <string>

#include "arches/pile.h"
#include "arches/size_distribution.h"

namespace arches {

/// A dilute, overlap-free random start: grains placed uniformly at random (by
/// random sequential addition) above the floor at a low packing fraction, with
/// small random velocities. Deterministic in `seed`. The diameters are drawn
/// from `sizes` (mean: the pile's grain_diameter) with their own Rng stream
/// derived from `seed`, so a monodisperse deposition draws the same positions
/// and velocities as one that knows no sizes; grain k gets the k-th diameter.
struct DepositionDef {
    int32_t grain_count = 512;           ///< N [-]
    double packing_fraction = 0.35;      ///< area fraction of the dilute region [-]
    double min_gap = 0.05;               ///< minimum surface gap between grains and walls [d]
    double max_speed = 0.1;              ///< each velocity component uniform in +-max_speed [sqrt(gd)]
    uint64_t seed = 1;
    SizeDistributionDef sizes;           ///< the grains' diameters (monodisperse: every one the pile's)
    MassRule mass_rule = MassRule::Area; ///< their masses, from the pile's grain_mass
};
void validate(const DepositionDef& def);

/// Adds def.grain_count grains to an empty pile.
void deposit_dilute(Pile& pile, const DepositionDef& def);

/// A large dense start made of copies of a (settled) pile: `columns` x `rows`
/// copies of `tile`'s grains at rest, copy (c, r) shifted by c times the tile's
/// box width and r times (the tile's height + row_gap). The pile's box must be
/// exactly `columns` times as wide as the tile's, so that the aspect ratio stays
/// that of the tile when columns == rows (the paper's L ~ sqrt(N) scaling). Grains
/// the tile has pressed into a wall or the floor (overlap <= PileDef::max_overlap) are moved
/// onto it. The result still needs settling (seams, and the rows above land).
/// Grain (c, r, k) gets index (r * columns + c) * n + k. Used for piles too large
/// to settle from a dilute start in reasonable time (arches_bench --scaling).
struct TilingDef {
    int32_t columns = 2;        ///< copies side by side [-]
    int32_t rows = 2;           ///< copies on top of each other [-]
    double row_gap = 0.05;      ///< gap between a copy's top grain and the next row's bottom [d]
};
void deposit_tiled(Pile& pile, const Configuration& tile, const TilingDef& def);

/// An external start (arches/start_configuration.h): puts `start`'s grains into
/// the empty `pile` at their positions, velocities, angular velocities and
/// angles, after validate_start_configuration(start, pile.def(), N, source). Grain
/// i of `start` becomes grain i of the pile, with the floor of `start` (box_z) on
/// the pile's floor (z - box_z; exact for box_z = 0, every static configuration).
/// The pile then holds exactly the state that Pile::add_grain would build (forces
/// = gravity, no contacts), except that grains pressed into a wall or the floor by
/// up to max_overlap keep that overlap (add_grain refuses a centre closer than d/2
/// to a wall, and every settled pile has such grains on its floor).
///
/// `start`'s contacts are not used: the contacts form afresh in the first step,
/// with zero tangential springs (zeta = 0), from the overlaps, as in LAMMPS after
/// read_data (shear history starts at zero). A data file cannot hold that
/// history, and a frame's history (zeta, formation order) is deliberately not
/// carried over either, so both starts are alike. Consequences: the chronology
/// of the supports (arches/supports.h) starts at the first step, where every
/// contact of the start is born at once, in the engine's pair order rather than
/// in a physical order; supports taken from it are not the history of the start,
/// until the taps have replaced those contacts. Also, the first half kick uses
/// gravity alone (as after add_grain), where LAMMPS' setup computes the contact
/// forces before its first step.
void place_configuration(Pile& pile, const Configuration& start, const std::string& source);

/// A basic "at rest" test used by the deposition and the tests; the protocol's
/// full mechanical-equilibrium criterion lives in arches/equilibrium.h.
struct RestCriterion {
    double max_net_force = 1.0e-3;   ///< over non-rattlers [mg]
    double max_kinetic_energy_per_grain = 1.0e-10;  ///< KE of non-rattlers / N [mgd]
    bool require_no_sliding = true;  ///< no contact at the Coulomb limit
    double hold_time = 1.0;          ///< the test must hold continuously this long [sqrt(d/g)]
    double check_interval = 0.01;    ///< how often it is evaluated [sqrt(d/g)]
    double max_time = 200.0;         ///< give up after this long [sqrt(d/g)]
};
struct RestResult {
    bool at_rest = false;
    double elapsed = 0.0;            ///< [sqrt(d/g)]
    PileStats stats;
};
RestResult run_until_rest(Pile& pile, const RestCriterion& criterion = {});

/// A head-on collision simulated with the engine (gravity off): two grains
/// approaching each other, or one grain hitting the floor. Times of first and
/// last overlap are interpolated linearly between steps, which is exact for the
/// numerical trajectory (velocity Verlet drifts at constant velocity within a step).
/// `entry_phase` in [0, 1) places the first touch that fraction of a step after a
/// step boundary. The forces switch on only at step boundaries, so the result
/// carries a phase-dependent error of the integrator's order; averaging over
/// phases (tests/scene/test_collisions.cpp) removes that scatter.
struct MeasuredCollision {
    double duration = 0.0;     ///< time the grains overlap [sqrt(d/g)]
    double restitution = 0.0;  ///< separation speed / approach speed [-]
    int64_t steps = 0;         ///< steps with overlap [-]
};
enum class CollisionTarget { Grain, Wall };
MeasuredCollision simulate_head_on(const PileDef& def, CollisionTarget target, double approach_speed = 1.0,
                                   double entry_phase = 0.5);

}  // namespace arches
