// What a run that goes wrong says (summary.json's status and message, the
// exit code, the one-line error) and what it leaves: an analysis that fails
// after the simulation, a blow-up before any checkpoint, a corrupt checkpoint,
// and a chain whose every recorded tap hit the settling cap.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

bool one_error_line(const CliResult& r) { return count_lines(r.err) == 1 && r.err.rfind("arches: error: ", 0) == 0; }

json summary_of(const fs::path& run) { return json::parse(read_bytes(run / "summary.json")); }

/// The error line without its "arches: error: " prefix and newline.
std::string error_text(const CliResult& r) {
    const std::string prefix = "arches: error: ";
    if (r.err.rfind(prefix, 0) != 0 || r.err.empty() || r.err.back() != '\n') return r.err;
    return r.err.substr(prefix.size(), r.err.size() - prefix.size() - 1);
}

}  // namespace

// (a) The analysis is written after every chain is done and before the run is
// marked complete. Here it cannot be written (a directory stands where
// analysis.json goes), so the run must end "failed" with the reason, exit 1,
// and write nothing else (chain.json and point.json are rewritten to the same
// bytes); on the earlier version it said "complete" with no analysis. Once the
// obstacle is gone, --resume completes it.
TEST(RunStatus, AnalysisThatFailsAfterTheSimulationFailsTheRun) {
    const fs::path dir = fresh_dir("status_analysis");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0]", 0, 2));
    const fs::path run = dir / "run";
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", run.string(), "--quiet", "--no-analysis"}).exit_code, 0);
    fs::create_directories(run / "analysis.json");
    const auto before = tree(run, {"summary.json"});

    const CliResult r = run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet", "--bootstrap", "0"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    EXPECT_EQ(error_text(r).rfind("the simulation finished, but writing its analysis failed: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find((run / "analysis.json").string()), std::string::npos) << r.err;
    const json s = summary_of(run);
    EXPECT_EQ(s["status"], "failed");
    EXPECT_EQ(s.value("message", std::string()), error_text(r));
    EXPECT_EQ(changed_files(before, tree(run, {"summary.json"})), std::vector<std::string>{});

    fs::remove(run / "analysis.json");
    const CliResult again = run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet", "--bootstrap", "0"});
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(summary_of(run)["status"], "complete");
    EXPECT_TRUE(fs::is_regular_file(run / "analysis.json"));
    fs::remove_all(dir);
}

// (b) A soft contact blows up while the deposition settles (tap 0), before the
// chain's first checkpoint: the error and summary.json must say that there is
// no checkpoint, not point to a "last good checkpoint" that does not exist
// (what the earlier version said).
TEST(RunStatus, BlowUpBeforeTheFirstCheckpointClaimsNone) {
    const fs::path dir = fresh_dir("status_blowup");
    const fs::path sc = write_file(dir / "soft.json", tiny_scenario("[3.0]", 0, 2));
    const fs::path run = dir / "run";
    const CliResult r = run_cli({"run", sc.string(), "--out", run.string(), "--quiet", "--set",
                                 "contact_law.normal_stiffness=50", "--set", "system.max_overlap=0.05"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    EXPECT_EQ(error_text(r).rfind("point 0 (Gamma = 3), replica 0: tap 0, step ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("; it had written no checkpoint yet"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("last good checkpoint"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(run / "point_000" / "replica_000" / "checkpoint.bin"));
    const json s = summary_of(run);
    EXPECT_EQ(s["status"], "failed");
    EXPECT_EQ(s.value("message", std::string()), error_text(r));
    EXPECT_EQ(s["points"][0]["replicas"][0]["status"], "failed");
    for (const auto& e : fs::recursive_directory_iterator(run)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    fs::remove_all(dir);
}

// (c) A chain interrupted (SIGINT) after its first tap, its checkpoint then
// damaged in the magic, the format version, the payload and the checksum: each
// --resume exits 1 with one line naming the checkpoint and saying it cannot be
// resumed from, never "the last good checkpoint" (the earlier version's words
// for the file it had just failed to read), and changes nothing but
// summary.json ("failed", with that message): taps.csv and the other files are
// not truncated to the damaged checkpoint's lengths. With the checkpoint
// restored the run resumes to completion.
TEST(RunStatus, CorruptCheckpointIsNotCalledGood) {
    const fs::path dir = fresh_dir("status_corrupt");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 3));
    const fs::path run = dir / "run";
    const fs::path chain = run / "point_000" / "replica_000";
    const pid_t pid = spawn_cli({"run", sc.string(), "--out", run.string(), "--quiet"}, dir / "o", dir / "e");
    ChildGuard guard(pid);
    ASSERT_TRUE(wait_until([&] { return settled_rows(chain / "taps.csv") >= 2; }));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    const CliResult stopped = wait_cli(pid, dir / "o", dir / "e");
    guard.release();
    ASSERT_EQ(stopped.exit_code, 130) << stopped.err;
    const fs::path ck = chain / "checkpoint.bin";
    const std::string good = read_bytes(ck);
    ASSERT_GT(good.size(), 64u);

    for (const size_t at : {size_t{0}, size_t{8}, good.size() / 2, good.size() - 1}) {
        SCOPED_TRACE("byte " + std::to_string(at) + " flipped");
        std::string bad = good;
        bad[at] = static_cast<char>(bad[at] ^ 0x40);
        write_file(ck, bad);
        const auto before = tree(run, {"summary.json"});
        const CliResult r = run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet"});
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_TRUE(one_error_line(r)) << r.err;
        EXPECT_EQ(error_text(r).rfind("point 0 (Gamma = 4), replica 0: " + ck.string() + ": ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find("; the chain cannot be resumed from it (delete " + chain.string()), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("good checkpoint"), std::string::npos) << r.err;
        const json s = summary_of(run);
        EXPECT_EQ(s["status"], "failed");
        EXPECT_EQ(s.value("message", std::string()), error_text(r));
        EXPECT_EQ(changed_files(before, tree(run, {"summary.json"})), std::vector<std::string>{});
    }
    write_file(ck, good);
    const CliResult r = run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(summary_of(run)["status"], "complete");
    fs::remove_all(dir);
}

// A chain none of whose recorded configurations is certified static (every
// recorded tap hit /equilibrium/max_settle_time) is no result: the run fails
// with one line saying so, writes no chain.json, point.json or result (none
// with a "steady" verdict on capped taps), and --resume gives the same answer
// without changing a byte but summary.json.
// Two ways to get there: a cap too short for anything to settle (0.5: the
// deposition and every tap are capped), and a cap (16) that the deposition of
// these 40 grains meets (13.4) but no tap at Gamma = 30 does (about 20). The
// second ended "complete" (exit 0, a point.json of capped taps) while the
// check counted the deposition among the taps.
TEST(RunStatus, EveryRecordedTapCappedFailsTheRun) {
    const fs::path dir = fresh_dir("status_capped");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 1, 3));
    const struct {
        const char* name;
        std::vector<std::string> sets;
        std::string what;
    } cases[] = {
        {"nothing settles",
         {"--set", "equilibrium.max_settle_time=0.5", "--set", "equilibrium.window=0.1"},
         "point 0 (Gamma = 4), replica 0: every recorded tap (3) hit the settling cap /equilibrium/max_settle_time = "
         "0.5 (5 of the chain's 5 settles did), so no configuration of this chain is certified static"},
        {"only the deposition settles",
         {"--set", "protocol.gamma=[30]", "--set", "equilibrium.max_settle_time=16"},
         "point 0 (Gamma = 30), replica 0: every recorded tap (3) hit the settling cap /equilibrium/max_settle_time = "
         "16 (4 of the chain's 5 settles did), so no configuration of this chain is certified static"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path run = dir / (c.name[0] == 'n' ? "none" : "deposition");
        std::vector<std::string> args = {"run", sc.string(), "--out", run.string(), "--quiet", "--bootstrap", "0"};
        args.insert(args.end(), c.sets.begin(), c.sets.end());
        const CliResult r = run_cli(args);
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_TRUE(one_error_line(r)) << r.err;
        EXPECT_EQ(error_text(r).rfind(c.what, 0), 0u) << r.err;
        const json s = summary_of(run);
        EXPECT_EQ(s["status"], "failed");
        EXPECT_EQ(s.value("message", std::string()), error_text(r));
        EXPECT_EQ(s["points"][0]["status"], "failed");
        EXPECT_FALSE(s["points"][0].contains("result"));
        // Nothing about the chain looks done or steady: no chain.json, no result in summary.json.
        EXPECT_FALSE(s["points"][0]["replicas"][0].contains("result"));
        EXPECT_EQ(s.dump().find("\"steady\":true"), std::string::npos);
        EXPECT_FALSE(fs::exists(run / "point_000" / "replica_000" / "chain.json"));
        EXPECT_FALSE(fs::exists(run / "point_000" / "point.json"));
        EXPECT_FALSE(fs::exists(run / "analysis.json"));

        args.push_back("--resume");
        const auto before = tree(run, {"summary.json"});
        const CliResult again = run_cli(args);
        EXPECT_EQ(again.exit_code, 1);
        EXPECT_EQ(again.err, r.err);
        EXPECT_EQ(summary_of(run)["status"], "failed");
        EXPECT_EQ(changed_files(before, tree(run, {"summary.json"})), std::vector<std::string>{});
    }
    fs::remove_all(dir);
}
