// Per-phase profile of one tap (docs/performance.md, "Profiles"): a Gamma = 5 tap on the cached tiled
// bench pile of COLUMNS x ROWS N = 512 tiles (arches_bench --scaling makes them: k x k for --shape square,
// k x 1 for --shape wide); instruments steps [warm, warm + timed) under
// `valgrind --tool=callgrind --instr-atstart=no`, and with a library built with -DARCHES_PROFILE_STEP the
// pile prints its update_pairs and force cycles per step when destroyed. Build (from the repository root;
// a target of every build where valgrind/callgrind.h is installed):
//   cmake -S . -B build-prof -DCMAKE_BUILD_TYPE=Release -DARCHES_PROFILE_STEP=ON
//   cmake --build build-prof --target arches_tap_phase_profile
//   build-prof/bin/arches_tap_phase_profile 8 8 0 23183      # columns, rows, warm steps, timed steps
//   valgrind --tool=callgrind --instr-atstart=no build-prof/bin/arches_tap_phase_profile 64 1 5000 1000
//       # the flight of a wide pile: every grain moves, so every row of the candidate list is rewritten
// (A normal build gives the same callgrind counts without the cycle print.)
#include <cstdio>
#include <cstdlib>
#include <valgrind/callgrind.h>
#include "our_pile_bench.h"
using namespace arches;
int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: %s COLUMNS ROWS WARM_STEPS TIMED_STEPS [CACHE_DIR]\n", argv[0]);
        return 2;
    }
    const int columns = std::atoi(argv[1]), rows = std::atoi(argv[2]);
    const int warm = std::atoi(argv[3]), timed = std::atoi(argv[4]);
    bench::SystemDef tile;
    bool fc = false;
    bench::SettledPile p =
        bench::tiled_pile_cached(tile, columns, rows, argc > 5 ? argv[5] : "build/bench-work/ours", fc);
    Pile pile(p.def);
    pile.restore_state(p.state);
    pile.set_box_pulse(BoxPulse::tap(5.0, pile.time()));
    pile.step(warm);
    const PileStats s0 = pile.stats();
    CALLGRIND_START_INSTRUMENTATION;
    pile.step(timed);
    CALLGRIND_STOP_INSTRUMENTATION;
    const PileStats s1 = pile.stats();
    std::printf("N=%d contacts/grain %.3f sliding %d births per step %.2f candidates %d\n", s1.grains,
                2.0 * s1.contacts / s1.grains, s1.sliding_contacts, double(s1.births_total - s0.births_total) / timed,
                pile.candidate_pair_count());
}
