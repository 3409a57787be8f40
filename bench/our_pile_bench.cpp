#include "our_pile_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "arches/scene.h"
#include "arches/pile_state_codec.h"

// Under `valgrind --tool=callgrind --instr-atstart=no` only the timed static steps are instrumented
// (the settling run would otherwise dominate the profile); outside valgrind these are no-ops.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define ARCHES_PROFILE_BEGIN() CALLGRIND_START_INSTRUMENTATION
#define ARCHES_PROFILE_END() CALLGRIND_STOP_INSTRUMENTATION
#else
#define ARCHES_PROFILE_BEGIN()
#define ARCHES_PROFILE_END()
#endif

namespace arches::bench {

double paper_box_width(int32_t grain_count) { return 12.39 * std::sqrt(grain_count / 512.0); }

SizeDistributionDef bidisperse_mix() {
    SizeDistributionDef mix;
    mix.kind = SizeDistributionKind::Bidisperse;
    mix.ratio = 1.4;
    mix.fraction = 0.5;
    return mix;
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
Timing timed_steps(Pile& pile, int64_t steps) {
    const auto t0 = std::chrono::steady_clock::now();
    pile.step(steps);
    Timing t;
    t.steps = steps;
    t.wall_seconds = seconds_since(t0);
    t.particle_steps_per_second = static_cast<double>(pile.grain_count()) * static_cast<double>(steps) / t.wall_seconds;
    return t;
}

PileDef def_of(const SystemDef& s) {
    PileDef def;
    def.box_width = s.box_width;
    def.reorder_interval = s.reorder_interval;
    return def;
}

// Settles `pile` (already filled) with run_until_rest and packs the result.
SettledPile settle(Pile& pile, const PileDef& def, const RestCriterion& criterion = {}) {
    SettledPile out;
    out.def = def;
    const auto t0 = std::chrono::steady_clock::now();
    const RestResult rest = run_until_rest(pile, criterion);
    out.settle_wall_seconds = seconds_since(t0);
    out.at_rest = rest.at_rest;
    out.settle_time = rest.elapsed;
    out.settle_steps = pile.step_count();
    out.stats = rest.stats;
    out.state = pile.save_state();
    return out;
}

bool monodisperse(const SystemDef& s) { return s.sizes.kind == SizeDistributionKind::Monodisperse; }

// What the cached pile must have been made with. A pile settled by an older engine is still a
// settled pile of this system; only the file format and the inputs matter. (A monodisperse
// pile's stamp is the one it had before sizes existed, so old caches stay valid.)
std::string cache_stamp(const SystemDef& s) {
    char buf[384];
    std::snprintf(buf, sizeof buf, "arches bench settled pile, format 1; N=%d L=%.17g seed=%llu reorder=%lld; "
                  "run_until_rest defaults; PileDef defaults", s.grain_count, s.box_width,
                  static_cast<unsigned long long>(s.seed), static_cast<long long>(s.reorder_interval));
    std::string stamp = buf;
    if (!monodisperse(s)) {
        std::snprintf(buf, sizeof buf, "; sizes %s ratio=%.17g fraction=%.17g min=%.17g max=%.17g sigma=%.17g cut=%.17g",
                      size_distribution_name(s.sizes.kind), s.sizes.ratio, s.sizes.fraction, s.sizes.min, s.sizes.max,
                      s.sizes.sigma, s.sizes.cut);
        stamp += buf;
    }
    return stamp;
}

// The system part of a cache file's name.
std::string cache_key(const SystemDef& s) {
    return "N" + std::to_string(s.grain_count) + "_seed" + std::to_string(s.seed) + "_reorder" +
           std::to_string(s.reorder_interval) + (monodisperse(s) ? "" : std::string("_") + size_distribution_name(s.sizes.kind));
}

// Loads the pile cached in `file` if its stamp matches, else builds, writes and returns it.
template <typename Build>
SettledPile cached(const std::string& cache_dir, const std::string& name, const std::string& stamp,
                   const PileDef& def, bool& from_cache, Build build) {
    from_cache = false;
    if (cache_dir.empty()) return build();
    namespace fs = std::filesystem;
    const fs::path file = fs::path(cache_dir) / name;
    if (fs::is_regular_file(file)) {
        std::ifstream in(file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try {
            detail::ByteReader r(bytes.data(), bytes.size(), file.string() + ": truncated");
            if (r.get_string() == stamp) {
                SettledPile out;
                out.def = def;
                out.at_rest = r.get<uint8_t>() != 0;
                out.settle_time = r.get<double>();
                out.settle_wall_seconds = r.get<double>();
                out.settle_steps = r.get<int64_t>();
                out.stats = r.get<PileStats>();
                out.state = detail::get_pile_state(r);
                from_cache = true;
                return out;
            }
        } catch (const std::exception&) {
            // unreadable or another format: build it again and overwrite it
        }
    }
    SettledPile out = build();
    detail::ByteWriter w;
    w.put_string(stamp);
    w.put<uint8_t>(out.at_rest ? 1 : 0);
    w.put(out.settle_time);
    w.put(out.settle_wall_seconds);
    w.put(out.settle_steps);
    w.put(out.stats);
    detail::put_pile_state(w, out.state);
    fs::create_directories(cache_dir);
    const fs::path tmp = file.string() + ".tmp";
    std::ofstream(tmp, std::ios::binary) << w.bytes();
    fs::rename(tmp, file);
    return out;
}
}  // namespace

SettledPile build_settled_pile(const SystemDef& system) {
    const PileDef def = def_of(system);
    Pile pile(def);
    DepositionDef dep;
    dep.grain_count = system.grain_count;
    dep.seed = system.seed;
    dep.sizes = system.sizes;
    deposit_dilute(pile, dep);
    return settle(pile, def);
}

SettledPile settled_pile_cached(const SystemDef& system, const std::string& cache_dir, bool& from_cache) {
    return cached(cache_dir, "ours_settled_" + cache_key(system) + ".bin", cache_stamp(system), def_of(system), from_cache,
                  [&] { return build_settled_pile(system); });
}

RestCriterion tiled_quiet_criterion() {
    RestCriterion c;
    c.max_net_force = 1.0e-2;
    c.max_kinetic_energy_per_grain = 1.0e-6;
    c.require_no_sliding = false;
    c.hold_time = 0.2;
    c.max_time = 60.0;
    return c;
}

SettledPile tiled_pile_cached(const SystemDef& tile_system, int32_t columns, int32_t rows,
                              const std::string& cache_dir, bool& from_cache) {
    bool tile_cached = false;
    const SettledPile tile = settled_pile_cached(tile_system, cache_dir, tile_cached);
    SystemDef big = tile_system;
    big.grain_count = tile_system.grain_count * columns * rows;
    big.box_width = tile_system.box_width * columns;
    const std::string shape = std::to_string(columns) + "x" + std::to_string(rows);
    const std::string name = "ours_tiled_" + shape + "_of_" + cache_key(tile_system) + ".bin";
    const std::string stamp =
        cache_stamp(big) + "; tiled " + shape + " from " + cache_stamp(tile_system) + "; quiet criterion 1";
    return cached(cache_dir, name, stamp, def_of(big), from_cache, [&] {
        Pile tile_pile(tile.def);
        tile_pile.restore_state(tile.state);
        const PileDef def = def_of(big);
        Pile pile(def);
        TilingDef tiling;
        tiling.columns = columns;
        tiling.rows = rows;
        deposit_tiled(pile, tile_pile.configuration(), tiling);
        return settle(pile, def, tiled_quiet_criterion());
    });
}

SettledPile unsorted(SettledPile pile) {
    pile.def.reorder_interval = 0;
    pile.state.storage_order.clear();  // identity: slot k holds grain k
    return pile;
}

Timing time_static(const SettledPile& settled, int64_t steps) {
    Pile pile(settled.def);
    pile.restore_state(settled.state);
    ARCHES_PROFILE_BEGIN();
    const Timing t = timed_steps(pile, steps);
    ARCHES_PROFILE_END();
    return t;
}

namespace {
// `pile` restored to the settled state with the tap's pulse set; returns the tap's step count (pulse + relaxation).
int64_t start_tap(Pile& pile, const SettledPile& settled, double gamma, double relax_time) {
    pile.restore_state(settled.state);
    const BoxPulse pulse = BoxPulse::tap(gamma, pile.time());
    pile.set_box_pulse(pulse);
    return static_cast<int64_t>(std::llround((pulse.duration() + relax_time) / settled.def.time_step));
}
}  // namespace

Timing time_tap(const SettledPile& settled, double gamma, double relax_time) {
    Pile pile(settled.def);
    const int64_t steps = start_tap(pile, settled, gamma, relax_time);
    return timed_steps(pile, steps);
}

double tap_contacts_per_grain(const SettledPile& settled, double gamma, double relax_time, int64_t sample_every) {
    Pile pile(settled.def);
    const int64_t steps = start_tap(pile, settled, gamma, relax_time);
    double sum = 0.0;
    int64_t samples = 0;
    for (int64_t done = 0; done < steps; done += sample_every) {
        pile.step(std::min(sample_every, steps - done));
        sum += 2.0 * pile.stats().contacts / pile.grain_count();
        ++samples;
    }
    return samples > 0 ? sum / static_cast<double>(samples) : 0.0;
}

}  // namespace arches::bench
