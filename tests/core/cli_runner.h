// Helpers for tests that drive the arches binary (ARCHES_CLI) as a user would.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace arches_test {

namespace fs = std::filesystem;

inline std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A fresh empty directory under the test temp dir.
inline fs::path fresh_dir(const std::string& name) {
    const fs::path d = fs::path(testing::TempDir()) / ("arches_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// Starts `arches args...` with stdout/stderr to files; returns the pid. With
/// `max_file_bytes`, the child may write no file beyond that size
/// (RLIMIT_FSIZE, with SIGXFSZ ignored so that such a write fails with EFBIG
/// instead of killing it): a full disk without root or a mount.
inline pid_t spawn_cli(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
                       rlim_t max_file_bytes = RLIM_INFINITY) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(o, 1);
        ::dup2(e, 2);
        if (max_file_bytes != RLIM_INFINITY) {
            const struct rlimit lim = {max_file_bytes, max_file_bytes};
            if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(126);
            ::signal(SIGXFSZ, SIG_IGN);  // kept across exec
        }
        std::vector<char*> argv;
        std::string exe = ARCHES_CLI;
        argv.push_back(exe.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

struct CliResult {
    int exit_code = -1;  ///< the exit status, or 128 + the signal that killed it
    int killed_by = 0;   ///< the signal that killed it (0: it exited)
    std::string out, err;
};

/// Waits for a spawn_cli child and collects its result. `timeout` is a guard
/// against a hang, not a timing assertion: past it the child is killed
/// (killed_by = SIGKILL).
inline CliResult wait_cli(pid_t pid, const fs::path& out, const fs::path& err,
                          std::chrono::seconds timeout = std::chrono::seconds(300)) {
    const auto give_up = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > give_up) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            break;
        }
        ::usleep(2000);
    }
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.killed_by = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    r.out = read_bytes(out);
    r.err = read_bytes(err);
    return r;
}

/// Runs `arches args...` to completion (see spawn_cli for `max_file_bytes`).
inline CliResult run_cli(const std::vector<std::string>& args, rlim_t max_file_bytes = RLIM_INFINITY) {
    const fs::path tmp = fresh_dir("cli_io");
    const pid_t pid = spawn_cli(args, tmp / "out", tmp / "err", max_file_bytes);
    CliResult r = wait_cli(pid, tmp / "out", tmp / "err", std::chrono::hours(24));  // as long as it takes
    fs::remove_all(tmp);
    return r;
}

/// Kills (SIGCONT, then SIGKILL) and reaps a spawned child that a test did not
/// wait for, e.g. after a failed assertion, so that no run outlives its test.
class ChildGuard {
public:
    explicit ChildGuard(pid_t pid) : pid_(pid) {}
    ~ChildGuard() {
        if (pid_ <= 0) return;
        ::kill(pid_, SIGCONT);
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    ChildGuard(const ChildGuard&) = delete;
    ChildGuard& operator=(const ChildGuard&) = delete;
    pid_t pid() const { return pid_; }
    void release() { pid_ = -1; }  ///< the test reaped it

private:
    pid_t pid_;
};

/// Polls `done` every 2 ms until it holds (true) or `timeout` passes (false): a
/// guard against a hang, not a timing assertion.
inline bool wait_until(const std::function<bool()>& done, std::chrono::seconds timeout = std::chrono::seconds(120)) {
    const auto give_up = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
        if (std::chrono::steady_clock::now() > give_up) return false;
        ::usleep(2000);
    }
    return true;
}

/// Rows of a taps.csv (the lines after its header), 0 if it does not exist.
inline int settled_rows(const fs::path& taps_csv) {
    const std::string csv = read_bytes(taps_csv);
    const int lines = static_cast<int>(std::count(csv.begin(), csv.end(), '\n'));
    return lines > 0 ? lines - 1 : 0;
}

/// The files of a run directory that hold timings (wall and CPU seconds), so that a
/// resumed, sharded or interrupted run differs from an uninterrupted one only in them.
inline const std::vector<std::string> kTimedFiles = {"summary.json", "checkpoint.bin", "checkpoint.discarded.bin"};

/// Every regular file under `dir` (relative path -> bytes), except `skip` names and
/// the run directory's lock file (arches/run_lock.h: empty once released, but a
/// merged directory has none).
inline std::map<std::string, std::string> tree(const fs::path& dir, const std::vector<std::string>& skip) {
    std::map<std::string, std::string> m;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        const std::string name = e.path().filename().string();
        bool skipped = name == ".arches.lock";
        for (const auto& s : skip) skipped = skipped || name == s;
        if (!skipped) m[fs::relative(e.path(), dir).string()] = read_bytes(e.path());
    }
    return m;
}

/// The files that differ between two tree()s (added, removed or changed), by
/// name: what a test prints instead of the bytes when a directory changed.
inline std::vector<std::string> changed_files(const std::map<std::string, std::string>& before,
                                              const std::map<std::string, std::string>& after) {
    std::vector<std::string> names;
    for (const auto& [name, bytes] : before)
        if (!after.count(name)) names.push_back(name + " (removed)");
        else if (after.at(name) != bytes) names.push_back(name + " (changed)");
    for (const auto& [name, bytes] : after)
        if (!before.count(name)) names.push_back(name + " (added)");
    return names;
}

/// A small, fast scenario: 40 grains in a box 5 d wide (about 9 layers).
/// `replicas` chains per Gamma point (arches/chain.h).
inline std::string tiny_scenario(const std::string& gammas, int discard, int record, const std::string& extra = "",
                                 int replicas = 1) {
    return R"({"name": "tiny", "system": {"grains": 40, "box_width": 5.0},
      "protocol": {"gamma": )" + gammas + R"(, "taps_discard": )" + std::to_string(discard) +
           R"(, "taps_record": )" + std::to_string(record) + R"(, "replicas": )" + std::to_string(replicas) + R"(},
      "output": {"dump": "lammps")" + extra + "}}";
}

inline fs::path write_file(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

}  // namespace arches_test
