// `arches run --resume --extend`: a finished run whose scenario raises
// protocol.taps_record continues every chain, and ends byte for byte as the run
// planned that long from the start (all but the timings in summary.json and the
// checkpoints). Every other change is refused, naming the key, and leaves the
// run untouched.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using namespace arches_test;

namespace {

// Two points, two replicas: the extension continues four independent chains.
std::string two_point_scenario(const std::string& start = "") {
    return R"({"name": "tiny", "system": {"grains": 40, "box_width": 5.0},
      "protocol": {"gamma": [3.0, 5.0], "taps_discard": 1, "taps_record": 2, "replicas": 2)" + start + R"(},
      "output": {"dump": "lammps"}})";
}

// Timings, and the scenario hashes of the checkpoints written before an extension.
const std::vector<std::string> kTimings = {"summary.json", "checkpoint.bin", "checkpoint.discarded.bin", "extensions.json"};

CliResult run(const fs::path& sc, const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"run", sc.string(), "--out", out.string(), "--quiet", "--jobs", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args);
}

}  // namespace

TEST(Extend, AnExtendedRunIsTheRunPlannedThatLong) {
    const fs::path dir = fresh_dir("extend");
    const fs::path sc = write_file(dir / "tiny.json", two_point_scenario());
    ASSERT_EQ(run(sc, dir / "planned", {"--set", "protocol.taps_record=4"}).exit_code, 0);
    ASSERT_EQ(run(sc, dir / "run", {}).exit_code, 0);
    const std::string hash_before = nlohmann::json::parse(read_bytes(dir / "run" / "summary.json"))["scenario_hash"];
    // Twice, 2 -> 3 -> 4: a second extension continues from the first's checkpoints.
    for (const char* n : {"3", "4"}) {
        const CliResult r = run(sc, dir / "run", {"--resume", "--extend", "--set", std::string("protocol.taps_record=") + n});
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const auto want = tree(dir / "planned", kTimings), got = tree(dir / "run", kTimings);
    EXPECT_TRUE(changed_files(want, got).empty()) << ::testing::PrintToString(changed_files(want, got));
    EXPECT_EQ(nlohmann::json::parse(read_bytes(dir / "run" / "summary.json"))["status"], "complete");
    EXPECT_EQ(nlohmann::json::parse(read_bytes(dir / "run" / "summary.json"))["scenario_hash"],
              nlohmann::json::parse(read_bytes(dir / "planned" / "summary.json"))["scenario_hash"]);
    const nlohmann::json ext = nlohmann::json::parse(read_bytes(dir / "run" / "extensions.json"))["extensions"];
    ASSERT_EQ(ext.size(), 2u);
    EXPECT_EQ(ext[0]["taps_record_before"], 2);
    EXPECT_EQ(ext[0]["taps_record_after"], 3);
    EXPECT_EQ(ext[0]["scenario_hash_before"], hash_before);
    EXPECT_EQ(ext[0]["scenario_before"]["protocol"]["taps_record"], 2);
    EXPECT_EQ(ext[1]["taps_record_before"], 3);
    EXPECT_EQ(ext[1]["taps_record_after"], 4);
}

TEST(Extend, EveryOtherChangeIsRefusedAndTheRunIsUntouched) {
    const fs::path dir = fresh_dir("extend_refused");
    const fs::path sc = write_file(dir / "tiny.json", two_point_scenario());
    const fs::path out = dir / "run";
    ASSERT_EQ(run(sc, out, {}).exit_code, 0);
    const auto before = tree(out, {});
    struct Case {
        std::vector<std::string> args;
        std::string says;
    };
    const std::vector<Case> cases = {
        {{"--resume", "--set", "protocol.taps_record=4"}, "at /protocol/taps_record (2 -> 4); add --extend"},
        {{"--resume", "--extend", "--set", "protocol.taps_record=1"}, "extended, not shortened"},
        {{"--resume", "--extend", "--set", "protocol.taps_record=4", "--set", "protocol.taps_discard=2"},
         "at /protocol/taps_discard"},
        {{"--resume", "--extend", "--set", "protocol.gamma=[3.0]"}, "at /protocol/gamma"},
        {{"--extend", "--set", "protocol.taps_record=4"}, "--extend together with --resume"},
    };
    for (const Case& c : cases) {
        const CliResult r = run(sc, out, c.args);
        EXPECT_NE(r.exit_code, 0) << ::testing::PrintToString(c.args);
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_TRUE(changed_files(before, tree(out, {})).empty()) << ::testing::PrintToString(c.args);
    }
}

TEST(Extend, ChainsThatStartFromThePointBeforeCannotBeExtended) {
    const fs::path dir = fresh_dir("extend_previous");
    const fs::path sc = write_file(dir / "tiny.json", two_point_scenario(R"(, "start": "previous")"));
    const fs::path out = dir / "run";
    ASSERT_EQ(run(sc, out, {}).exit_code, 0);
    const auto before = tree(out, {});
    const CliResult r = run(sc, out, {"--resume", "--extend", "--set", "protocol.taps_record=4"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--extend needs /protocol/start \"fresh\""), std::string::npos) << r.err;
    EXPECT_TRUE(changed_files(before, tree(out, {})).empty());
}
