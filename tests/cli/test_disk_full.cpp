// A full disk: the error names the file whose write failed (not FILE.tmp), no
// temporary file is left behind, and once there is room again --resume
// continues exactly. The CLI tests limit the size of any file the run writes
// (RLIMIT_FSIZE, SIGXFSZ ignored: such a write fails with EFBIG, as one on a
// full disk fails with ENOSPC), which needs no root and no mount; one test also
// fills a real tmpfs where mounting one is allowed.
#include <gtest/gtest.h>

#include <sys/mount.h>

#include <cerrno>
#include <cstring>

#include <nlohmann/json.hpp>

#include "arches/checkpoint.h"
#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

bool one_error_line(const CliResult& r) { return count_lines(r.err) == 1 && r.err.rfind("arches: error: ", 0) == 0; }

std::string error_text(const CliResult& r) {
    const std::string prefix = "arches: error: ";
    if (r.err.rfind(prefix, 0) != 0 || r.err.empty() || r.err.back() != '\n') return r.err;
    return r.err.substr(prefix.size(), r.err.size() - prefix.size() - 1);
}

std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> v;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == ".tmp") v.push_back(e.path().string());
    return v;
}

uintmax_t size_of(const fs::path& p) { return fs::file_size(p); }

// A complete run of the scenario every test below starts again; made once.
class DiskFull : public testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(fresh_dir("disk_full"));
        write_file(*dir_ / "tiny.json", tiny_scenario("[4.0]", 1, 3));
        const CliResult ref = run_cli(run_args(*dir_ / "ref"));
        ref_ok_ = ref.exit_code == 0;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }
    static std::vector<std::string> run_args(const fs::path& out, bool resume = false) {
        std::vector<std::string> a = {"run", (*dir_ / "tiny.json").string(), "--out", out.string(), "--quiet",
                                      "--bootstrap", "0"};
        if (resume) a.push_back("--resume");
        return a;
    }
    static fs::path ref_chain() { return *dir_ / "ref" / "point_000" / "replica_000"; }
    /// After a failed run in `out`: a --resume with room again gives the reference's bytes.
    static void expect_resume_completes_exactly(const fs::path& out) {
        const CliResult r = run_cli(run_args(out, true));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(changed_files(tree(*dir_ / "ref", kTimedFiles),
                                tree(out, kTimedFiles)),
                  std::vector<std::string>{});
        EXPECT_EQ(json::parse(read_bytes(out / "summary.json"))["status"], "complete");
    }
    static fs::path* dir_;
    static bool ref_ok_;
};
fs::path* DiskFull::dir_ = nullptr;
bool DiskFull::ref_ok_ = false;

}  // namespace

// write_file_atomically on a device with no room (its temporary file is a link
// to /dev/full, whose every write fails with ENOSPC): the error names the file
// being written, not its temporary, the temporary is removed, and the file
// keeps its old bytes.
TEST(AtomicWrite, FullDeviceNamesTheFileAndLeavesNoTemporary) {
    const fs::path dir = fresh_dir("atomic_full");
    const fs::path file = write_file(dir / "summary.json", "old\n");
    fs::create_symlink("/dev/full", dir / "summary.json.tmp");
    try {
        arches::write_file_atomically(file.string(), std::string(10000, 'x'));
        ADD_FAILURE() << "a write to /dev/full succeeded";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": write failed: " + std::strerror(ENOSPC));
    }
    EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "summary.json.tmp")));
    EXPECT_EQ(read_bytes(file), "old\n");
    fs::remove_all(dir);
}

// No checkpoint fits (the limit is half the reference's checkpoint.bin, and
// above scenario.resolved.json and summary.json): the chain fails at its first
// checkpoint, after the deposition. The error names checkpoint.bin and says no
// checkpoint was written; no checkpoint.bin.tmp is left; then, with room,
// --resume runs the chain from its start to the reference's bytes.
TEST_F(DiskFull, CheckpointThatDoesNotFitIsNamedAndTheRunResumesExactly) {
    ASSERT_TRUE(ref_ok_);
    const rlim_t limit = size_of(ref_chain() / "checkpoint.bin") / 2;
    ASSERT_LT(size_of(*dir_ / "ref" / "scenario.resolved.json"), limit);
    const fs::path out = *dir_ / "checkpoint";
    const CliResult r = run_cli(run_args(out), limit);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    const fs::path ck = out / "point_000" / "replica_000" / "checkpoint.bin";
    EXPECT_NE(r.err.find(ck.string() + ": write failed: " + std::strerror(EFBIG)), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("it had written no checkpoint yet"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(ck));
    EXPECT_EQ(temporaries(out), std::vector<std::string>{});
    const json s = json::parse(read_bytes(out / "summary.json"));
    EXPECT_EQ(s["status"], "failed");
    EXPECT_EQ(s.value("message", std::string()), error_text(r));
    expect_resume_completes_exactly(out);
}

// configurations.bin outgrows the limit (set just above every other file of
// the run before its analysis) in the middle of an append, at the last
// recorded tap: the error names it with the reason; the file is cut back to
// its last whole frame, which is where the chain's checkpoint says it ends;
// --resume then redoes that tap only and ends with the reference's bytes.
TEST_F(DiskFull, ConfigurationsThatDoNotFitAreNamedCutToAFrameAndTheRunResumesExactly) {
    ASSERT_TRUE(ref_ok_);
    uintmax_t others = size_of(*dir_ / "ref" / "scenario.resolved.json");
    for (const char* f : {"checkpoint.bin", "taps.csv", "dump.lammpstrj", "chain.json"})
        others = std::max(others, size_of(ref_chain() / f));
    const rlim_t limit = others + 512;  // summary.json, failed or not, is smaller than the checkpoint
    const uintmax_t frames = size_of(ref_chain() / "configurations.bin");
    ASSERT_LT(limit, frames) << "configurations.bin is not the largest file of the chain";
    const fs::path out = *dir_ / "configurations";
    const CliResult r = run_cli(run_args(out), limit);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    const fs::path chain = out / "point_000" / "replica_000";
    EXPECT_NE(r.err.find((chain / "configurations.bin").string() + ": write failed: " + std::strerror(EFBIG)),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("its last good checkpoint is kept in " + (chain / "checkpoint.bin").string()), std::string::npos)
        << r.err;
    EXPECT_EQ(temporaries(out), std::vector<std::string>{});
    const arches::PointCheckpoint ck = arches::read_checkpoint((chain / "checkpoint.bin").string());
    EXPECT_GT(ck.configurations_bytes, 0u);
    EXPECT_EQ(size_of(chain / "configurations.bin"), ck.configurations_bytes);
    EXPECT_TRUE(read_bytes(chain / "configurations.bin") ==
                read_bytes(ref_chain() / "configurations.bin").substr(0, ck.configurations_bytes))
        << "configurations.bin is not the reference's first frames";
    EXPECT_EQ(json::parse(read_bytes(out / "summary.json"))["status"], "failed");
    expect_resume_completes_exactly(out);
}

// A summary.json larger than the limit (40 Gamma points list 40 entries) and a
// scenario.resolved.json within it: the run stops at its first summary, naming
// summary.json, not summary.json.tmp, and leaves no temporary.
TEST_F(DiskFull, SummaryThatDoesNotFitIsNamed) {
    const fs::path out = *dir_ / "summary";
    const CliResult r = run_cli({"run", (*dir_ / "tiny.json").string(), "--out", out.string(), "--quiet", "--set",
                                 "protocol.gamma={\"from\": 1, \"to\": 40, \"count\": 40}"},
                                8192);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    EXPECT_EQ(error_text(r), (out / "summary.json").string() + ": write failed: " + std::strerror(EFBIG));
    EXPECT_EQ(temporaries(out), std::vector<std::string>{});
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    EXPECT_LT(size_of(out / "scenario.resolved.json"), 8192u);
}

// When the chain's write fails and then the summary that would say "failed"
// does not fit either (as on a really full disk), the error still names the
// chain's failure first (the checkpoint), then the summary's; the earlier
// version reported only the summary. The limit lies between the summary a
// run writes at its start and the larger one with the failure's message,
// both measured on a first run whose limit lets its failed summary through.
// Four points (one job: only the first chain runs), so that summary.json
// outgrows scenario.resolved.json.
TEST_F(DiskFull, FailureIsNotHiddenWhenItsSummaryDoesNotFit) {
    ASSERT_TRUE(ref_ok_);
    const fs::path sc = write_file(*dir_ / "four.json", tiny_scenario("[4.0, 5.0, 6.0, 7.0]", 1, 3));
    auto args = [&](const fs::path& out) {
        return std::vector<std::string>{"run", sc.string(), "--out", out.string(), "--quiet", "--jobs", "1"};
    };
    const fs::path first = *dir_ / "fail_a";
    const CliResult a = run_cli(args(first), size_of(ref_chain() / "checkpoint.bin") / 2);
    ASSERT_EQ(a.exit_code, 1) << a.err;
    const uintmax_t failed_summary = size_of(first / "summary.json");
    const size_t message = error_text(a).size();
    // The failed summary holds the message (at the top and in the replica) and
    // the start one does not; timings change the length by a few bytes at most.
    ASSERT_GT(message, 100u);
    const rlim_t limit = failed_summary - message / 2;  // same path lengths: "fail_a", "fail_b"
    ASSERT_LT(size_of(first / "scenario.resolved.json"), limit);

    const fs::path out = *dir_ / "fail_b";
    const CliResult r = run_cli(args(out), limit);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_error_line(r)) << r.err;
    const fs::path ck = out / "point_000" / "replica_000" / "checkpoint.bin";
    const size_t chain_error = r.err.find(ck.string() + ": write failed: " + std::strerror(EFBIG));
    const size_t summary_error = r.err.find((out / "summary.json").string() + ": write failed: " + std::strerror(EFBIG));
    EXPECT_NE(chain_error, std::string::npos) << r.err;
    EXPECT_NE(summary_error, std::string::npos) << r.err;
    EXPECT_LT(chain_error, summary_error) << r.err;
    EXPECT_EQ(temporaries(out), std::vector<std::string>{});
    // summary.json is the one the run wrote at its start (it could not be replaced).
    EXPECT_EQ(json::parse(read_bytes(out / "summary.json"))["status"], "running");
}

// A real full disk (ENOSPC), where a tmpfs can be mounted (root): a 64 KiB
// tmpfs holds the run until its outputs grow past it. Whichever write fails,
// the error is one line naming a file of the run (never a *.tmp), none is left
// behind, and with the tmpfs grown --resume ends with the reference's bytes.
TEST_F(DiskFull, RealFullTmpfsNamesTheFileAndTheRunResumesExactly) {
    ASSERT_TRUE(ref_ok_);
    const fs::path mnt = *dir_ / "tmpfs";
    fs::create_directories(mnt);
    if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    struct Unmount {
        fs::path p;
        ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
    } unmount{mnt};
    const fs::path out = mnt / "run";
    const CliResult r = run_cli(run_args(out));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(one_error_line(r)) << r.err;
    EXPECT_NE(r.err.find(out.string() + "/"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::strerror(ENOSPC)), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << r.err;
    EXPECT_EQ(temporaries(out), std::vector<std::string>{});
    ASSERT_EQ(::mount("tmpfs", mnt.c_str(), "tmpfs", MS_REMOUNT, "size=16m"), 0) << std::strerror(errno);
    expect_resume_completes_exactly(out);
}
