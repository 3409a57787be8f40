#include "lammps_bench.h"

#include "arches/state_hash.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace arches::bench {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kInputFiles = {"gen_data.py", "model.in", "deposit.in", "static.in", "tap.in"};

std::string find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return {};
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        if (dir.empty()) continue;
        const fs::path candidate = fs::path(dir) / name;
        if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
    }
    return {};
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string width_text(double L) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", L);
    return buf;
}

// FNV-1a of the inputs and the system: the cache stamp of a settled restart.
std::string stamp_of(const LammpsSetup& s, int32_t n, double L) {
    arches::detail::StateHasher h;
    for (const auto& f : kInputFiles) h.add_text(read_text(fs::path(s.input_dir) / f));
    h.add_text(std::to_string(n) + " " + width_text(L));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h.value()));
    return buf;
}

int run_in(const std::string& dir, const std::string& command) {
    // One OpenMP thread in case the package was built with it; serial MPI (no mpirun).
    const std::string full = "cd " + shell_quote(dir) + " && OMP_NUM_THREADS=1 " + command + " > /dev/null 2>&1";
    return std::system(full.c_str());
}

}  // namespace

std::optional<LammpsSetup> find_lammps(const std::string& input_dir, const std::string& work_dir,
                                       std::string& why_not) {
    LammpsSetup s;
    s.executable = find_on_path("lmp");
    if (s.executable.empty()) {
        why_not = "`lmp` not found on PATH (apt-get install lammps)";
        return std::nullopt;
    }
    s.python = find_on_path("python3");
    if (s.python.empty()) {
        why_not = "`python3` not found on PATH (needed by bench/lammps/gen_data.py)";
        return std::nullopt;
    }
    for (const auto& f : kInputFiles)
        if (!fs::is_regular_file(fs::path(input_dir) / f)) {
            why_not = "LAMMPS input " + (fs::path(input_dir) / f).string() + " not found (use --lammps-inputs DIR)";
            return std::nullopt;
        }
    s.input_dir = input_dir;
    s.work_dir = work_dir;
    std::error_code ec;
    fs::create_directories(work_dir, ec);
    if (ec) {
        why_not = "cannot create work directory " + work_dir + ": " + ec.message();
        return std::nullopt;
    }
    for (const auto& f : kInputFiles)
        fs::copy_file(fs::path(input_dir) / f, fs::path(work_dir) / f, fs::copy_options::overwrite_existing);
    return s;
}

std::string prepare_lammps_pile(const LammpsSetup& s, int32_t n, double L) {
    const std::string N = std::to_string(n);
    const fs::path restart = fs::path(s.work_dir) / ("settled_N" + N + ".restart");
    const fs::path stamp_file = fs::path(s.work_dir) / ("settled_N" + N + ".stamp");
    const std::string stamp = stamp_of(s, n, L);
    if (fs::is_regular_file(restart) && fs::is_regular_file(stamp_file) && read_text(stamp_file) == stamp)
        return restart.string();

    const std::string data = "data_N" + N + ".lmp";
    if (run_in(s.work_dir, shell_quote(s.python) + " gen_data.py " + N + " " + width_text(L) + " " + data) != 0)
        throw std::runtime_error("gen_data.py failed for N = " + N + " in " + s.work_dir);
    const std::string log = "log.deposit_N" + N;
    const int rc = run_in(s.work_dir, shell_quote(s.executable) + " -in deposit.in -var N " + N + " -var L " +
                                          width_text(L) + " -log " + log + " -screen none");
    if (rc != 0 || !fs::is_regular_file(restart))
        throw std::runtime_error("LAMMPS deposit failed for N = " + N + "; see " +
                                 (fs::path(s.work_dir) / log).string());
    std::ofstream(stamp_file, std::ios::binary) << stamp;
    return restart.string();
}

std::optional<LammpsLoop> parse_loop_time(const std::string& text) {
    static const std::regex re(R"(Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps with ([0-9]+) atoms)");
    std::optional<LammpsLoop> last;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
        LammpsLoop l;
        l.loop_seconds = std::stod((*it)[1].str());
        l.procs = std::stoi((*it)[2].str());
        l.steps = std::stoll((*it)[3].str());
        l.atoms = std::stoll((*it)[4].str());
        l.particle_steps_per_second =
            l.loop_seconds > 0.0 ? static_cast<double>(l.atoms) * static_cast<double>(l.steps) / l.loop_seconds : 0.0;
        last = l;
    }
    return last;
}

namespace {
// Runs `lmp -in <input> -var N .. -var L .. <vars> -log <log>` and checks its one "Loop time" line.
LammpsLoop run_timed(const LammpsSetup& s, const std::string& input, int32_t n, double L, const std::string& vars,
                     const std::string& log, int64_t expected_steps) {
    const std::string N = std::to_string(n);
    const int rc = run_in(s.work_dir, shell_quote(s.executable) + " -in " + input + " -var N " + N + " -var L " +
                                          width_text(L) + " " + vars + " -log " + log + " -screen none");
    const fs::path log_path = fs::path(s.work_dir) / log;
    const auto loop = parse_loop_time(read_text(log_path));
    if (rc != 0 || !loop || (expected_steps > 0 && loop->steps != expected_steps) || loop->atoms != n)
        throw std::runtime_error("LAMMPS " + input + " failed or did not report `Loop time ... for " +
                                 (expected_steps > 0 ? std::to_string(expected_steps) : std::string("S")) +
                                 " steps with " + N + " atoms`; see " + log_path.string());
    return *loop;
}
}  // namespace

LammpsLoop time_lammps_static(const LammpsSetup& s, int32_t n, double L, int64_t steps, int repeat_index) {
    return run_timed(s, "static.in", n, L, "-var nsteps " + std::to_string(steps),
                     "log.static_N" + std::to_string(n) + "_r" + std::to_string(repeat_index), steps);
}

LammpsLoop time_lammps_tap(const LammpsSetup& s, int32_t n, double L, double gamma, int64_t relax_steps,
                           int repeat_index) {
    char vars[128];
    std::snprintf(vars, sizeof vars, "-var Gamma %.17g -var nrelax %lld", gamma, static_cast<long long>(relax_steps));
    return run_timed(s, "tap.in", n, L, vars, "log.tap_N" + std::to_string(n) + "_r" + std::to_string(repeat_index),
                     0);
}

}  // namespace arches::bench
