// Times one cached tiled bench pile (COLUMNS x ROWS copies of the settled N = 512 pile, made by
// arches_bench --scaling): S static steps and, optionally, the Gamma = 5 tap (bench::time_static,
// bench::time_tap). For an A/B of two engine versions on the same pile (docs/performance.md): build the
// target arches_tiled_pile_timing in a checkout of each version, then run the two alternately:
//   for r in 1 2 3; do OLD/build/bin/arches_tiled_pile_timing 64 1 5000 1; NEW/build/bin/arches_tiled_pile_timing 64 1 5000 1; done
// (CACHE_DIR defaults to build/bench-work/ours of the current directory; use one cache for both.)
#include <cstdio>
#include <cstdlib>
#include "our_pile_bench.h"
using namespace arches;
int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: %s COLUMNS ROWS STATIC_STEPS [TAP 0|1] [CACHE_DIR]\n", argv[0]);
        return 2;
    }
    const int columns = std::atoi(argv[1]), rows = std::atoi(argv[2]);
    const long long steps = std::atoll(argv[3]);
    const bool tap = argc > 4 && std::atoi(argv[4]) != 0;
    bench::SystemDef tile;
    bool cached = false;
    const bench::SettledPile p =
        bench::tiled_pile_cached(tile, columns, rows, argc > 5 ? argv[5] : "build/bench-work/ours", cached);
    if (!cached) std::fprintf(stderr, "note: the pile was not cached; it was made now\n");
    const bench::Timing t = bench::time_static(p, steps);
    std::printf("N=%d static %.4e", p.stats.grains, t.particle_steps_per_second);
    if (tap) std::printf(" tap %.4e", bench::time_tap(p, 5.0, 2.0).particle_steps_per_second);
    std::printf(" particle-steps/s\n");
}
