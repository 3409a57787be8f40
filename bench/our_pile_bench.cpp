#include "our_pile_bench.h"

#include <chrono>
#include <cmath>

#include "arches/scene.h"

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
}  // namespace

SettledPile build_settled_pile(const SystemDef& system) {
    SettledPile out;
    out.def.box_width = system.box_width;
    out.def.reorder_interval = system.reorder_interval;
    Pile pile(out.def);
    DepositionDef dep;
    dep.grain_count = system.grain_count;
    dep.seed = system.seed;
    deposit_dilute(pile, dep);
    const auto t0 = std::chrono::steady_clock::now();
    const RestResult rest = run_until_rest(pile);
    out.settle_wall_seconds = seconds_since(t0);
    out.at_rest = rest.at_rest;
    out.settle_time = rest.elapsed;
    out.settle_steps = pile.step_count();
    out.stats = rest.stats;
    out.state = pile.save_state();
    return out;
}

Timing time_static(const SettledPile& settled, int64_t steps) {
    Pile pile(settled.def);
    pile.restore_state(settled.state);
    ARCHES_PROFILE_BEGIN();
    const Timing t = timed_steps(pile, steps);
    ARCHES_PROFILE_END();
    return t;
}

Timing time_tap(const SettledPile& settled, double gamma, double relax_time) {
    Pile pile(settled.def);
    pile.restore_state(settled.state);
    const BoxPulse pulse = BoxPulse::tap(gamma, pile.time());
    pile.set_box_pulse(pulse);
    const double dt = settled.def.time_step;
    const int64_t steps = static_cast<int64_t>(std::llround((pulse.duration() + relax_time) / dt));
    return timed_steps(pile, steps);
}

}  // namespace arches::bench
