// arches_bench: particle-steps per second of our engine on a settled pile and during a tap,
// interleaved with serial LAMMPS on the same system (same N, L, contact law), reported as a
// ratio measured in the same invocation (these machines vary by up to 30% between runs).
//
//   arches_bench --sizes 512,2048 --steps 20000 --repeats 3 --lammps auto --json bench.json
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "arches/errors.h"
#include "lammps_bench.h"
#include "machine.h"
#include "our_pile_bench.h"

#ifndef ARCHES_SOURCE_DIR
#define ARCHES_SOURCE_DIR "."
#endif

namespace {

using namespace arches::bench;
namespace fs = std::filesystem;

// Default work directory: <build dir>/bench-work (the executable lives in <build dir>/bin).
std::string default_work_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return (fs::current_path() / "bench-work").string();
    return (exe.parent_path().parent_path() / "bench-work").string();
}

std::vector<int32_t> parse_sizes(const std::string& text) {
    std::vector<int32_t> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        size_t used = 0;
        int value = 0;
        try {
            value = std::stoi(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || value < 1)
            throw arches::InvalidParameter("--sizes", "'" + text + "'", "a comma-separated list of grain counts >= 1");
        out.push_back(value);
    }
    if (out.empty()) throw arches::InvalidParameter("--sizes", "'" + text + "'", "at least one grain count");
    return out;
}

struct Options {
    std::string sizes = "512,2048";
    int64_t steps = 20000;
    int repeats = 3;
    std::string lammps = "auto";
    std::string json_file;
    double tap_gamma = 5.0;
    double tap_relax = 2.0;
    bool tap = true;
    uint64_t seed = 1;
    int64_t reorder_interval = arches::PileDef{}.reorder_interval;
    bool unsorted = false;
    bool bidisperse = false;  // also time a 50:50, 1.4 bidisperse pile of each N, interleaved (issue 18)
    std::string scaling;  // grain counts for the cost-versus-N table (run_scaling)
    std::string shape = "square";  // of its piles: "square" (k x k tiles) or "wide" (k x 1 tiles)
    std::string lammps_inputs = std::string(ARCHES_SOURCE_DIR) + "/bench/lammps";
    std::string work_dir = default_work_dir();
};

// The first lines of every run: the command and the machine's state.
void print_header(const std::string& command_line) {
    std::printf("arches_bench: %s\n", command_line.c_str());
    std::printf("machine: %u hardware threads, CPU \"%s\", load average %s\n", std::thread::hardware_concurrency(),
                cpu_model().c_str(), load_average().c_str());
}

// A throughput for the tables: "not run" when it was not measured (0).
std::string rate_text(double particle_steps_per_second) {
    char buf[32];
    if (particle_steps_per_second > 0.0)
        std::snprintf(buf, sizeof buf, "%.3e", particle_steps_per_second);
    else
        std::snprintf(buf, sizeof buf, "not run");
    return buf;
}

// --json FILE: the run's numbers, for scripts. Nothing is written without --json.
void write_report(const std::string& file, const nlohmann::json& report) {
    if (file.empty()) return;
    std::ofstream out(file);
    if (!out) throw arches::InvalidParameter("--json", file, "a writable file path");
    out << report.dump(2) << "\n";
    std::printf("wrote %s\n", file.c_str());
}

// Cost versus N (issue 6: linear from 512 to 32768): our engine only, on piles made of copies of the
// settled N = 512 pile (deposit_tiled; a dilute start of 32768 grains would take an hour to settle).
// --shape square: k x k copies, so the aspect ratio is the paper's at every N (the pile is k times deeper,
// and its grains carry more contacts); --shape wide: k x 1 copies side by side (N = 512 k), the tile's depth at every
// N, so the work per grain is the tile's and any excess cost is the engine's.
int run_scaling(const Options& o, const std::string& command_line) {
    const std::vector<int32_t> sizes = parse_sizes(o.scaling);
    const bool wide = o.shape == "wide";
    struct Tiles {
        int32_t columns, rows;
    };
    auto tiles_of = [wide](int32_t n) -> Tiles {
        if (wide) return {n / 512, 1};
        const int32_t k = static_cast<int32_t>(std::llround(std::sqrt(n / 512.0)));
        return {k, k};
    };
    const char* expected = wide ? "grain counts 512 k (512, 1024, 2048, ...) for --shape wide"
                                : "grain counts 512 k^2 (512, 2048, 8192, 32768, ...) for --shape square";
    for (const int32_t n : sizes) {
        const Tiles t = tiles_of(n);
        if (n < 512 || 512 * t.columns * t.rows != n)
            throw arches::InvalidParameter("--scaling", std::to_string(n), expected);
    }
    print_header(command_line);
    SystemDef tile;
    tile.grain_count = 512;
    tile.box_width = paper_box_width(512);
    tile.seed = o.seed;
    tile.reorder_interval = o.reorder_interval;
    struct Row {
        int32_t n;
        double box_width, contacts_per_grain, ours, tap, tap_contacts_per_grain;
    };
    std::vector<Row> rows;
    nlohmann::json report;
    report["command"] = command_line;
    report["load_average_at_start"] = load_average();
    report["shape"] = o.shape;
    report["sizes"] = nlohmann::json::array();
    // All piles first, then the repeats round-robin over the sizes: the machine's speed drifts by
    // tens of percent over minutes, and interleaving puts the same drift into every size's median.
    std::vector<SettledPile> piles;
    for (const int32_t n : sizes) {
        const Tiles t = tiles_of(n);
        bool cached = false;
        const SettledPile tiled = tiled_pile_cached(tile, t.columns, t.rows, o.work_dir + "/ours", cached);
        piles.push_back(o.unsorted ? unsorted(tiled) : tiled);
        const SettledPile& pile = piles.back();
        std::printf("N = %d (%d x %d copies of N = 512), L = %.4g d: %s%s after t = %.2f (%.1f s wall); "
                    "contacts %d\n", n, t.columns, t.rows, pile.def.box_width, cached ? "cached, " : "",
                    pile.at_rest ? "settled" : "NOT settled", pile.settle_time, pile.settle_wall_seconds,
                    pile.stats.contacts);
    }
    std::vector<std::vector<double>> ours(sizes.size()), taps(sizes.size());
    for (int r = 0; r < o.repeats; ++r) {
        for (size_t s = 0; s < sizes.size(); ++s) {
            const Timing t = time_static(piles[s], o.steps);
            ours[s].push_back(t.particle_steps_per_second);
            std::printf("  N = %d repeat %d: static %.3e particle-steps/s (%.3f s)", sizes[s], r,
                        t.particle_steps_per_second, t.wall_seconds);
            if (o.tap) {
                const Timing tt = time_tap(piles[s], o.tap_gamma, o.tap_relax);
                taps[s].push_back(tt.particle_steps_per_second);
                std::printf(", tap %.3e (%.3f s)", tt.particle_steps_per_second, tt.wall_seconds);
            }
            std::printf("\n");
            std::fflush(stdout);
        }
    }
    for (size_t s = 0; s < sizes.size(); ++s) {
        const int32_t n = sizes[s];
        const SettledPile& pile = piles[s];
        const Tiles t = tiles_of(n);
        const double tap_contacts = o.tap ? tap_contacts_per_grain(pile, o.tap_gamma, o.tap_relax) : 0.0;
        rows.push_back({n, pile.def.box_width, 2.0 * pile.stats.contacts / n, median(ours[s]),
                        taps[s].empty() ? 0.0 : median(taps[s]), tap_contacts});
        report["sizes"].push_back({{"grain_count", n}, {"columns", t.columns}, {"rows", t.rows},
                                   {"box_width", pile.def.box_width},
                                   {"settled", pile.at_rest}, {"contacts", pile.stats.contacts},
                                   {"static_particle_steps_per_second", ours[s]},
                                   {"tap_particle_steps_per_second", taps[s]},
                                   {"tap_contacts_per_grain", tap_contacts}});
    }
    std::printf("\nCost versus N, %s piles, %lld static steps x %d repeats (median); tap: Gamma = %g pulse + %g of "
                "relaxation\n", o.shape.c_str(), static_cast<long long>(o.steps), o.repeats, o.tap_gamma, o.tap_relax);
    // Costs relative to the first size: per particle-step, and per contact-step (the work of the pair
    // loop grows with the contacts per grain, which differ between sizes, most in a tap).
    std::printf("| N | L [d] | contacts per grain | static [particle-steps/s] | ns per particle-step | "
                "cost / first N's | per contact | tap [particle-steps/s] | contacts per grain in the tap | "
                "tap cost / first N's | per contact |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    const Row& f = rows.front();
    for (const Row& r : rows) {
        std::printf("| %d | %.2f | %.2f | %.3e | %.1f | %.2f | %.2f | %s", r.n, r.box_width,
                    r.contacts_per_grain, r.ours, 1e9 / r.ours, f.ours / r.ours,
                    (f.ours * f.contacts_per_grain) / (r.ours * r.contacts_per_grain), rate_text(r.tap).c_str());
        if (r.tap > 0.0 && f.tap > 0.0)
            std::printf(" | %.2f | %.2f | %.2f |\n", r.tap_contacts_per_grain, f.tap / r.tap,
                        (f.tap * f.tap_contacts_per_grain) / (r.tap * r.tap_contacts_per_grain));
        else
            std::printf(" | - | - | - |\n");
    }
    write_report(o.json_file, report);
    return 0;
}

int run(const Options& o, const std::string& command_line) {
    if (!o.scaling.empty()) return run_scaling(o, command_line);
    const std::vector<int32_t> sizes = parse_sizes(o.sizes);
    print_header(command_line);

    std::optional<LammpsSetup> lammps;
    std::string why_not = "disabled by --lammps off";
    if (o.lammps != "off") lammps = find_lammps(o.lammps_inputs, o.work_dir + "/lammps", why_not);
    if (!lammps && o.lammps == "on") {
        std::fprintf(stderr, "arches_bench: error: --lammps on but LAMMPS cannot run: %s\n", why_not.c_str());
        return 1;
    }
    if (lammps)
        std::printf("LAMMPS: %s (serial, 1 rank), work dir %s\n", lammps->executable.c_str(), lammps->work_dir.c_str());
    else
        std::printf("LAMMPS: not run: %s. Only our own throughput is reported.\n", why_not.c_str());

    nlohmann::json report;
    report["command"] = command_line;
    report["machine"] = {{"hardware_threads", std::thread::hardware_concurrency()},
                         {"cpu_model", cpu_model()},
                         {"load_average_at_start", load_average()}};
    report["steps"] = o.steps;
    report["repeats"] = o.repeats;
    report["reorder_interval"] = o.reorder_interval;
    report["unsorted"] = o.unsorted;
    report["lammps"] = lammps ? nlohmann::json(lammps->executable) : nlohmann::json(nullptr);
    report["sizes"] = nlohmann::json::array();

    struct Row {
        int32_t n;
        double ours, lmp, ratio, ratio_lo, ratio_hi, tap, tap_lmp, tap_ratio;
    };
    std::vector<Row> rows;
    // --bidisperse: the same N as a 50:50 mix at diameter ratio 1.4 (mean diameter d), timed between
    // our monodisperse pile and LAMMPS in every repeat; cost ratio = monodisperse rate / bidisperse rate.
    struct MixRow {
        int32_t n;
        double ours, ratio, ratio_lo, ratio_hi, tap, tap_ratio, tap_ratio_lo, tap_ratio_hi;
    };
    std::vector<MixRow> mix_rows;
    auto min_max = [](const std::vector<double>& v, double& lo, double& hi) {
        if (v.empty()) return;
        lo = *std::min_element(v.begin(), v.end());
        hi = *std::max_element(v.begin(), v.end());
    };

    for (const int32_t n : sizes) {
        const double L = paper_box_width(n);
        std::printf("\nN = %d, L = %.4g d\n", n, L);
        SystemDef sys;
        sys.grain_count = n;
        sys.box_width = L;
        sys.seed = o.seed;
        sys.reorder_interval = o.reorder_interval;
        bool cached = false;
        const SettledPile settled = settled_pile_cached(sys, o.work_dir + "/ours", cached);
        const SettledPile pile = o.unsorted ? unsorted(settled) : settled;
        std::printf("  ours: %s%s after t = %.2f (%lld steps, %.1f s wall); contacts %d (walls %d), rattlers %d\n",
                    cached ? "cached pile, " : "", pile.at_rest ? "settled" : "NOT settled (max time hit)",
                    pile.settle_time,
                    static_cast<long long>(pile.settle_steps), pile.settle_wall_seconds, pile.stats.contacts,
                    pile.stats.wall_contacts, pile.stats.rattlers);
        std::optional<SettledPile> mix;
        if (o.bidisperse) {
            SystemDef mix_sys = sys;
            mix_sys.sizes = bidisperse_mix();
            bool mix_cached = false;
            mix = settled_pile_cached(mix_sys, o.work_dir + "/ours", mix_cached);
            std::printf("  ours, bidisperse 50:50 at ratio 1.4: %s%s after t = %.2f (%lld steps); contacts %d (walls %d)\n",
                        mix_cached ? "cached pile, " : "", mix->at_rest ? "settled" : "NOT settled (max time hit)",
                        mix->settle_time, static_cast<long long>(mix->settle_steps), mix->stats.contacts,
                        mix->stats.wall_contacts);
        }
        if (lammps) {
            std::printf("  LAMMPS: preparing settled pile (deposit.in; cached in the work dir)...\n");
            std::fflush(stdout);
            prepare_lammps_pile(*lammps, n, L);
        }

        std::vector<double> ours, lmp, ratios, mix_rates, mix_ratios;
        for (int r = 0; r < o.repeats; ++r) {
            const Timing t = time_static(pile, o.steps);
            ours.push_back(t.particle_steps_per_second);
            std::printf("  repeat %d: ours %.3e particle-steps/s (%.3f s)", r, t.particle_steps_per_second,
                        t.wall_seconds);
            if (mix) {
                const Timing m = time_static(*mix, o.steps);
                mix_rates.push_back(m.particle_steps_per_second);
                mix_ratios.push_back(t.particle_steps_per_second / m.particle_steps_per_second);
                std::printf(", bidisperse %.3e (%.3f s), cost x%.3f", m.particle_steps_per_second, m.wall_seconds,
                            mix_ratios.back());
            }
            if (lammps) {
                const LammpsLoop l = time_lammps_static(*lammps, n, L, o.steps, r);
                lmp.push_back(l.particle_steps_per_second);
                ratios.push_back(t.particle_steps_per_second / l.particle_steps_per_second);
                std::printf(", LAMMPS %.3e (%.3f s), ratio %.2f", l.particle_steps_per_second, l.loop_seconds,
                            ratios.back());
            }
            std::printf("\n");
            std::fflush(stdout);
        }

        double tap_rate = 0.0, tap_lmp = 0.0, tap_ratio = 0.0;
        nlohmann::json tap_json = nullptr;
        std::vector<double> mix_taps, mix_tap_ratios;
        if (o.tap) {
            std::vector<double> taps, lmp_taps, tap_ratios;
            int64_t tap_steps = 0;
            const int64_t relax_steps = static_cast<int64_t>(std::llround(o.tap_relax / arches::PileDef{}.time_step));
            for (int r = 0; r < o.repeats; ++r) {
                const Timing t = time_tap(pile, o.tap_gamma, o.tap_relax);
                taps.push_back(t.particle_steps_per_second);
                tap_steps = t.steps;
                std::printf("  tap %d: ours %.3e particle-steps/s (%.3f s)", r, t.particle_steps_per_second,
                            t.wall_seconds);
                if (mix) {
                    const Timing m = time_tap(*mix, o.tap_gamma, o.tap_relax);
                    mix_taps.push_back(m.particle_steps_per_second);
                    mix_tap_ratios.push_back(t.particle_steps_per_second / m.particle_steps_per_second);
                    std::printf(", bidisperse %.3e (%.3f s), cost x%.3f", m.particle_steps_per_second, m.wall_seconds,
                                mix_tap_ratios.back());
                }
                if (lammps) {
                    const LammpsLoop l = time_lammps_tap(*lammps, n, L, o.tap_gamma, relax_steps, r);
                    lmp_taps.push_back(l.particle_steps_per_second);
                    tap_ratios.push_back(t.particle_steps_per_second / l.particle_steps_per_second);
                    std::printf(", LAMMPS %.3e (%.3f s, %lld steps), ratio %.2f", l.particle_steps_per_second,
                                l.loop_seconds, static_cast<long long>(l.steps), tap_ratios.back());
                }
                std::printf("\n");
                std::fflush(stdout);
            }
            tap_rate = median(taps);
            tap_lmp = lmp_taps.empty() ? 0.0 : median(lmp_taps);
            tap_ratio = tap_ratios.empty() ? 0.0 : median(tap_ratios);
            std::printf("  tap (Gamma = %g pulse + %g time units of relaxation, %lld steps): ours %.3e particle-steps/s\n",
                        o.tap_gamma, o.tap_relax, static_cast<long long>(tap_steps), tap_rate);
            tap_json = {{"gamma", o.tap_gamma}, {"relax_time", o.tap_relax}, {"steps", tap_steps},
                        {"ours_particle_steps_per_second", taps}, {"ours_median", tap_rate},
                        {"lammps_particle_steps_per_second", lmp_taps}, {"ratios", tap_ratios},
                        {"ratio_median", tap_ratio}};
        }

        Row row{n, median(ours), median(lmp), median(ratios), 0.0, 0.0, tap_rate, tap_lmp, tap_ratio};
        if (!ratios.empty()) {
            row.ratio_lo = *std::min_element(ratios.begin(), ratios.end());
            row.ratio_hi = *std::max_element(ratios.begin(), ratios.end());
        }
        rows.push_back(row);
        nlohmann::json mix_json = nullptr;
        if (mix) {
            MixRow m{n, median(mix_rates), median(mix_ratios), 0.0, 0.0, mix_taps.empty() ? 0.0 : median(mix_taps),
                     mix_tap_ratios.empty() ? 0.0 : median(mix_tap_ratios), 0.0, 0.0};
            min_max(mix_ratios, m.ratio_lo, m.ratio_hi);
            min_max(mix_tap_ratios, m.tap_ratio_lo, m.tap_ratio_hi);
            mix_rows.push_back(m);
            mix_json = {{"size_distribution", "bidisperse 50:50, ratio 1.4"},
                        {"settled", mix->at_rest},
                        {"contacts", mix->stats.contacts},
                        {"particle_steps_per_second", mix_rates},
                        {"cost_ratio_per_repeat", mix_ratios},
                        {"cost_ratio_median", m.ratio},
                        {"tap_particle_steps_per_second", mix_taps},
                        {"tap_cost_ratio_per_repeat", mix_tap_ratios},
                        {"tap_cost_ratio_median", o.tap ? nlohmann::json(m.tap_ratio) : nlohmann::json(nullptr)}};
        }
        report["sizes"].push_back({{"grain_count", n},
                                   {"box_width", L},
                                   {"settled", pile.at_rest},
                                   {"settle_steps", pile.settle_steps},
                                   {"contacts", pile.stats.contacts},
                                   {"ours_particle_steps_per_second", ours},
                                   {"ours_median", row.ours},
                                   {"lammps_particle_steps_per_second", lmp},
                                   {"lammps_median", lammps ? nlohmann::json(row.lmp) : nlohmann::json(nullptr)},
                                   {"ratio_per_repeat", ratios},
                                   {"ratio_median", lammps ? nlohmann::json(row.ratio) : nlohmann::json(nullptr)},
                                   {"tap", tap_json},
                                   {"bidisperse", mix_json}});
    }

    std::printf("\nSettled pile, %lld steps x %d repeats, particle-steps/s (median); ratio = median of the "
                "per-repeat ours/LAMMPS ratios (interleaved runs)\n",
                static_cast<long long>(o.steps), o.repeats);
    std::printf("| N | ours | LAMMPS serial | ours / LAMMPS (min-max) | ours during a tap | LAMMPS during a tap | "
                "ours / LAMMPS during a tap |\n|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
        char ratio[64] = "-", tap_ratio[32] = "-";
        if (r.lmp > 0.0) std::snprintf(ratio, sizeof ratio, "%.2f (%.2f-%.2f)", r.ratio, r.ratio_lo, r.ratio_hi);
        if (r.tap_ratio > 0.0) std::snprintf(tap_ratio, sizeof tap_ratio, "%.2f", r.tap_ratio);
        std::printf("| %d | %s | %s | %s | %s | %s | %s |\n", r.n, rate_text(r.ours).c_str(), rate_text(r.lmp).c_str(),
                    ratio, rate_text(r.tap).c_str(), rate_text(r.tap_lmp).c_str(), tap_ratio);
    }

    if (!mix_rows.empty()) {
        std::printf("\nBidisperse (50:50, ratio 1.4) against monodisperse, same N and L; cost = monodisperse rate / "
                    "bidisperse rate, median of the per-repeat ratios (min-max)\n");
        std::printf("| N | bidisperse, settled | cost, settled | bidisperse, tap | cost, tap |\n|---|---|---|---|---|\n");
        for (const MixRow& m : mix_rows) {
            char tap_cost[64] = "-";
            if (m.tap_ratio > 0.0)
                std::snprintf(tap_cost, sizeof tap_cost, "%.3f (%.3f-%.3f)", m.tap_ratio, m.tap_ratio_lo, m.tap_ratio_hi);
            std::printf("| %d | %s | %.3f (%.3f-%.3f) | %s | %s |\n", m.n, rate_text(m.ours).c_str(), m.ratio,
                        m.ratio_lo, m.ratio_hi, rate_text(m.tap).c_str(), tap_cost);
        }
    }

    write_report(o.json_file, report);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines show up at once even when piped
    Options o;
    CLI::App app{"arches_bench: throughput of the pile engine, with serial LAMMPS in the same run"};
    app.add_option("--sizes", o.sizes, "comma-separated grain counts; L = 12.39 sqrt(N/512)")->capture_default_str();
    app.add_option("--steps", o.steps, "timed steps per repeat")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--repeats", o.repeats, "repeats per size (ours and LAMMPS interleaved)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--lammps", o.lammps, "auto: run lmp if on PATH; on: require it; off: skip")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "on", "off"}));
    app.add_option("--json", o.json_file, "also write the results as JSON to this file");
    app.add_option("--tap-gamma", o.tap_gamma, "Gamma of the timed tap")->capture_default_str();
    app.add_option("--tap-relax", o.tap_relax, "relaxation time after the pulse in the timed tap [sqrt(d/g)]")
        ->capture_default_str();
    app.add_flag("!--no-tap", o.tap, "skip the tap timing");
    app.add_option("--seed", o.seed, "deposition seed of our pile")->capture_default_str();
    app.add_option("--reorder-interval", o.reorder_interval,
                   "PileDef::reorder_interval of our pile [steps]; 0 keeps the deposition's order (A/B)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--unsorted", o.unsorted,
                 "time our settled pile as the engine before the re-sort held it: grains in index (= deposition, "
                 "random in space) order, never re-sorted (A/B of PileDef::reorder_interval on the same pile)");
    app.add_flag("--bidisperse", o.bidisperse,
                 "also time a bidisperse pile (50:50 by number, diameter ratio 1.4, mean diameter d) of each N, "
                 "interleaved with the monodisperse one, and report its cost relative to it");
    app.add_option("--scaling", o.scaling,
                   "cost-versus-N table instead: comma-separated grain counts 512 k^2 (e.g. 512,2048,8192,32768), "
                   "piles made of copies of the settled N = 512 pile (see --shape), our engine only");
    app.add_option("--shape", o.shape,
                   "of the --scaling piles: square (k x k copies, N = 512 k^2, the paper's L ~ sqrt(N): deeper with "
                   "N) or wide (k copies side by side, N = 512 k, the tile's depth: the same work per grain)")
        ->capture_default_str()
        ->check(CLI::IsMember({"square", "wide"}));
    app.add_option("--lammps-inputs", o.lammps_inputs, "directory with gen_data.py, model.in, deposit.in, static.in")
        ->capture_default_str();
    app.add_option("--work-dir", o.work_dir, "scratch directory (LAMMPS logs, cached restarts)")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    std::string command_line;
    for (int k = 0; k < argc; ++k) command_line += (k ? " " : "") + std::string(argv[k]);
    try {
        return run(o, command_line);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_bench: error: %s\n", e.what());
        return 1;
    }
}
