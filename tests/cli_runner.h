// Helpers for tests that drive the arches binary (ARCHES_CLI) as a user would.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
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

/// Starts `arches args...` with stdout/stderr to files; returns the pid.
inline pid_t spawn_cli(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(o, 1);
        ::dup2(e, 2);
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
    int exit_code = -1;
    std::string out, err;
};

/// Runs `arches args...` to completion.
inline CliResult run_cli(const std::vector<std::string>& args) {
    const fs::path tmp = fresh_dir("cli_io");
    const pid_t pid = spawn_cli(args, tmp / "out", tmp / "err");
    int status = 0;
    ::waitpid(pid, &status, 0);
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_bytes(tmp / "out");
    r.err = read_bytes(tmp / "err");
    fs::remove_all(tmp);
    return r;
}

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
