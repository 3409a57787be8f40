// The run directory's lock (arches/run_lock.h, docs/outputs.md "Lock"): a second
// process on a running run gets one line naming the holder's PID and changes
// nothing, whichever command it is (run --resume, analyze, merge); racing runs
// on one directory run once; a killed run leaves no stale lock.
#include <gtest/gtest.h>

#include <sys/file.h>

#include <regex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "arches/run_lock.h"
#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

bool one_error_line(const CliResult& r) { return count_lines(r.err) == 1 && r.err.rfind("arches: error: ", 0) == 0; }

/// The PID a lock error names ("... in use by PID 123 (arches run) ..."), or -1.
long named_pid(const std::string& err) {
    std::smatch m;
    return std::regex_search(err, m, std::regex("in use by PID ([0-9]+)")) ? std::stol(m[1]) : -1;
}

/// The tap numbers of a taps.csv, in file order (header lines excluded, counted in `headers`).
std::vector<int> tap_numbers(const fs::path& csv, int& headers) {
    std::vector<int> taps;
    headers = 0;
    std::stringstream in(read_bytes(csv));
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("tap,", 0) == 0) ++headers;
        else taps.push_back(std::stoi(line.substr(0, line.find(','))));
    }
    return taps;
}

/// Every taps.csv under `dir` holds one header and each tap 0..n-1 once, in order.
void expect_each_tap_once(const fs::path& dir) {
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.path().filename() != "taps.csv") continue;
        ++files;
        int headers = 0;
        const std::vector<int> taps = tap_numbers(e.path(), headers);
        EXPECT_EQ(headers, 1) << e.path();
        for (size_t i = 0; i < taps.size(); ++i) EXPECT_EQ(taps[i], static_cast<int>(i)) << e.path() << " row " << i;
    }
    EXPECT_GT(files, 0) << dir;
}

/// Stops a spawned run with SIGSTOP and waits until it is stopped: it keeps its
/// lock and writes nothing, so the directory can be compared before and after.
void stop_and_wait(pid_t pid) {
    ASSERT_EQ(::kill(pid, SIGSTOP), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, WUNTRACED), pid);
    ASSERT_TRUE(WIFSTOPPED(status));
}

}  // namespace

// The holder records its PID just after its flock and empties the file just
// before its unlock, so a loser can find the lock taken and the file empty. On
// the earlier version it then said "another arches process (PID not yet
// recorded)"; now it waits for the PID. Here the "holder" is this process,
// which takes the flock and writes its PID a moment later.
TEST(RunLock, LoserWaitsForTheHoldersPid) {
    const fs::path dir = fresh_dir("lock_pid");
    const fs::path file = dir / arches::RunDirectoryLock::kFileName;
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    std::thread writer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const std::string me = "4242 arches run\n";
        EXPECT_EQ(::pwrite(fd, me.data(), me.size(), 0), static_cast<ssize_t>(me.size()));
    });
    try {
        arches::RunDirectoryLock lock(dir.string(), "arches run");
        ADD_FAILURE() << "locked a directory another descriptor holds";
    } catch (const arches::RunLockError& e) {
        EXPECT_NE(std::string(e.what()).find(dir.string() + ": the run directory is in use by PID 4242 (arches run)"),
                  std::string::npos)
            << e.what();
    }
    writer.join();
    // A reader (shared) is refused too, and names the writer.
    try {
        arches::RunDirectoryLock lock(dir.string(), "arches merge", arches::RunDirectoryLock::Mode::Shared);
        ADD_FAILURE() << "a shared lock beside an exclusive one";
    } catch (const arches::RunLockError& e) {
        EXPECT_NE(std::string(e.what()).find("PID 4242"), std::string::npos) << e.what();
    }
    ::close(fd);  // released: the next one gets it and records itself
    {
        arches::RunDirectoryLock lock(dir.string(), "arches run");
        EXPECT_EQ(read_bytes(file), std::to_string(::getpid()) + " arches run\n");
    }
    EXPECT_EQ(read_bytes(file), "");
    fs::remove_all(dir);
}

// Readers (arches merge's inputs, arches analyze --out elsewhere) hold the lock
// shared and record no PID: a writer is told that readers hold it, at once,
// instead of "PID not yet recorded"; readers share it.
TEST(RunLock, WriterIsToldThatReadersHoldIt) {
    const fs::path dir = fresh_dir("lock_readers");
    auto reader = std::make_unique<arches::RunDirectoryLock>(dir.string(), "arches merge",
                                                             arches::RunDirectoryLock::Mode::Shared);
    { arches::RunDirectoryLock second(dir.string(), "arches merge", arches::RunDirectoryLock::Mode::Shared); }
    try {
        arches::RunDirectoryLock lock(dir.string(), "arches run");
        ADD_FAILURE() << "an exclusive lock beside a shared one";
    } catch (const arches::RunLockError& e) {
        EXPECT_NE(std::string(e.what()).find(dir.string() + ": the run directory is being read by another arches process"),
                  std::string::npos)
            << e.what();
    }
    reader.reset();
    { arches::RunDirectoryLock lock(dir.string(), "arches run"); }
    fs::remove_all(dir);
}

// A run is stopped (SIGSTOP: it holds its lock and writes nothing) after it
// recorded a tap. `run --resume`, `analyze` (into the run or elsewhere) and
// `merge` on it each exit 1 with one line naming the run's PID, and no byte of
// the directory (nor --out of analyze or merge) changes. On the earlier
// version `analyze` took no lock: it read the running chain and wrote
// analysis.json into the run (the tree comparison and the message catch it).
// Then the run continues to a complete, undamaged end.
TEST(RunLock, SecondProcessOnARunningRunIsRefusedAndChangesNothing) {
    const fs::path dir = fresh_dir("lock_running");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 4));
    const fs::path run = dir / "run";
    const pid_t pid = spawn_cli({"run", sc.string(), "--out", run.string(), "--quiet"}, dir / "o1", dir / "e1");
    ChildGuard guard(pid);
    const fs::path taps = run / "point_000" / "replica_000" / "taps.csv";
    // The deposition and tap 1 (a recorded configuration) settled.
    ASSERT_TRUE(wait_until([&] { return settled_rows(taps) >= 2; })) << read_bytes(dir / "e1");
    stop_and_wait(pid);
    ASSERT_LT(settled_rows(taps), 5) << "the run finished before it was stopped";
    const auto before = tree(run, {});
    const std::string lock = read_bytes(run / ".arches.lock");
    EXPECT_EQ(lock, std::to_string(pid) + " arches run\n");
    const std::string holder = run.string() + ": the run directory is in use by PID " + std::to_string(pid) + " (arches run)";

    const CliResult resume = run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet"});
    EXPECT_EQ(resume.exit_code, 1);
    EXPECT_TRUE(one_error_line(resume)) << resume.err;
    EXPECT_NE(resume.err.find(holder), std::string::npos) << resume.err;

    const CliResult analyze = run_cli({"analyze", run.string(), "--quiet", "--bootstrap", "0"});
    EXPECT_EQ(analyze.exit_code, 1);
    EXPECT_TRUE(one_error_line(analyze)) << analyze.err;
    EXPECT_NE(analyze.err.find(holder), std::string::npos) << analyze.err;

    // A reader with its output elsewhere is refused too: the chain it would read is being appended to.
    const CliResult elsewhere =
        run_cli({"analyze", run.string(), "--quiet", "--bootstrap", "0", "--out", (dir / "analysis").string()});
    EXPECT_EQ(elsewhere.exit_code, 1);
    EXPECT_NE(elsewhere.err.find(holder), std::string::npos) << elsewhere.err;
    EXPECT_FALSE(fs::exists(dir / "analysis"));

    // merge locks its inputs shared: refused by the run's exclusive lock.
    const CliResult merge = run_cli({"merge", "--out", (dir / "merged").string(), run.string(), "--quiet"});
    EXPECT_EQ(merge.exit_code, 1);
    EXPECT_TRUE(one_error_line(merge)) << merge.err;
    EXPECT_NE(merge.err.find(holder), std::string::npos) << merge.err;
    EXPECT_FALSE(fs::exists(dir / "merged"));

    EXPECT_EQ(changed_files(before, tree(run, {})), std::vector<std::string>{});
    EXPECT_EQ(read_bytes(run / ".arches.lock"), lock);

    ASSERT_EQ(::kill(pid, SIGCONT), 0);
    const CliResult first = wait_cli(pid, dir / "o1", dir / "e1");
    guard.release();
    EXPECT_EQ(first.exit_code, 0) << first.err;
    EXPECT_EQ(json::parse(read_bytes(run / "summary.json"))["status"], "complete");
    expect_each_tap_once(run);
    EXPECT_EQ(read_bytes(run / ".arches.lock"), "");  // released
    fs::remove_all(dir);
}

// Two `--resume` runs started together on one empty directory, 20 times: each
// time exactly one runs (exit 0) and the other exits 1 with one line naming the
// winner's PID, and every taps.csv holds each tap once. Without the lock both
// ran and appended their rows to the same files (duplicated tap numbers and
// headers); with the lock but without waiting for the PID, the loser often
// found the file still empty and named no PID.
TEST(RunLock, ResumesRacingOnAnEmptyDirectoryRunOnce) {
    const fs::path dir = fresh_dir("lock_race");
    // 12 grains, the deposition and one tap: long enough (about 0.1 s) that the
    // two processes overlap, short enough for 20 rounds.
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 1));
    for (int round = 0; round < 20; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        const fs::path run = dir / ("run_" + std::to_string(round));
        fs::create_directories(run);
        const std::vector<std::string> args = {"run", sc.string(), "--out", run.string(), "--resume",
                                               "--quiet", "--no-analysis", "--set", "system.grains=12"};
        pid_t pids[2];
        std::unique_ptr<ChildGuard> guards[2];
        for (int k = 0; k < 2; ++k) {
            pids[k] = spawn_cli(args, dir / ("o" + std::to_string(k)), dir / ("e" + std::to_string(k)));
            guards[k] = std::make_unique<ChildGuard>(pids[k]);
        }
        CliResult r[2];
        for (int k = 0; k < 2; ++k) {
            r[k] = wait_cli(pids[k], dir / ("o" + std::to_string(k)), dir / ("e" + std::to_string(k)));
            guards[k]->release();
        }
        ASSERT_EQ((r[0].exit_code == 0) + (r[1].exit_code == 0), 1) << r[0].err << r[1].err;
        const int winner = r[0].exit_code == 0 ? 0 : 1, loser = 1 - winner;
        EXPECT_EQ(r[winner].err, "");
        EXPECT_EQ(r[loser].exit_code, 1);
        EXPECT_TRUE(one_error_line(r[loser])) << r[loser].err;
        EXPECT_EQ(named_pid(r[loser].err), pids[winner]) << r[loser].err;
        expect_each_tap_once(run);
        EXPECT_EQ(settled_rows(run / "point_000" / "replica_000" / "taps.csv"), 2);
        EXPECT_EQ(json::parse(read_bytes(run / "summary.json"))["status"], "complete");
        if (HasFailure()) break;
    }
    fs::remove_all(dir);
}

// SIGKILL gives the run no chance to release anything: its PID stays in the
// lock file, but the flock dies with the process, so the next --resume runs
// (a lock kept by a file's existence, or by a PID no one checks, would refuse
// it for ever) and finishes the run with each tap once.
TEST(RunLock, KilledRunLeavesNoStaleLock) {
    const fs::path dir = fresh_dir("lock_killed");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 2));
    const fs::path run = dir / "run";
    const pid_t pid = spawn_cli({"run", sc.string(), "--out", run.string(), "--quiet"}, dir / "o1", dir / "e1");
    ChildGuard guard(pid);
    ASSERT_TRUE(wait_until([&] { return settled_rows(run / "point_000" / "replica_000" / "taps.csv") >= 1; }));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    const CliResult killed = wait_cli(pid, dir / "o1", dir / "e1");
    guard.release();
    ASSERT_EQ(killed.killed_by, SIGKILL) << "the run finished before it was killed";
    EXPECT_EQ(read_bytes(run / ".arches.lock"), std::to_string(pid) + " arches run\n");  // left as it was

    const CliResult r = run_cli({"run", sc.string(), "--out", run.string(), "--resume", "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(json::parse(read_bytes(run / "summary.json"))["status"], "complete");
    expect_each_tap_once(run);
    EXPECT_EQ(read_bytes(run / ".arches.lock"), "");
    fs::remove_all(dir);
}

// merge locks each input before it reads it. On the earlier version it read
// summary.json first, so an input whose run had just started (its lock taken,
// scenario.resolved.json written, no summary.json yet) was called "not an
// arches run directory (no summary.json)" instead of a running run. Here the
// "run" is this process holding the directory's lock.
TEST(RunLock, MergeLocksAnInputBeforeReadingIt) {
    const fs::path dir = fresh_dir("lock_merge");
    const fs::path run = dir / "run";
    fs::create_directories(run);
    arches::RunDirectoryLock lock(run.string(), "arches run");
    write_file(run / "scenario.resolved.json", "{}\n");
    const auto before = tree(run, {});
    const CliResult r = run_cli({"merge", "--out", (dir / "merged").string(), run.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    EXPECT_NE(r.err.find(run.string() + ": the run directory is in use by PID " + std::to_string(::getpid()) +
                         " (arches run)"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "merged"));
    EXPECT_EQ(changed_files(before, tree(run, {})), std::vector<std::string>{});
    // A directory that is no run gets no lock file from merge.
    fs::create_directories(dir / "other");
    const CliResult other = run_cli({"merge", "--out", (dir / "merged").string(), (dir / "other").string(), "--quiet"});
    EXPECT_EQ(other.exit_code, 1);
    EXPECT_NE(other.err.find("not an arches run directory"), std::string::npos) << other.err;
    EXPECT_FALSE(fs::exists(dir / "other" / ".arches.lock"));
    fs::remove_all(dir);
}
