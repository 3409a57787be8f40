// `arches export CONFIGURATIONS.bin [--tap T] --lammps-data OUT.data`: writes one
// recorded static configuration of a run (default: the last frame) as a LAMMPS
// data file (atom_style sphere, 2D; format in arches/lammps_data.h), so that
// LAMMPS can start from the same configuration as arches. Refuses to overwrite
// OUT; writes it atomically (temporary file + rename).
#include <cstdio>
#include <memory>
#include <string>

#include "arches/configuration_frames.h"
#include "arches/errors.h"
#include "arches/lammps_data.h"
#include "commands.h"

namespace arches::cli {

void add_export_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("export", "write a recorded configuration (configurations.bin frame) as a LAMMPS data file");
    struct Args {
        std::string input, lammps_data;
        int32_t tap = kLastTap;
        bool quiet = false;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("configurations", a->input, "a run's point_NNN/configurations.bin")->required();
    cmd->add_option("--tap", a->tap, "tap number of the frame (-1: the last frame)")->capture_default_str();
    cmd->add_option("--lammps-data", a->lammps_data, "LAMMPS data file to write (must not exist)")->required();
    cmd->add_flag("--quiet,-q", a->quiet, "no summary on stderr");
    cmd->callback([a]() {
        const ConfigurationFrame f = read_configuration_frame(a->input, a->tap);
        const std::string origin = "arches export of " + a->input + ": point " + std::to_string(f.point) + ", tap " +
                                   std::to_string(f.tap) + ", Gamma = " + format_value(f.gamma) + ", step " +
                                   std::to_string(f.config.step) + ", time " + format_value(f.config.time);
        write_lammps_data(a->lammps_data, f.config, origin);
        if (!a->quiet)
            std::fprintf(stderr, "arches export: tap %d of %s (%zu grains) written to %s\n", f.tap, a->input.c_str(),
                         f.config.grains.size(), a->lammps_data.c_str());
    });
}

}  // namespace arches::cli
