// LAMMPS (serial `lmp`) on the same system, for ratios measured in the same run.
//
// The inputs live in bench/lammps/ (copies of the peer scripts). They are copied into a work
// directory inside the build tree; gen_data.py -> deposit.in makes a settled restart (cached
// there, keyed by N, L and the inputs' content), static.in times S steps on it, tap.in one tap.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace arches::bench {

/// Where LAMMPS runs.
struct LammpsSetup {
    std::string executable;   ///< absolute path of lmp
    std::string python;       ///< absolute path of python3 (for gen_data.py)
    std::string input_dir;    ///< bench/lammps/ in the source tree
    std::string work_dir;     ///< scratch directory inside the build tree
};

/// Finds `lmp` and `python3` on PATH and the inputs; returns nothing and fills `why_not` when
/// LAMMPS cannot run.
std::optional<LammpsSetup> find_lammps(const std::string& input_dir, const std::string& work_dir,
                                       std::string& why_not);

/// The settled LAMMPS pile for (N, L): deposits it unless a restart made from the same inputs
/// exists. Returns the restart's path; throws std::runtime_error naming the log on failure.
std::string prepare_lammps_pile(const LammpsSetup& setup, int32_t grain_count, double box_width);

/// Parsed from "Loop time of T on P procs for S steps with N atoms".
struct LammpsLoop {
    double loop_seconds = 0.0;
    int32_t procs = 0;
    int64_t steps = 0;
    int64_t atoms = 0;
    double particle_steps_per_second = 0.0;
};
/// Parses the last "Loop time" line of a LAMMPS log; nothing if absent.
std::optional<LammpsLoop> parse_loop_time(const std::string& log_text);

/// Runs static.in for `steps` steps on the settled pile; throws std::runtime_error on failure.
LammpsLoop time_lammps_static(const LammpsSetup& setup, int32_t grain_count, double box_width, int64_t steps,
                              int repeat_index);

/// Runs tap.in: one Gamma tap of the whole box (half-sine pulse, nu = pi/2, region walls) and
/// `relax_steps` steps of relaxation, from the settled pile; throws std::runtime_error on failure.
LammpsLoop time_lammps_tap(const LammpsSetup& setup, int32_t grain_count, double box_width, double gamma,
                           int64_t relax_steps, int repeat_index);

}  // namespace arches::bench
