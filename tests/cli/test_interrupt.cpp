// SIGINT and SIGTERM (apps/arches/cmd_run.cpp, RunOptions::interrupt): the run
// finishes its current equilibrium checks, checkpoints every running chain,
// marks summary.json "interrupted", prints one line and exits 128 + signal; a
// --resume then gives every output byte for byte as an uninterrupted run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "arches/checkpoint.h"
#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

int occurrences(const std::string& s, const std::string& what) {
    int n = 0;
    for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

// The uninterrupted run both tests compare with, made once.
class Interrupt : public testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(fresh_dir("interrupt"));
        // 12 recorded taps: after the wait below each chain still has 10 taps to go,
        // so on a loaded machine neither finishes before the signal arrives.
        write_file(*dir_ / "tiny.json", tiny_scenario("[4.0]", 1, 12, "", 2));
        const CliResult ref = run_cli({"run", (*dir_ / "tiny.json").string(), "--out", (*dir_ / "ref").string(),
                                       "--quiet", "--jobs", "2", "--bootstrap", "0"});
        ref_ok_ = ref.exit_code == 0;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }
    static fs::path* dir_;
    static bool ref_ok_;
};
fs::path* Interrupt::dir_ = nullptr;
bool Interrupt::ref_ok_ = false;

// Two replicas on two jobs, so that two chains are running when the signal
// comes (after each has settled its deposition and its first tap, ten taps
// before its end). Without the handler the signal kills the run (checked by
// disabling catch_stop_signals(): killed_by is the signal); a stop without the
// final checkpoint would leave each chain's checkpoint as it was when the
// signal was sent (the final one differs at least in its wall_seconds); and a
// checkpoint taken anywhere but at an equilibrium-check boundary, or files
// not cut back to it, would make the resumed outputs differ from the
// uninterrupted run's.
void interrupt_and_resume(const fs::path& dir, int sig) {
    const fs::path sc = dir / "tiny.json";
    const auto expected = tree(dir / "ref", kTimedFiles);
    const fs::path out = dir / (sig == SIGINT ? "int" : "term");
    const fs::path chains[2] = {out / "point_000" / "replica_000", out / "point_000" / "replica_001"};
    const pid_t pid = spawn_cli({"run", sc.string(), "--out", out.string(), "--quiet", "--jobs", "2", "--bootstrap", "0"},
                                dir / "o", dir / "e");
    ChildGuard guard(pid);
    ASSERT_TRUE(wait_until([&] { return settled_rows(chains[0] / "taps.csv") >= 2 && settled_rows(chains[1] / "taps.csv") >= 2; }))
        << read_bytes(dir / "e");
    std::string ck_at_signal[2];
    for (int k = 0; k < 2; ++k) ck_at_signal[k] = read_bytes(chains[k] / "checkpoint.bin");
    ASSERT_EQ(::kill(pid, sig), 0);
    const CliResult r = wait_cli(pid, dir / "o", dir / "e");
    guard.release();

    ASSERT_EQ(r.killed_by, 0) << "the signal killed the run";
    EXPECT_EQ(r.exit_code, 128 + sig) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("arches: interrupted at point 0 replica 0 after ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(", point 0 replica 1 after "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": resume with `arches run SCENARIO --out " + out.string() + " --resume`"), std::string::npos)
        << r.err;
    const json summary = json::parse(read_bytes(out / "summary.json"));
    EXPECT_EQ(summary["status"], "interrupted");
    EXPECT_EQ("arches: " + summary.value("message", std::string()) + "\n", r.err);
    // Every running chain has a checkpoint that holds exactly what its files hold.
    for (int k = 0; k < 2; ++k) {
        EXPECT_NE(read_bytes(chains[k] / "checkpoint.bin"), ck_at_signal[k]) << k << ": no checkpoint at the stop";
        const arches::PointCheckpoint ck = arches::read_checkpoint((chains[k] / "checkpoint.bin").string());
        EXPECT_FALSE(ck.position.done) << k;
        EXPECT_EQ(ck.records.size(), static_cast<size_t>(settled_rows(chains[k] / "taps.csv"))) << k;
        EXPECT_EQ(ck.taps_csv_bytes, fs::file_size(chains[k] / "taps.csv")) << k;
        EXPECT_EQ(ck.configurations_bytes, fs::file_size(chains[k] / "configurations.bin")) << k;
        EXPECT_EQ(ck.dump_bytes, fs::file_size(chains[k] / "dump.lammpstrj")) << k;
        EXPECT_FALSE(fs::exists(chains[k] / "chain.json")) << k;
        EXPECT_EQ(summary["points"][0]["replicas"][k]["status"], "running") << k;
    }
    EXPECT_FALSE(fs::exists(out / "point_000" / "point.json"));
    EXPECT_FALSE(fs::exists(out / "analysis.json"));
    for (const auto& e : fs::recursive_directory_iterator(out)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();

    const CliResult again = run_cli({"run", sc.string(), "--out", out.string(), "--resume", "--jobs", "2", "--bootstrap", "0"});
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(occurrences(again.err, "resuming at tap"), 2) << again.err;
    EXPECT_EQ(changed_files(expected, tree(out, kTimedFiles)), std::vector<std::string>{});
    EXPECT_EQ(json::parse(read_bytes(out / "summary.json"))["status"], "complete");
}

}  // namespace

TEST_F(Interrupt, SigintCheckpointsEveryRunningChainAndResumesExactly) {
    ASSERT_TRUE(ref_ok_);
    interrupt_and_resume(*dir_, SIGINT);
}

TEST_F(Interrupt, SigtermCheckpointsEveryRunningChainAndResumesExactly) {
    ASSERT_TRUE(ref_ok_);
    interrupt_and_resume(*dir_, SIGTERM);
}
