// `arches run --shard i/n` and `arches merge` end to end: two shards merged are
// byte-identical to one whole run; bad shards and bad merges are refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
bool one_line_error(const CliResult& r) { return count_lines(r.err) == 1 && r.err.rfind("arches: error: ", 0) == 0; }
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The wall-clock files, as in the resume test; every other byte must match.

}  // namespace

TEST(ShardMerge, TwoShardsMergeToTheWholeRunByteForByte) {
    const fs::path dir = fresh_dir("shard");
    // 3 points x 2 replicas: the unit of a shard is a chain (point, replica).
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0, 8.0]", 0, 2, "", 2));
    const CliResult whole = run_cli({"run", sc.string(), "--out", (dir / "whole").string(), "--quiet", "--jobs", "1"});
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    for (const char* s : {"0/2", "1/2"}) {
        const std::string name = std::string("shard") + s[0];
        const CliResult r = run_cli({"run", sc.string(), "--out", (dir / name).string(), "--quiet", "--shard", s});
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    // Round robin over chains c = 3 r + k: shard 0/2 holds c = 0, 2, 4, i.e.
    // (point, replica) = (0, 0), (2, 0), (1, 1); shard 1/2 holds (1, 0), (0, 1), (2, 1).
    EXPECT_TRUE(fs::exists(dir / "shard0" / "point_000" / "replica_000" / "chain.json"));
    EXPECT_TRUE(fs::exists(dir / "shard0" / "point_001" / "replica_001" / "chain.json"));
    EXPECT_FALSE(fs::exists(dir / "shard0" / "point_001" / "replica_000"));
    EXPECT_TRUE(fs::exists(dir / "shard1" / "point_000" / "replica_001" / "chain.json"));
    EXPECT_FALSE(fs::exists(dir / "shard1" / "point_000" / "replica_000"));
    // No shard holds both replicas of a point, so none has a pooled point.json.
    for (const char* shard : {"shard0", "shard1"})
        for (const char* p : {"point_000", "point_001", "point_002"})
            EXPECT_FALSE(fs::exists(dir / shard / p / "point.json")) << shard << " " << p;
    const json s1 = json::parse(read_bytes(dir / "shard1" / "summary.json"));
    EXPECT_EQ(s1["shard"], "1/2");
    EXPECT_EQ(s1["status"], "complete");
    EXPECT_EQ(s1["points"][0]["status"], "partial");
    EXPECT_EQ(s1["points"][0]["replicas"][0]["status"], "other shard");
    EXPECT_EQ(s1["points"][0]["replicas"][1]["status"], "done");
    EXPECT_EQ(s1["points"][1]["replicas"][0]["status"], "done");
    // Resuming a shard as another shard would mix the assignments.
    const CliResult wrong =
        run_cli({"run", sc.string(), "--out", (dir / "shard1").string(), "--resume", "--shard", "0/2", "--quiet"});
    EXPECT_NE(wrong.exit_code, 0);
    EXPECT_TRUE(has(wrong.err, "--shard 1/2")) << wrong.err;

    // OUT may exist if it is empty.
    fs::create_directories(dir / "merged");
    const CliResult m = run_cli({"merge", "--out", (dir / "merged").string(), (dir / "shard1").string(),
                                 (dir / "shard0").string(), "--quiet"});
    ASSERT_EQ(m.exit_code, 0) << m.err;
    // Each point's result depends only on its own seed and Gamma, and the
    // analysis is recomputed from the same configurations, so every byte except
    // the timings is the same as the single-process run.
    const auto ref = tree(dir / "whole", kTimedFiles);
    const auto got = tree(dir / "merged", kTimedFiles);
    EXPECT_EQ(ref.size(), got.size());
    EXPECT_TRUE(ref.count("analysis.json"));
    for (const auto& [name, bytes] : ref) EXPECT_TRUE(got.count(name) && got.at(name) == bytes) << name << " differs";
    const json ms = json::parse(read_bytes(dir / "merged" / "summary.json"));
    const json ws = json::parse(read_bytes(dir / "whole" / "summary.json"));
    EXPECT_EQ(ms["status"], "complete");
    EXPECT_EQ(ms["scenario_hash"], ws["scenario_hash"]);
    ASSERT_EQ(ms["points"].size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(ms["points"][k]["status"], "done");
        EXPECT_EQ(ms["points"][k]["result"], ws["points"][k]["result"]) << k;
    }
    // The study's cost: the merged summary adds up its chains' CPU seconds.
    double cpu = 0.0;
    for (const json& p : ms["points"])
        for (const json& rep : p["replicas"]) cpu += rep["cpu_seconds"].get<double>();
    EXPECT_GT(cpu, 0.0);
    EXPECT_DOUBLE_EQ(ms["cpu_seconds"].get<double>(), cpu);
    // A merged directory is a whole run: resuming it changes nothing.
    const CliResult again = run_cli({"run", sc.string(), "--out", (dir / "merged").string(), "--resume", "--quiet"});
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(tree(dir / "merged", kTimedFiles), ref);

    // A missing chain: named, and OUT is not created (shard 0/2 lacks replica 1 of point 0 first).
    CliResult r = run_cli({"merge", "--out", (dir / "m1").string(), (dir / "shard0").string(), "--quiet"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line_error(r)) << r.err;
    EXPECT_TRUE(has(r.err, "point 0 (Gamma = 3), replica 1 is finished in none of the inputs")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "m1"));
    // The same chain twice.
    r = run_cli({"merge", "--out", (dir / "m2").string(), (dir / "shard0").string(), (dir / "shard1").string(),
                 (dir / "whole").string(), "--quiet"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(has(r.err, "point 0") && has(r.err, "in both")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "m2"));
    // A foreign directory (another taps_record): named, with both hashes; an
    // existing empty OUT stays empty.
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", (dir / "foreign").string(), "--quiet", "--shard", "1/2", "--set",
                       "protocol.taps_record=1"})
                  .exit_code,
              0);
    fs::create_directories(dir / "m3");
    r = run_cli({"merge", "--out", (dir / "m3").string(), (dir / "shard0").string(), (dir / "foreign").string(),
                 "--quiet"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line_error(r)) << r.err;
    EXPECT_TRUE(has(r.err, (dir / "foreign").string() + ": comes from another scenario")) << r.err;
    EXPECT_TRUE(fs::is_empty(dir / "m3"));
    // A non-empty OUT is never overwritten.
    r = run_cli({"merge", "--out", (dir / "merged").string(), (dir / "shard0").string(), (dir / "shard1").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(has(r.err, "not empty")) << r.err;
    EXPECT_EQ(tree(dir / "merged", kTimedFiles), ref);
    // Not a run directory at all.
    r = run_cli({"merge", "--out", (dir / "m4").string(), (dir / "shard0").string(), dir.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(has(r.err, "not an arches run directory")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "m4"));
    fs::remove_all(dir);
}

TEST(ShardMerge, BadShardValuesAreOneLineErrorsNamingTheOption) {
    const fs::path dir = fresh_dir("badshard");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0]", 0, 1));
    for (const std::string bad : {"3/2", "a/b", "0/0", "2/2", "-1/2", "1", "1/2/3", ""}) {
        const CliResult r = run_cli({"run", sc.string(), "--out", (dir / "o").string(), "--shard", bad});
        EXPECT_NE(r.exit_code, 0) << bad;
        EXPECT_TRUE(one_line_error(r)) << r.err;
        EXPECT_TRUE(has(r.err, "--shard") && has(r.err, "\"" + bad + "\"") && has(r.err, "i/n")) << r.err;
        EXPECT_FALSE(fs::exists(dir / "o")) << bad;
    }
    // start = previous chains the points of a replica, so a shard takes whole
    // replicas: more shards than replicas is refused, naming the option and the keys.
    const CliResult r = run_cli({"run", sc.string(), "--out", (dir / "o").string(), "--shard", "0/2", "--set",
                                 "protocol.start=previous"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(one_line_error(r)) << r.err;
    EXPECT_TRUE(has(r.err, "--shard 0/2") && has(r.err, "/protocol/start") && has(r.err, "/protocol/replicas"))
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "o"));
    fs::remove_all(dir);
}
