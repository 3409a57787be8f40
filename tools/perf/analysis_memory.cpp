// Heap held by the per-point analysis (arches::PointAnalysis) as recorded taps
// accumulate: feeds the frames of a configurations.bin to one PointAnalysis and
// prints malloc's bytes in use every `every` frames (docs/performance.md, Memory).
// This is what makes `arches run`'s resident memory grow with the recorded taps.
//
// Build: cmake --build build --target arches_analysis_memory (built by default)
// Run:   build/bin/arches_analysis_memory DIR/point_000/configurations.bin [every=50]
#include <malloc.h>

#include <cstdio>
#include <cstdlib>

#include "arches/configuration_frames.h"
#include "arches/point_analysis.h"

using namespace arches;

namespace {
std::size_t heap_in_use() {
    const struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;  // [bytes]
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s configurations.bin [every=50]\n", argv[0]);
        return 2;
    }
    const int every = argc > 2 ? std::atoi(argv[2]) : 50;
    PointAnalysis* analysis = nullptr;
    std::size_t base = 0;
    int64_t frames = 0;
    std::printf("frames,analysis_heap_bytes,bytes_per_frame\n");
    read_configuration_frames(argv[1], [&](const ConfigurationFrame& f) {
        if (!analysis) {
            base = heap_in_use();
            analysis = new PointAnalysis(f.gamma);
        }
        analysis->add(f.config, f.tap);
        ++frames;
        if (frames % every == 0) {
            const double held = double(heap_in_use()) - double(base);
            std::printf("%lld,%.0f,%.1f\n", static_cast<long long>(frames), held, held / frames);
            std::fflush(stdout);
        }
    });
    delete analysis;
    return 0;
}
