// `arches report` on a tiny run made here with the library: a 160-grain pile
// tapped 3 times at each of 3 intensities, analysed by RunAnalysis (slab moved to
// 4 d deep so this short pile has one). Checks that every figure exists as PNG and
// SVG, has the pixel size the report promises, and is a real plot (not blank, with
// coloured data on it), and that the report's table agrees with analysis.json.
// The run has one replica per point, so every verdict must be "not resolved"
// (the claim rules themselves are tested on hand-made files: tools/report/tests).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "arches/box_motion.h"
#include "arches/pile.h"
#include "arches/analysis_files.h"
#include "arches/run_analysis.h"
#include "arches/scene.h"
#include "nlohmann/json.hpp"

namespace fs = std::filesystem;

namespace {

// The figure files and their pixel sizes (tools/report/arches_report/style.py:
// FIGURE_SIZES in inches x DPI = 100; fixed, no tight bounding box).
const std::map<std::string, std::pair<int, int>> kFigures{
    {"fig1_snapshots", {1200, 750}},   {"fig2_phi_arches", {1200, 400}},   {"fig3_normal_force", {1100, 450}},
    {"fig4_msc_forces", {1100, 450}},  {"fig5_force_pdfs", {1100, 450}},   {"fig6_stress_means", {1100, 450}},
    {"fig7_stress_pdfs", {1100, 450}}, {"fig1_snapshots_psi6", {1200, 750}}, {"phi_psi6", {900, 550}},
    {"wall_loads", {1300, 450}}};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Width and height from the PNG signature and IHDR chunk (bytes 16-23, big endian).
bool png_size(const fs::path& p, int& w, int& h) {
    const std::string b = slurp(p);
    static const char sig[] = "\x89PNG\r\n\x1a\n";
    if (b.size() < 24 || b.compare(0, 8, std::string(sig, 8)) != 0 || b.compare(12, 4, "IHDR") != 0) return false;
    auto be32 = [&](size_t o) {
        return (static_cast<uint32_t>(static_cast<unsigned char>(b[o])) << 24) |
               (static_cast<uint32_t>(static_cast<unsigned char>(b[o + 1])) << 16) |
               (static_cast<uint32_t>(static_cast<unsigned char>(b[o + 2])) << 8) |
               static_cast<uint32_t>(static_cast<unsigned char>(b[o + 3]));
    };
    w = static_cast<int>(be32(16));
    h = static_cast<int>(be32(20));
    return true;
}

// The same interpreter choice as `arches report` (apps/arches/cmd_report.cpp).
std::string python_with_matplotlib() {
    std::vector<std::string> c;
    if (const char* env = std::getenv("ARCHES_PYTHON"); env && *env) c.emplace_back(env);
    c.emplace_back("/usr/bin/python3");
    c.emplace_back("python3");
    for (const std::string& py : c)
        if (std::system((py + " -c 'import matplotlib, numpy' >/dev/null 2>&1").c_str()) == 0) return py;
    return "";
}

// A real (tiny) run: deposit, then 3 recorded taps at each Gamma, continuing the
// same pile from one Gamma to the next (the protocol's "previous" start).
void make_tiny_run(const fs::path& dir) {
    arches::PileDef def;  // paper's model, L = 12.39 d
    arches::Pile pile(def);
    arches::DepositionDef dep;
    dep.grain_count = 160;
    dep.seed = 11;
    arches::deposit_dilute(pile, dep);
    arches::RestCriterion rest;
    rest.max_time = 40.0;  // a tap of this small pile settles in ~5-15 time units
    arches::run_until_rest(pile, rest);

    arches::PointAnalysisDef adef;
    adef.slab_depth = 4.0;  // the pile is ~12 d tall: the paper's 35 d slab would be empty
    adef.slab_width = 4.0;
    adef.tail.min_tail_samples = 10;
    adef.tail.bootstrap_replicates = 20;
    const std::vector<double> gammas{2.0, 5.0, 12.0};
    arches::RunAnalysis analysis(gammas, 1, adef);
    for (size_t k = 0; k < gammas.size(); ++k)
        for (int tap = 1; tap <= 3; ++tap) {
            const arches::BoxPulse pulse = arches::BoxPulse::tap(gammas[k], pile.time());
            pile.set_box_pulse(pulse);
            pile.step(static_cast<int64_t>(std::ceil(pulse.duration() / def.time_step)));
            arches::run_until_rest(pile, rest);
            analysis.on_recorded_tap({k, 0}, tap, pile.configuration());
        }
    write_analysis(dir.string(), analysis.summarize());
}

}  // namespace

TEST(Report, RendersEveryFigureFromATinyRun) {
    const std::string python = python_with_matplotlib();
    ASSERT_FALSE(python.empty()) << "python3 with matplotlib and numpy is required (tools/install_deps.sh)";
    const fs::path dir = fs::temp_directory_path() / ("arches_test_report_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    make_tiny_run(dir / "run");
    ASSERT_TRUE(fs::is_regular_file(dir / "run" / "analysis.json"));

    const std::string cmd = std::string(ARCHES_CLI) + " report " + (dir / "run").string() + " --out " +
                            (dir / "report").string() + " --format png,svg > " + (dir / "log.txt").string() +
                            " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "log.txt");
    const fs::path figs = dir / "report" / "figures";

    std::string stats_cmd = python + " " + ARCHES_SOURCE_DIR + "/tools/report/image_stats.py";
    for (const auto& [name, size] : kFigures) {
        const fs::path png = figs / (name + ".png");
        ASSERT_TRUE(fs::is_regular_file(png)) << png;
        EXPECT_TRUE(fs::is_regular_file(figs / (name + ".svg"))) << name;
        int w = 0, h = 0;
        ASSERT_TRUE(png_size(png, w, h)) << png << " is not a PNG";
        EXPECT_EQ(w, size.first) << name;   // exact: fixed figure size x DPI
        EXPECT_EQ(h, size.second) << name;
        stats_cmd += " " + png.string();
    }
    stats_cmd += " > " + (dir / "stats.jsonl").string();
    ASSERT_EQ(std::system(stats_cmd.c_str()), 0);
    std::ifstream stats(dir / "stats.jsonl");
    std::string line;
    int decoded = 0;
    while (std::getline(stats, line)) {
        const auto j = nlohmann::json::parse(line);
        ++decoded;
        const std::string file = j["file"];
        // A blank white image has variance 0; a plot with axes, text and data
        // measured 0.02-0.2 here. 1e-3 also fails a nearly empty canvas.
        EXPECT_GT(j["grey_variance"].get<double>(), 1e-3) << file;
        // Axes and text are black/grey: coloured pixels mean data was drawn
        // (blue/red markers, coloured disks; in Fig. 2, black as in the paper,
        // the amber Gamma_min marker). 5e-4 = ~250 pixels of ~5e5; measured
        // 7.6e-4 (Fig. 2) to 0.14 (Fig. 1).
        EXPECT_GT(j["coloured_fraction"].get<double>(), 5e-4) << file;
        // (The same figures drawn from a run without points, frames and "not
        // available" text only, have no coloured pixel at all.)
    }
    EXPECT_EQ(decoded, static_cast<int>(kFigures.size()));

    // The report and its table: one row per claim, and the arch-size claim
    // carries analysis.json's largest arch.
    const std::string md = slurp(dir / "report" / "report.md");
    EXPECT_NE(md.find("| the paper's statement |"), std::string::npos);
    EXPECT_NE(md.find("What this run did not reproduce"), std::string::npos);
    EXPECT_NE(md.find("What this run can and cannot show"), std::string::npos);
    EXPECT_NE(md.find("M = 1 replica per"), std::string::npos);  // the header states M and the caveat
    EXPECT_NE(md.find("only a lower bound"), std::string::npos);
    EXPECT_TRUE(fs::is_regular_file(dir / "report" / "report.html"));
    const auto analysis = nlohmann::json::parse(slurp(dir / "run" / "analysis.json"));
    int largest = 0;
    for (const auto& p : analysis["points"]) largest = std::max(largest, p["largest_arch"].get<int>());
    const auto report = nlohmann::json::parse(slurp(dir / "report" / "report.json"));
    bool found = false;
    for (const auto& c : report["claims"])
        if (c["figure"] == "Fig. 2c") {
            found = true;
            EXPECT_NE(c["number"].get<std::string>().find("largest arch: " + std::to_string(largest) + " grains"),
                      std::string::npos);
            // One replica: its numbers are shown, but no verdict rests on them.
            EXPECT_EQ(c["verdict"], "not resolved");
            EXPECT_NE(c["reason"].get<std::string>().find("M = 1"), std::string::npos) << c["reason"];
        }
    EXPECT_TRUE(found);
    for (const auto& c : report["claims"]) EXPECT_EQ(c["verdict"], "not resolved") << c["key"];
    // At least every statement listed in the issue (14) is in the table.
    EXPECT_GE(report["claims"].size(), 14u);
    if (!std::getenv("ARCHES_TEST_KEEP")) fs::remove_all(dir);  // keep it to look at the figures
}
