// Exact resume: SIGKILL a run mid-settle in its second replica, --resume it,
// compare with an uninterrupted run byte for byte.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using namespace arches_test;

TEST(Resume, KilledRunResumesToByteIdenticalOutputs) {
    const fs::path dir = fresh_dir("resume");
    // Checkpoints every 0.01 s of wall time while settling, so the kill lands
    // after a mid-settle checkpoint.
    const fs::path sc =
        write_file(dir / "tiny.json", tiny_scenario("[4.0]", 1, 3, R"(, "checkpoint_interval": 0.01)", 2));
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", (dir / "ref").string(), "--quiet", "--jobs", "1"}).exit_code, 0);

    const fs::path out = dir / "killed";
    // One job: replica 0 runs to its end, then replica 1, which is killed.
    const fs::path chain = out / "point_000" / "replica_001";
    const pid_t pid =
        spawn_cli({"run", sc.string(), "--out", out.string(), "--quiet", "--jobs", "1"}, dir / "o1", dir / "e1");
    // Wait until the deposition and one tap have settled (3 lines in taps.csv), then
    // for a checkpoint written while a tap settles (checkpoint.bin changes, taps.csv
    // does not), and kill right after it.
    const auto t0 = std::chrono::steady_clock::now();
    auto settled_lines = [&] {
        const std::string csv = read_bytes(chain / "taps.csv");
        return std::count(csv.begin(), csv.end(), '\n');
    };
    auto timed_out = [&] { return std::chrono::steady_clock::now() - t0 > std::chrono::seconds(60); };
    // Kill right after a checkpoint written while a tap settles: after a new row in
    // taps.csv the first checkpoint change is that tap's own checkpoint, the second
    // (with no new row) is a mid-settle one. Any tap after the deposition will do.
    auto lines = settled_lines();
    std::string ck = read_bytes(chain / "checkpoint.bin");
    for (int changes = 0;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const auto now_lines = settled_lines();
        const std::string now = read_bytes(chain / "checkpoint.bin");
        if (now_lines != lines) {
            lines = now_lines;
            changes = 0;
            ck = now;
        } else if (now != ck) {
            ck = now;
            if (++changes >= 2 && lines >= 3) break;
        }
        ASSERT_LT(lines, 6) << "the run finished before a mid-settle checkpoint was seen";
        ASSERT_FALSE(timed_out()) << "no mid-settle checkpoint";
    }
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
    // Killed: nothing looks complete.
    EXPECT_EQ(nlohmann::json::parse(read_bytes(out / "summary.json"))["status"], "running");
    EXPECT_FALSE(fs::exists(out / "point_000" / "point.json"));
    EXPECT_TRUE(fs::exists(out / "point_000" / "replica_000" / "chain.json"));
    EXPECT_FALSE(fs::exists(chain / "chain.json"));

    const CliResult r = run_cli({"run", sc.string(), "--out", out.string(), "--resume", "--jobs", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The resume started mid-settle: "(K steps into the tap)" with K > 0.
    const size_t at = r.err.find("steps into the tap");
    ASSERT_NE(at, std::string::npos) << r.err;
    const size_t open = r.err.rfind('(', at);
    EXPECT_GT(std::stoll(r.err.substr(open + 1, at - open - 1)), 0) << r.err;

    const auto ref = tree(dir / "ref", kTimedFiles);
    const auto got = tree(out, kTimedFiles);
    EXPECT_EQ(ref.size(), got.size());
    for (const auto& [name, bytes] : ref) EXPECT_TRUE(got.count(name) && got.at(name) == bytes) << name << " differs";
    const nlohmann::json summary = nlohmann::json::parse(read_bytes(out / "summary.json"));
    EXPECT_EQ(summary["status"], "complete");
    // Each chain's cost: the CPU time of the thread that ran it, over both sessions
    // (the killed one's up to its last checkpoint). A thread cannot use more CPU
    // than the wall time it ran for, up to the clocks' resolution (1 ms here).
    double cpu_total = 0.0;
    for (const auto& replica : summary["points"][0]["replicas"]) {
        ASSERT_TRUE(replica["cpu_seconds"].is_number()) << replica.dump();
        const double cpu = replica["cpu_seconds"].get<double>(), wall = replica["wall_seconds"].get<double>();
        EXPECT_GT(cpu, 0.0) << replica.dump();
        EXPECT_LE(cpu, wall + 1e-3) << replica.dump();
        cpu_total += cpu;
    }
    EXPECT_DOUBLE_EQ(summary["cpu_seconds"].get<double>(), cpu_total);
    fs::remove_all(dir);
}

// A run directory copied without its large files (what tools/publish_results.py
// --progress keeps between sittings: the small outputs and the checkpoints) goes on
// on another machine to the bytes of an uninterrupted run. A chain whose
// configurations.bin is gone runs its recorded taps again from the checkpoint it
// kept at the end of its discarded taps (checkpoint.discarded.bin), whether its
// checkpoint.bin came along (replica 0) or not (replica 1).
TEST(Resume, ARunCopiedWithoutItsLargeFilesGoesOnToTheSameBytes) {
    const fs::path dir = fresh_dir("resume_small_copy");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 2, 3, "", 2));
    const fs::path ref = dir / "ref";
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", ref.string(), "--quiet", "--jobs", "1"}).exit_code, 0);
    for (const char* chain : {"replica_000", "replica_001"}) {
        const fs::path kept = ref / "point_000" / chain / "checkpoint.discarded.bin";
        ASSERT_TRUE(fs::exists(kept)) << kept;
        // Written once, at the end of the second (last discarded) tap: the deposition
        // and two taps are behind it, and nothing recorded.
        EXPECT_LT(fs::file_size(kept), fs::file_size(ref / "point_000" / chain / "checkpoint.bin"));
    }

    const fs::path copy = dir / "copy";
    for (const char* name : {"summary.json", "scenario.resolved.json"}) {
        fs::create_directories(copy);
        fs::copy_file(ref / name, copy / name);
    }
    for (const char* chain : {"replica_000", "replica_001"}) {
        fs::create_directories(copy / "point_000" / chain);
        for (const char* name : {"taps.csv", "chain.json", "checkpoint.discarded.bin"})
            fs::copy_file(ref / "point_000" / chain / name, copy / "point_000" / chain / name);
    }
    fs::copy_file(ref / "point_000" / "replica_000" / "checkpoint.bin",
                  copy / "point_000" / "replica_000" / "checkpoint.bin");
    const auto small = tree(copy, {});

    // Without the kept checkpoint a chain cannot go on: the error names the chain's
    // directory and what is missing, and nothing in the copy changes.
    const fs::path bare = dir / "bare";
    fs::copy(copy, bare, fs::copy_options::recursive);
    fs::remove(bare / "point_000" / "replica_000" / "checkpoint.discarded.bin");
    const CliResult no = run_cli({"run", sc.string(), "--out", bare.string(), "--resume", "--jobs", "1", "--quiet"});
    EXPECT_NE(no.exit_code, 0);
    EXPECT_NE(no.err.find((bare / "point_000" / "replica_000").string() + ": " +
                          (bare / "point_000" / "replica_000" / "configurations.bin").string() +
                          " is missing (its checkpoint continues"),
              std::string::npos)
        << no.err;
    EXPECT_NE(no.err.find("and no checkpoint.discarded.bin to run its recorded taps again from"), std::string::npos)
        << no.err;
    EXPECT_FALSE(fs::exists(bare / "point_000" / "replica_000" / "configurations.bin"));

    // A damaged checkpoint.bin beside the kept one is not passed over in silence (the
    // damage may be the machine's): the error says both ways on, and deleting it, as the
    // error says, goes on from the kept checkpoint to the same bytes.
    const fs::path damaged = dir / "damaged";
    fs::copy(copy, damaged, fs::copy_options::recursive);
    const fs::path damaged_ck = damaged / "point_000" / "replica_000" / "checkpoint.bin";
    std::string bytes = read_bytes(damaged_ck);
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x40);
    write_file(damaged_ck, bytes);
    const CliResult hurt = run_cli({"run", sc.string(), "--out", damaged.string(), "--resume", "--jobs", "1", "--quiet"});
    EXPECT_EQ(hurt.exit_code, 1);
    EXPECT_NE(hurt.err.find("; the chain cannot be resumed from it (delete " + damaged_ck.string() +
                            " to run its recorded taps again from " +
                            (damaged / "point_000" / "replica_000" / "checkpoint.discarded.bin").string() + ", or delete " +
                            (damaged / "point_000" / "replica_000").string() + " to run this chain again from its start)"),
              std::string::npos)
        << hurt.err;
    EXPECT_TRUE(fs::exists(damaged_ck));
    fs::remove(damaged_ck);
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", damaged.string(), "--resume", "--jobs", "1", "--quiet"}).exit_code, 0);
    EXPECT_EQ(changed_files(tree(ref, kTimedFiles), tree(damaged, kTimedFiles)), std::vector<std::string>{});

    const CliResult r = run_cli({"run", sc.string(), "--out", copy.string(), "--resume", "--jobs", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("configurations.bin is missing (its checkpoint continues"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("it has no checkpoint.bin; its recorded taps run again from checkpoint.discarded.bin (the end of tap 2)"),
              std::string::npos)
        << r.err;
    const auto want = tree(ref, kTimedFiles);
    const auto got = tree(copy, kTimedFiles);
    EXPECT_EQ(changed_files(want, got), std::vector<std::string>{});
    EXPECT_GT(want.size(), small.size());  // the configurations, dumps and analysis came back
    EXPECT_EQ(nlohmann::json::parse(read_bytes(copy / "summary.json"))["status"], "complete");
}

// The same for a run that was extended (`--resume --extend`), as a long study's are:
// with extensions.json in the copy, the checkpoints written before the extension
// (another scenario hash) are this run's, and the copy goes on to the run planned
// that long.
TEST(Resume, AnExtendedRunCopiedWithoutItsLargeFilesGoesOnToTheRunPlannedThatLong) {
    const fs::path dir = fresh_dir("resume_small_copy_extended");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 1, 2));
    const fs::path longer = write_file(dir / "longer.json", tiny_scenario("[4.0]", 1, 3));
    const fs::path planned = dir / "planned", run = dir / "run", copy = dir / "copy";
    ASSERT_EQ(run_cli({"run", longer.string(), "--out", planned.string(), "--quiet"}).exit_code, 0);
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", run.string(), "--quiet"}).exit_code, 0);
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", run.string(), "--quiet", "--resume", "--extend", "--set",
                       "protocol.taps_record=3"})
                  .exit_code,
              0);
    const fs::path chain = fs::path("point_000") / "replica_000";
    fs::create_directories(copy / chain);
    for (const char* name : {"summary.json", "scenario.resolved.json"}) fs::copy_file(run / name, copy / name);
    for (const char* name : {"taps.csv", "chain.json", "checkpoint.discarded.bin"})
        fs::copy_file(run / chain / name, copy / chain / name);
    // Without extensions.json the checkpoint is another scenario's, and is refused.
    const CliResult refused = run_cli({"run", longer.string(), "--out", copy.string(), "--resume", "--quiet"});
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_NE(refused.err.find("checkpoint.discarded.bin: belongs to another scenario (written for scenario hash "),
              std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("only with the run's extensions.json"), std::string::npos) << refused.err;
    fs::copy_file(run / "extensions.json", copy / "extensions.json");
    const CliResult r = run_cli({"run", longer.string(), "--out", copy.string(), "--resume", "--jobs", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("its recorded taps run again from checkpoint.discarded.bin (the end of tap 1)"),
              std::string::npos)
        << r.err;
    const std::vector<std::string> skip = {"summary.json", "checkpoint.bin", "checkpoint.discarded.bin",
                                           "extensions.json"};
    EXPECT_EQ(changed_files(tree(planned, skip), tree(copy, skip)), std::vector<std::string>{});
}
