// `arches run` and `arches validate` end to end: outputs, --jobs, bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(RunCli, SweepWritesEveryOutputAndJobsDoNotChangeResults) {
    const fs::path dir = fresh_dir("run");
    // 2 points x 2 replicas.
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0, 8.0]", 1, 2, "", 2));
    const CliResult one = run_cli({"run", sc.string(), "--out", (dir / "j1").string(), "--jobs", "1", "--quiet"});
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_EQ(one.err, "");  // --quiet
    const CliResult two = run_cli({"run", sc.string(), "--out", (dir / "j2").string(), "--jobs", "2", "--quiet"});
    ASSERT_EQ(two.exit_code, 0) << two.err;
    // Fresh-deposition chains are independent: every output byte is the same for
    // any number of workers (summary.json differs only in jobs and timings).
    // checkpoint.bin holds wall-clock timings; everything else is compared.
    const auto t1 = tree(dir / "j1", kTimedFiles);
    const auto t2 = tree(dir / "j2", kTimedFiles);
    EXPECT_EQ(t1.size(), t2.size());
    for (const auto& [name, bytes] : t1) EXPECT_TRUE(t2.count(name) && t2.at(name) == bytes) << name;

    for (const char* p : {"point_000/replica_000", "point_000/replica_001", "point_001/replica_000",
                          "point_001/replica_001"}) {
        const fs::path pd = dir / "j1" / p;
        // Header + deposition + 1 discarded + 2 recorded taps.
        EXPECT_EQ(count_lines(read_bytes(pd / "taps.csv")), 1 + 4) << p;
        // configurations.bin: 2 frames of 72 + 48 N + 96 C bytes; walk the headers.
        const std::string cfg = read_bytes(pd / "configurations.bin");
        size_t pos = 0;
        int frames = 0;
        while (pos < cfg.size()) {
            ASSERT_EQ(cfg.compare(pos, 8, "ARCHCFG1"), 0);
            int32_t n, c;
            std::memcpy(&n, cfg.data() + pos + 64, 4);
            std::memcpy(&c, cfg.data() + pos + 68, 4);
            EXPECT_EQ(n, 40);
            EXPECT_GT(c, 40);  // a static pile has > N contacts (coordination > 2)
            pos += 72 + 48 * static_cast<size_t>(n) + 96 * static_cast<size_t>(c);
            ++frames;
        }
        EXPECT_EQ(pos, cfg.size());
        EXPECT_EQ(frames, 2);
        EXPECT_EQ(count_lines(read_bytes(pd / "dump.lammpstrj")), 2 * (9 + 40));
        const json cj = json::parse(read_bytes(pd / "chain.json"));
        EXPECT_EQ(cj["taps_recorded"], 2);
        // phi of a small 2D disk pile with walls: 0.6 < phi < 0.91.
        EXPECT_GT(cj["phi"]["mean"].get<double>(), 0.6);
        EXPECT_LT(cj["phi"]["mean"].get<double>(), 0.91);
    }
    // point.json pools the two replicas: the mean of their means.
    for (const char* p : {"point_000", "point_001"}) {
        const json pj = json::parse(read_bytes(dir / "j1" / p / "point.json"));
        const json c0 = json::parse(read_bytes(dir / "j1" / p / "replica_000" / "chain.json"));
        const json c1 = json::parse(read_bytes(dir / "j1" / p / "replica_001" / "chain.json"));
        EXPECT_EQ(pj["replicas"], 2);
        EXPECT_EQ(pj["taps_recorded"], 4);
        EXPECT_NEAR(pj["phi"]["mean"].get<double>(),
                    0.5 * (c0["phi"]["mean"].get<double>() + c1["phi"]["mean"].get<double>()), 1e-15);
        EXPECT_TRUE(pj["steady_state"].contains("steady"));
    }
    const json summary = json::parse(read_bytes(dir / "j1" / "summary.json"));
    EXPECT_EQ(summary["status"], "complete");
    EXPECT_EQ(summary["replicas"], 2);
    EXPECT_EQ(summary["points"].size(), 2u);
    // Chain (k, r) deposits with seed + k + 2^32 r.
    EXPECT_EQ(summary["points"][1]["replicas"][0]["seed"], 2);
    EXPECT_EQ(summary["points"][1]["replicas"][1]["seed"], 2 + (int64_t{1} << 32));
    EXPECT_EQ(summary["points"][1]["status"], "done");
    EXPECT_EQ(summary["scenario_hash"].get<std::string>().size(), 16u);
    // The resolved scenario is written beside the results and is itself valid.
    const CliResult v = run_cli({"validate", (dir / "j1" / "scenario.resolved.json").string()});
    EXPECT_EQ(v.exit_code, 0) << v.err;
    // Resuming a complete run changes nothing.
    const CliResult again = run_cli({"run", sc.string(), "--out", (dir / "j1").string(), "--resume", "--quiet"});
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(tree(dir / "j1", kTimedFiles), t1);
    fs::remove_all(dir);
}

TEST(RunCli, BadInputGivesOneLineErrorsAndTouchesNoResult) {
    const fs::path dir = fresh_dir("bad");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0]", 0, 1));
    auto one_line = [](const CliResult& r) { return count_lines(r.err) == 1 && r.err.rfind("arches: error: ", 0) == 0; };

    CliResult r = run_cli({"run", (dir / "missing.json").string(), "--out", (dir / "o").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line(r)) << r.err;
    EXPECT_NE(r.err.find("missing.json"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "o"));

    write_file(dir / "broken.json", "{\"protocol\": ");
    r = run_cli({"validate", (dir / "broken.json").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line(r)) << r.err;
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos);

    r = run_cli({"validate", sc.string(), "--set", "protocol.gamma=[3, -2]"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("/protocol/gamma/1"), std::string::npos) << r.err;

    // A non-empty --out without --resume: refused, the existing file untouched.
    fs::create_directories(dir / "full");
    write_file(dir / "full" / "keep.txt", "precious");
    r = run_cli({"run", sc.string(), "--out", (dir / "full").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line(r)) << r.err;
    EXPECT_EQ(read_bytes(dir / "full" / "keep.txt"), "precious");
    EXPECT_FALSE(fs::exists(dir / "full" / "summary.json"));
    // ... and --resume into a directory that is not an arches run is refused too.
    r = run_cli({"run", sc.string(), "--out", (dir / "full").string(), "--resume"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_FALSE(fs::exists(dir / "full" / "summary.json"));

    // An unwritable --out (below a regular file).
    r = run_cli({"run", sc.string(), "--out", (dir / "full" / "keep.txt" / "sub").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line(r)) << r.err;

    // A different scenario cannot resume a run.
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", (dir / "ok").string(), "--quiet"}).exit_code, 0);
    r = run_cli({"run", sc.string(), "--out", (dir / "ok").string(), "--resume", "--set", "protocol.taps_record=2"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("differs"), std::string::npos) << r.err;
    fs::remove_all(dir);
}

TEST(RunCli, BlowUpStopsWithTheTapAndStepAndKeepsTheCheckpoint) {
    // A soft contact (k_n = 50 mg/d) under a strong tap overlaps beyond
    // max_overlap = 0.05 d: the run must stop, name the tap and step, and say failed.
    const fs::path dir = fresh_dir("fault");
    const fs::path sc = write_file(dir / "soft.json", tiny_scenario("[3.0]", 0, 2));
    const CliResult r = run_cli({"run", sc.string(), "--out", (dir / "o").string(), "--quiet", "--set",
                                 "contact_law.normal_stiffness=50", "--set", "system.max_overlap=0.05"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("tap 0, step"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("checkpoint"), std::string::npos) << r.err;
    const json summary = json::parse(read_bytes(dir / "o" / "summary.json"));
    EXPECT_EQ(summary["status"], "failed");
    fs::remove_all(dir);
}

TEST(RunCli, PreviousStartContinuesTheLastPointsPile) {
    const fs::path dir = fresh_dir("prev");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0]", 0, 1));
    const CliResult r = run_cli({"run", sc.string(), "--out", (dir / "o").string(), "--quiet", "--jobs", "2",
                                 "--set", "protocol.start=previous"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string first = read_bytes(dir / "o" / "point_000" / "replica_000" / "taps.csv");
    const std::string second = read_bytes(dir / "o" / "point_001" / "replica_000" / "taps.csv");
    EXPECT_EQ(count_lines(first), 1 + 2);   // deposition + 1 tap
    EXPECT_EQ(count_lines(second), 1 + 1);  // no deposition: tap 1 only
    // Point 1's tap 1 starts at the step where point 0's last tap ended.
    auto field = [](const std::string& line, int k) {
        std::stringstream s(line);
        std::string f;
        for (int i = 0; i <= k; ++i) std::getline(s, f, ',');
        return std::stoll(f);
    };
    auto last_line = [](const std::string& csv) {
        const size_t end = csv.rfind('\n', csv.size() - 2);
        return csv.substr(end + 1);
    };
    const std::string a = last_line(first), b = last_line(second);
    EXPECT_EQ(field(b, 0), 1);
    EXPECT_EQ(field(b, 3), field(a, 3) + field(a, 4));  // start_step = previous start + settle_steps
    fs::remove_all(dir);
}
