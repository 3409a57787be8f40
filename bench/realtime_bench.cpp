// arches_realtime_bench: is the embedding real time? For box2d::GranularPile in a
// b2World (the PreSolve path) with the paper's law and the soft preset, at N grains,
// the wall time of one display frame of 1/60 time unit (advance(1/60): 167 sub-steps
// of the paper's dt = 1e-4, 17 of the soft dt = 1e-3) and the real-time factor
// tau/s, simulated time units per wall second (1 is real time for grains of
// d = g = 1; 5 cm grains in metres need 1/sqrt(0.05/9.81) = 14). Median, min and max
// over repeats; each repeat runs whole frames until it has taken --repeat-seconds of
// wall time (at least one frame), after a warm-up. Timings only: no test runs it.
//
//   arches_realtime_bench --sizes 512,2000,20000 --presets paper,soft --repeats 3
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "machine.h"
#include "realtime_pile.h"

namespace {

using namespace arches::bench;

constexpr double kFrame = 1.0 / 60.0;  // display frame, in simulated time units [sqrt(d/g)]

struct Options {
    std::vector<int32_t> sizes{512, 2000, 20000};
    std::vector<std::string> presets{"paper", "soft"};
    int repeats = 3;
    int warmup_frames = 15;        // 0.25 time units: the lattice's first compression
    double warmup_seconds = 20.0;  // ... cut short at large N [s]
    double repeat_seconds = 3.0;   // wall time of one repeat [s]
    int max_frames = 120;          // per repeat (2 time units)
};

arches::box2d::GranularDef law_named(const std::string& name) {
    if (name == "paper") return arches::box2d::paper_preset();
    if (name == "soft") return arches::box2d::soft_preset();
    throw arches::InvalidParameter("--presets", name, "paper or soft");
}

struct Row {
    int32_t grains = 0;
    std::string preset;
    double dt = 0.0;
    std::vector<double> ms_per_frame;  // one per repeat
    std::vector<int32_t> frames;       // frames of each repeat
};

Row measure(int32_t n, const std::string& preset, const Options& opt) {
    const arches::box2d::GranularDef law = law_named(preset);
    RealtimePile pile(n, law);
    double warm = 0.0;
    for (int f = 0; f < opt.warmup_frames && warm < opt.warmup_seconds; ++f) warm += pile.run_frames(1, kFrame);
    Row row{n, preset, law.time_step, {}, {}};
    for (int r = 0; r < opt.repeats; ++r) {
        double wall = 0.0;
        int32_t frames = 0;
        while (frames < std::max(1, opt.max_frames) && (frames == 0 || wall < opt.repeat_seconds)) {
            wall += pile.run_frames(1, kFrame);
            ++frames;
        }
        row.ms_per_frame.push_back(1e3 * wall / frames);
        row.frames.push_back(frames);
        std::fprintf(stderr, "  N = %d %s repeat %d: %d frames, %.2f ms/frame, t = %.3f\n", n, preset.c_str(), r + 1,
                     frames, row.ms_per_frame.back(), pile.pile().time());
    }
    return row;
}

void print_row(const Row& row) {
    const auto [lo, hi] = std::minmax_element(row.ms_per_frame.begin(), row.ms_per_frame.end());
    const double med = median(row.ms_per_frame);
    const double substeps = kFrame / row.dt;  // mean sub-steps per frame (the accumulator alternates 166 and 167)
    // tau/s = (1/60 time unit) / (wall seconds per frame): the fastest repeat gives the highest.
    auto tau = [](double ms) { return kFrame / (1e-3 * ms); };
    std::printf("| %d | %s | %g | %.1f | %.3g (%.3g-%.3g) | %.3g (%.3g-%.3g) | %.3g | %d-%d |\n", row.grains,
                row.preset.c_str(), row.dt, substeps, med, *lo, *hi, tau(med), tau(*hi), tau(*lo),
                row.grains * substeps / (1e-3 * med), *std::min_element(row.frames.begin(), row.frames.end()),
                *std::max_element(row.frames.begin(), row.frames.end()));
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App app{"arches_realtime_bench: ms per 1/60 frame and tau/s of the b2World embedding (PreSolve path)"};
    app.add_option("--sizes", opt.sizes, "grain counts N")->delimiter(',')->check(CLI::Range(2, 1000000));
    app.add_option("--presets", opt.presets, "paper and/or soft")->delimiter(',')
        ->check(CLI::IsMember({"paper", "soft"}));
    app.add_option("--repeats", opt.repeats, "timed repeats per case")->check(CLI::Range(1, 100))->capture_default_str();
    app.add_option("--warmup-frames", opt.warmup_frames, "frames before timing")->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--warmup-seconds", opt.warmup_seconds, "wall-time cap of the warm-up [s]")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
    app.add_option("--repeat-seconds", opt.repeat_seconds, "wall time of one repeat [s]")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
    app.add_option("--max-frames", opt.max_frames, "frames per repeat at most")->check(CLI::Range(1, 100000))
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::printf("arches_realtime_bench, %s, %s, load average at start %s\n", date, cpu_model().c_str(),
                load_average().c_str());
    std::printf("frame = 1/60 time unit; %d repeats, median (min-max)\n\n", opt.repeats);
    std::printf("| N | preset | dt | sub-steps/frame | ms per frame | tau/s | grain-steps/s | frames per repeat |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    try {
        for (int32_t n : opt.sizes)
            for (const std::string& p : opt.presets) print_row(measure(n, p, opt));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_realtime_bench: %s\n", e.what());
        return 1;
    }
    std::printf("\nload average at end %s\n", load_average().c_str());
    return 0;
}
