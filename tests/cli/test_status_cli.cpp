// `arches status` (arches/run_progress.h): a run is "running (PID p)" while its
// process holds the directory, "stopped" once that process is killed, though
// summary.json still says running, and "complete" once --resume finishes it; another
// writer is named with its command; the taps count the deposition and every settled
// tap; shards add up; CPU time is counted over the chains that recorded it; --json
// says the same for scripts; a directory that is not a run is one error line.
#include <gtest/gtest.h>

#include <signal.h>

#include <nlohmann/json.hpp>

#include "arches/run_lock.h"
#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

json status_json(const std::vector<std::string>& dirs) {
    std::vector<std::string> args = {"status", "--json"};
    args.insert(args.end(), dirs.begin(), dirs.end());
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
}

// A finished run of one point and two replicas (a discarded tap, two recorded) in
// `dir`/run, without its analysis: what the tests below edit to make their cases.
fs::path two_replica_run(const fs::path& dir) {
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 1, 2, "", 2));
    const fs::path run = dir / "run";
    EXPECT_EQ(run_cli({"run", sc.string(), "--out", run.string(), "--quiet", "--no-analysis"}).exit_code, 0);
    return run;
}

}  // namespace

TEST(StatusCommand, RunningThenStoppedByAKillThenComplete) {
    const fs::path dir = fresh_dir("status_kill");
    // 1 deposition + 0 discarded + 30 recorded taps: long enough to be caught running.
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 30));
    const fs::path run = dir / "run";
    const pid_t pid = spawn_cli({"run", sc.string(), "--out", run.string(), "--quiet"}, dir / "o1", dir / "e1");
    ChildGuard guard(pid);
    ASSERT_TRUE(wait_until([&] { return settled_rows(run / "point_000" / "replica_000" / "taps.csv") >= 2; }));
    const CliResult live = run_cli({"status", run.string()});
    EXPECT_EQ(live.exit_code, 0) << live.err;
    EXPECT_NE(live.out.find(run.string() + ": running (PID " + std::to_string(pid) + ")"), std::string::npos)
        << live.out;
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    const CliResult killed = wait_cli(pid, dir / "o1", dir / "e1");
    guard.release();
    ASSERT_EQ(killed.killed_by, SIGKILL) << "the run finished before it was killed";
    ASSERT_EQ(json::parse(read_bytes(run / "summary.json"))["status"], "running");  // what the kill left

    const json stopped = status_json({run.string()});
    ASSERT_EQ(stopped.size(), 1u);
    EXPECT_EQ(stopped[0]["state"], "stopped");
    EXPECT_EQ(stopped[0]["writer_pid"], 0);
    EXPECT_EQ(stopped[0]["taps_planned"], 31);
    // What taps.csv holds (summary.json lags until the next checkpoint), short of the end.
    EXPECT_EQ(stopped[0]["taps_settled"].get<int>(), settled_rows(run / "point_000" / "replica_000" / "taps.csv"));
    EXPECT_GE(stopped[0]["taps_settled"].get<int>(), 2);
    EXPECT_LT(stopped[0]["taps_settled"].get<int>(), 31);
    const CliResult text = run_cli({"status", run.string()});
    EXPECT_NE(text.out.find("stopped, resume it with `arches run SCENARIO --out " + run.string() + " --resume` "
                            "(this build computes its chains the same way)"),
              std::string::npos)
        << text.out;
    // Had another build begun it, this one could not resume it (arches/physics_fingerprint.h).
    const std::string summary_text = read_bytes(run / "summary.json");
    json other = json::parse(summary_text);
    const std::string mine = other["physics_fingerprint"];
    other["physics_fingerprint"] = "0123456789abcdef";
    write_file(run / "summary.json", other.dump(2) + "\n");
    const CliResult foreign = run_cli({"status", run.string()});
    EXPECT_NE(foreign.out.find("--resume` with the build that began it: this build's physics fingerprint " + mine +
                               " is not its 0123456789abcdef"),
              std::string::npos)
        << foreign.out;
    write_file(run / "summary.json", summary_text);

    ASSERT_EQ(run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet"}).exit_code, 0);
    const json done = status_json({run.string()});
    EXPECT_EQ(done[0]["state"], "complete");
    EXPECT_EQ(done[0]["taps_settled"], 31);
    EXPECT_GT(done[0]["cpu_seconds"].get<double>(), 0.0);
    const CliResult final_text = run_cli({"status", run.string()});
    EXPECT_NE(final_text.out.find(": complete: 31 of 31 taps settled (100 %)"), std::string::npos) << final_text.out;
    EXPECT_NE(final_text.out.find("  Gamma = 4: 1 done\n"), std::string::npos) << final_text.out;
    fs::remove_all(dir);
}

TEST(StatusCommand, ShardsAddUp) {
    const fs::path dir = fresh_dir("status_shards");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0]", 1, 2));
    const fs::path a = dir / "shard_0", b = dir / "shard_1";
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", a.string(), "--shard", "0/2", "--quiet", "--no-analysis"}).exit_code, 0);
    const CliResult missing = run_cli({"status", a.string(), b.string() + "_missing"});  // not a run
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
    EXPECT_NE(missing.err.find(b.string() + "_missing/summary.json: cannot be read"), std::string::npos) << missing.err;

    ASSERT_EQ(run_cli({"run", sc.string(), "--out", b.string(), "--shard", "1/2", "--quiet", "--no-analysis"}).exit_code, 0);
    const json both = status_json({a.string(), b.string()});
    ASSERT_EQ(both.size(), 2u);
    for (const json& s : both) {
        EXPECT_EQ(s["state"], "complete");
        ASSERT_EQ(s["chains"].size(), 1u);  // each shard counts its own chain, not the other's
        EXPECT_EQ(s["taps_settled"], 4);    // deposition + 1 discarded + 2 recorded
    }
    EXPECT_EQ(both[0]["shard"], "0/2");
    EXPECT_EQ(both[0]["chains"][0]["gamma"], 3.0);
    EXPECT_EQ(both[1]["chains"][0]["gamma"], 5.0);
    const CliResult text = run_cli({"status", a.string(), b.string()});
    EXPECT_NE(text.out.find("all 2: 0 running, 0 to resume: 8 of 8 taps (100 %)"), std::string::npos) << text.out;
    fs::remove_all(dir);
}

// A chain begun by a build that did not count CPU time (summary.json cpu_seconds null)
// adds none: the CPU-h says over how many taps it was counted, and CPU s a tap uses those.
TEST(StatusCommand, CpuTimeIsCountedOverTheChainsThatRecordedIt) {
    const fs::path dir = fresh_dir("status_cpu");
    const fs::path run = two_replica_run(dir);
    ASSERT_FALSE(::testing::Test::HasFailure());
    json s = json::parse(read_bytes(run / "summary.json"));
    json& reps = s["points"][0]["replicas"];
    ASSERT_EQ(reps.size(), 2u);
    const double cpu0 = reps[0]["cpu_seconds"];
    reps[1]["cpu_seconds"] = nullptr;
    write_file(run / "summary.json", s.dump(2) + "\n");
    const json j = status_json({run.string()});
    EXPECT_DOUBLE_EQ(j[0]["cpu_seconds"].get<double>(), cpu0);
    const CliResult text = run_cli({"status", run.string()});
    EXPECT_NE(text.out.find("CPU-h (over the 4 taps that recorded it)"), std::string::npos) << text.out;
    char per_tap[64];
    std::snprintf(per_tap, sizeof per_tap, ", %.1f CPU s a tap", cpu0 / 4.0);
    EXPECT_NE(text.out.find(per_tap), std::string::npos) << text.out;
    // A begun chain waiting for its turn (an extension's) is not "pending" from scratch.
    reps[1]["status"] = "pending";
    write_file(run / "summary.json", s.dump(2) + "\n");
    const CliResult waiting = run_cli({"status", run.string()});
    EXPECT_NE(waiting.out.find("  Gamma = 4: 1 done, replica 1 waiting at 4 of 4 taps\n"), std::string::npos)
        << waiting.out;
    fs::remove_all(dir);
}

// A chain that has recorded taps can go on elsewhere from its small outputs only if it
// kept checkpoint.discarded.bin: status names the ones that did not (an older build's).
TEST(StatusCommand, NamesTheChainsItsSmallOutputsCannotResume) {
    const fs::path dir = fresh_dir("status_movable");
    const fs::path run = two_replica_run(dir);
    ASSERT_FALSE(::testing::Test::HasFailure());
    json j = status_json({run.string()});
    for (const json& c : j[0]["chains"]) EXPECT_TRUE(c["movable"].get<bool>());
    EXPECT_EQ(run_cli({"status", run.string()}).out.find("without keeping"), std::string::npos);
    fs::remove(run / "point_000" / "replica_001" / "checkpoint.discarded.bin");
    j = status_json({run.string()});
    EXPECT_TRUE(j[0]["chains"][0]["movable"].get<bool>());
    EXPECT_FALSE(j[0]["chains"][1]["movable"].get<bool>());
    const CliResult text = run_cli({"status", run.string()});
    EXPECT_NE(text.out.find("  1 chain recorded taps without keeping checkpoint.discarded.bin"), std::string::npos)
        << text.out;

    // A stopped run begun on a machine whose maths library moves the box otherwise
    // (arches/physics_fingerprint.h) is to be resumed on one like it.
    json s = json::parse(read_bytes(run / "summary.json"));
    s["status"] = "running";
    s["box_motion_fingerprint"] = "0123456789abcdef";
    write_file(run / "summary.json", s.dump(2) + "\n");
    const CliResult other = run_cli({"status", run.string()});
    EXPECT_NE(other.out.find("--resume` on a machine like the one that began it: this machine's "
                             "box_motion_fingerprint "),
              std::string::npos)
        << other.out;
    EXPECT_NE(other.out.find(" is not its 0123456789abcdef"), std::string::npos) << other.out;
    fs::remove_all(dir);
}

// Whoever holds the directory is named: a run by its PID, another writer (arches
// analyze rewriting the analysis) by its PID and command. Here this process holds it.
TEST(StatusCommand, AWriterOtherThanARunIsNamed) {
    const fs::path dir = fresh_dir("status_writer");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 2));
    const fs::path run = dir / "run";
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", run.string(), "--quiet", "--no-analysis"}).exit_code, 0);
    {
        arches::RunDirectoryLock lock(run.string(), "arches analyze");
        const CliResult r = run_cli({"status", run.string()});
        EXPECT_NE(r.out.find(run.string() + ": running (PID " + std::to_string(::getpid()) + ", arches analyze)"),
                  std::string::npos)
            << r.out;
    }
    EXPECT_NE(run_cli({"status", run.string()}).out.find(run.string() + ": complete"), std::string::npos);
    fs::remove_all(dir);
}
