// arches_realtime_bench: is the embedding real time? Two paths (--paths):
//   presolve  box2d::GranularPile in a b2World, every grain a b2Body, the law in
//             PreSolve (bench/realtime_pile.h);
//   field     box2d::GrainField, grains in double beside a b2World holding a chain
//             container and 10 rigid bodies (bench/realtime_field.h);
// with the paper's law, the soft preset and the game preset (presets.h), at N grains, in reduced units (d = m =
// g = 1) or, for the field, in a world of metres with 5 cm grains of 10 g (--units).
// It reports the wall time of one display frame of 1/60 of the world's time unit
// (1/60 sqrt(d/g) in reduced units, 1/60 s in metres: advance(1/60)) and the
// real-time factor tau/s, simulated time units sqrt(d/g) per wall second (60 fps
// needs 1 in reduced units; in metres a frame of 1/60 s is 0.233 tau, so 60 fps
// needs 14 tau/s). Median, min and max over repeats; each repeat runs whole frames
// until it has taken --repeat-seconds of wall time (at least one frame), after a
// warm-up. Beside the wall time, the process's CPU time per frame (std::clock): on
// a shared machine it is what one core would give the frame. Timings only: no
// test runs it.
//
//   arches_realtime_bench --paths presolve,field --sizes 512,2000,20000 --presets paper,soft
//   arches_realtime_bench --paths field --units metres --sizes 20000 --presets soft,game
#include <CLI/CLI.hpp>

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "machine.h"
#include "realtime_field.h"
#include "realtime_pile.h"

namespace {

using namespace arches::bench;

constexpr double kFrame = 1.0 / 60.0;  // display frame, in the world's time [sqrt(d/g) or s]

struct Options {
    std::vector<std::string> paths{"presolve"};
    std::vector<std::string> units{"reduced"};
    std::vector<int32_t> sizes{512, 2000, 20000};
    std::vector<std::string> presets{"paper", "soft"};
    int repeats = 3;
    int warmup_frames = 15;        // 0.25 time units: the lattice's first compression
    double warmup_seconds = 20.0;  // ... cut short at large N [s]
    double repeat_seconds = 3.0;   // wall time of one repeat [s]
    int max_frames = 120;          // per repeat (2 time units)
    double fat_margin = arches::box2d::GrainFieldDef{}.fat_margin;  // the field's [d]
    int32_t body_substeps = 1;  // the field's K
    double motion_lead = arches::box2d::GrainFieldDef{}.motion_lead_steps;  // the field's [grain steps]
    bool sleep = false;  // the field's GrainSleepDef, its defaults
    arches::box2d::GamePresetDef game;  // the game preset's choices
};

arches::box2d::GranularDef law_named(const std::string& name, const arches::box2d::GamePresetDef& game) {
    if (name == "paper") return arches::box2d::paper_preset();
    if (name == "soft") return arches::box2d::soft_preset();
    if (name == "game") return arches::box2d::game_preset(game);
    throw arches::InvalidParameter("--presets", name, "paper, soft or game");
}

struct Row {
    std::string path, units;
    int32_t grains = 0, bodies = 0;
    std::string preset;
    double dt = 0.0;                   // the grains' step [world time]
    double time_unit = 1.0;            // sqrt(d/g) [world time]
    std::vector<double> ms_per_frame;  // one per repeat
    std::vector<double> cpu_ms_per_frame;  // the process's CPU time, one per repeat
    std::vector<int32_t> frames;       // frames of each repeat
};

// Warm-up, then the repeats, of any system with run_frames(frames, frame_dt) and time().
template <class System, class Time>
void time_frames(System& system, Time&& time, const Options& opt, Row& row) {
    double warm = 0.0;
    for (int f = 0; f < opt.warmup_frames && warm < opt.warmup_seconds; ++f) warm += system.run_frames(1, kFrame);
    for (int r = 0; r < opt.repeats; ++r) {
        double wall = 0.0;
        int32_t frames = 0;
        const std::clock_t cpu0 = std::clock();
        while (frames < std::max(1, opt.max_frames) && (frames == 0 || wall < opt.repeat_seconds)) {
            wall += system.run_frames(1, kFrame);
            ++frames;
        }
        row.cpu_ms_per_frame.push_back(1e3 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / frames);
        row.ms_per_frame.push_back(1e3 * wall / frames);
        row.frames.push_back(frames);
        std::fprintf(stderr, "  %s %s N = %d %s repeat %d: %d frames, %.2f ms/frame, t = %.4g\n", row.path.c_str(),
                     row.units.c_str(), row.grains, row.preset.c_str(), r + 1, frames, row.ms_per_frame.back(),
                     time());
    }
}

Row measure(const std::string& path, const std::string& units, int32_t n, const std::string& preset,
            const Options& opt) {
    const arches::box2d::GranularDef law = law_named(preset, opt.game);
    Row row{path, units, n, 0, preset, law.time_step, 1.0, {}, {}, {}};
    if (path == "presolve") {
        RealtimePile pile(n, law);
        time_frames(pile, [&] { return pile.pile().time(); }, opt, row);
        return row;
    }
    const arches::box2d::WorldUnits si;  // 5 cm, 10 g, 9.81 m/s^2
    arches::box2d::GrainSleepDef sleep;
    sleep.enabled = opt.sleep;
    RealtimeField field(n, law, units == "metres", si, opt.fat_margin, opt.body_substeps, opt.motion_lead, sleep);
    row.bodies = field.body_count();
    row.time_unit = field.time_unit();
    row.dt = field.field().def().granular.time_step;
    time_frames(field, [&] { return field.field().time() / field.time_unit(); }, opt, row);
    const arches::box2d::GranularStats st = field.field().stats();
    const arches::box2d::GranularDef& g = field.field().def().granular;
    const double gd = std::abs(field.field().world()->GetGravity().y) * g.grain_diameter;  // [velocity^2]
    std::fprintf(stderr,
                 "  contacts per grain %.2f (of which with bodies %d), births %lld, max overlap %.3g d, "
                 "max speed %.3g sqrt(gd), kinetic energy %.3g m g d per grain, broadphase re-insertions %lld, "
                 "asleep %d (fell asleep %lld times, woke %lld)\n",
                 static_cast<double>(st.contacts) / n, st.wall_contacts, static_cast<long long>(st.births_total),
                 st.max_overlap / g.grain_diameter, st.max_speed / std::sqrt(gd),
                 st.kinetic_energy / (g.grain_mass * gd) / n, static_cast<long long>(field.field().broadphase_moves()),
                 field.field().asleep_count(), static_cast<long long>(field.field().sleeps_total()),
                 static_cast<long long>(field.field().wakes_total()));
    return row;
}

void print_row(const Row& row) {
    const auto [lo, hi] = std::minmax_element(row.ms_per_frame.begin(), row.ms_per_frame.end());
    const double med = median(row.ms_per_frame);
    const double substeps = kFrame / row.dt;  // mean grain steps per frame (the accumulator alternates)
    // tau/s = (frame in tau) / (wall seconds per frame): the fastest repeat gives the highest.
    const double frame_tau = kFrame / row.time_unit;
    auto tau = [&](double ms) { return frame_tau / (1e-3 * ms); };
    const double cpu = median(row.cpu_ms_per_frame);
    std::printf("| %s | %s | %d | %d | %s | %.3g | %.1f | %.3g (%.3g-%.3g) | %.3g (%.3g-%.3g) | %.3g | %.3g | %.3g | %d-%d |\n",
                row.path.c_str(), row.units.c_str(), row.grains, row.bodies, row.preset.c_str(), row.dt, substeps, med,
                *lo, *hi, tau(med), tau(*hi), tau(*lo), row.grains * substeps / (1e-3 * med), cpu, tau(cpu),
                *std::min_element(row.frames.begin(), row.frames.end()),
                *std::max_element(row.frames.begin(), row.frames.end()));
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App app{"arches_realtime_bench: ms per 1/60 frame and tau/s of the b2World embedding (PreSolve path and GrainField)"};
    app.add_option("--paths", opt.paths, "presolve and/or field")->delimiter(',')
        ->check(CLI::IsMember({"presolve", "field"}));
    app.add_option("--units", opt.units, "reduced and/or metres (metres: field only)")->delimiter(',')
        ->check(CLI::IsMember({"reduced", "metres"}));
    app.add_option("--sizes", opt.sizes, "grain counts N")->delimiter(',')->check(CLI::Range(2, 1000000));
    app.add_option("--presets", opt.presets, "paper, soft and/or game")->delimiter(',')
        ->check(CLI::IsMember({"paper", "soft", "game"}));
    app.add_option("--game-steps-per-contact", opt.game.steps_per_contact, "the game preset's n_c = t_c / dt")
        ->capture_default_str();
    app.add_option("--game-column-overlap", opt.game.column_overlap,
                   "the game preset's overlap under its column of layers [d]")->capture_default_str();
    app.add_option("--repeats", opt.repeats, "timed repeats per case")->check(CLI::Range(1, 100))->capture_default_str();
    app.add_option("--warmup-frames", opt.warmup_frames, "frames before timing")->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--warmup-seconds", opt.warmup_seconds, "wall-time cap of the warm-up [s]")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
    app.add_option("--repeat-seconds", opt.repeat_seconds, "wall time of one repeat [s]")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
    app.add_option("--max-frames", opt.max_frames, "frames per repeat at most")->check(CLI::Range(1, 100000))
        ->capture_default_str();
    app.add_option("--fat-margin", opt.fat_margin, "the field's fat AABB margin [d]")->check(CLI::Range(1e-3, 10.0))
        ->capture_default_str();
    app.add_option("--motion-lead", opt.motion_lead,
                   "the field's motion-predictive fat boxes: grain steps of motion ahead (GrainFieldDef::motion_lead_steps)")
        ->check(CLI::Range(0.0, 1.0e6))->capture_default_str();
    app.add_flag("--sleep", opt.sleep, "the field's sleeping grains (GrainFieldDef::sleep, its defaults)");
    app.add_option("--substeps-per-body-step", opt.body_substeps, "the field's K: grain steps per b2World::Step")
        ->check(CLI::Range(1, 1000))->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::printf("arches_realtime_bench, %s, %s, load average at start %s\n", date, cpu_model().c_str(),
                load_average().c_str());
    std::printf("frame = 1/60 of the world's time unit (reduced: sqrt(d/g); metres: s); %d repeats, median (min-max)\n\n",
                opt.repeats);
    std::printf("| path | units | N | bodies | preset | dt | steps/frame | ms per frame | tau/s | grain-steps/s | "
                "CPU ms per frame | tau per CPU s | frames per repeat |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    try {
        for (const std::string& path : opt.paths)
            for (const std::string& units : opt.units)
                for (int32_t n : opt.sizes)
                    for (const std::string& p : opt.presets)
                        if (path == "field" || units == "reduced") print_row(measure(path, units, n, p, opt));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_realtime_bench: %s\n", e.what());
        return 1;
    }
    std::printf("\nload average at end %s\n", load_average().c_str());
    return 0;
}
