// Throughput of our engine on a settled pile and during a tap (arches_bench).
#pragma once

#include <cstdint>
#include <string>

#include "arches/pile.h"
#include "arches/scene.h"
#include "arches/size_distribution.h"

namespace arches::bench {

/// The benchmark system: N disks in a box of width L, the paper's contact law.
struct SystemDef {
    int32_t grain_count = 512;   ///< N [-]
    double box_width = 12.39;    ///< L [d]
    uint64_t seed = 1;           ///< deposition seed
    int64_t reorder_interval = PileDef{}.reorder_interval;  ///< PileDef::reorder_interval [steps]; 0 for the A/B
    SizeDistributionDef sizes;   ///< the grains' diameters (mean d); monodisperse unless --bidisperse
};

/// The standard 2D glass former of docs/model.md: 50:50 by number, large / small diameter 1.4.
SizeDistributionDef bidisperse_mix();

/// The paper's width for N: L = 12.39 d at N = 512, growing as sqrt(N) so the column height stays the same.
double paper_box_width(int32_t grain_count);

/// A pile deposited from a dilute start and settled with run_until_rest, plus its checkpoint so every
/// timed repeat starts from the same state.
struct SettledPile {
    PileDef def;
    PileState state;
    bool at_rest = false;
    double settle_time = 0.0;         ///< simulated time to rest [sqrt(d/g)]
    double settle_wall_seconds = 0.0; ///< wall time of the settling run [s]
    int64_t settle_steps = 0;
    PileStats stats;
};
SettledPile build_settled_pile(const SystemDef& system);

/// The same, cached in `cache_dir` (settling N = 8192 takes minutes, 32768 far longer): a cached pile is
/// used when its stamp (system, settle criterion, file format) matches, and written after settling
/// otherwise. `from_cache` says which happened. An empty `cache_dir` disables the cache.
SettledPile settled_pile_cached(const SystemDef& system, const std::string& cache_dir, bool& from_cache);

/// A pile of columns x rows x N grains in a box columns x L wide: that many copies of the settled (cached)
/// pile of `tile_system`, placed with deposit_tiled() and brought to quiet with tiled_quiet_criterion();
/// cached too. columns == rows keeps the paper's aspect (L ~ sqrt(N), so the pile gets deeper with N);
/// rows == 1 keeps the tile's depth, so the work per grain (contacts, candidates, pressure) stays that of
/// the tile. Full rest (run_until_rest's defaults) takes t ~ 110 at N = 8192 (4 x 4) from this start,
/// longer than from a dilute one: the last 1e-6 of kinetic energy per grain leaks out of a large pile
/// slowly. The work per step, which is what the bench times, is that of the dense pile already.
SettledPile tiled_pile_cached(const SystemDef& tile_system, int32_t columns, int32_t rows,
                              const std::string& cache_dir, bool& from_cache);

/// "Quiet" for the tiled piles: KE/N < 1e-6 mgd and net forces < 1e-2 mg over non-rattlers, sliding
/// allowed, held 0.2 time units; at most 60 time units.
RestCriterion tiled_quiet_criterion();

/// The same pile as the engine before the re-sort (PileDef::reorder_interval) held it: grains stored in
/// index order, which is the deposition's random order in space, and never re-sorted. For the A/B of the
/// re-sort on one and the same settled pile (arches_bench --unsorted).
SettledPile unsorted(SettledPile pile);

/// One timed run.
struct Timing {
    int64_t steps = 0;
    double wall_seconds = 0.0;
    double particle_steps_per_second = 0.0;
};

/// `steps` steps on the settled pile, box at rest.
Timing time_static(const SettledPile& pile, int64_t steps);

/// A Gamma tap (half-sine pulse, nu = pi/2) followed by `relax_time` of relaxation [sqrt(d/g)].
Timing time_tap(const SettledPile& pile, double gamma, double relax_time);

/// Mean number of touching contacts per grain over the same tap as time_tap (untimed, sampled every
/// `sample_every` steps, from the first step on). The work per grain-step of a tap grows with it, and it
/// differs between sizes: a narrow pile flies with fewer contacts than a wide one.
double tap_contacts_per_grain(const SettledPile& pile, double gamma, double relax_time, int64_t sample_every = 500);

}  // namespace arches::bench
