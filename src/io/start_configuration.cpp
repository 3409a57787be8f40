// An external start: telling a configurations.bin from a LAMMPS data file and
// reading it (arches/start_configuration.h).
#include "arches/start_configuration.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "arches/lammps_data.h"

namespace arches {

Configuration load_start_configuration(const std::string& path, int32_t tap, const PileDef& pile) {
    char head[4096];
    size_t got = 0;
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw std::runtime_error(path + ": cannot open start configuration: " + std::strerror(errno));
        in.read(head, sizeof head);
        got = static_cast<size_t>(in.gcount());
    }
    if (got == 0)
        throw std::runtime_error(path + ": empty file: expected a configurations.bin or a LAMMPS data file");
    // ARCHCFG1: monosized frames; ARCHCFG2: frames with every grain's diameter and mass.
    if (got >= 8 && (std::memcmp(head, "ARCHCFG1", 8) == 0 || std::memcmp(head, "ARCHCFG2", 8) == 0))
        return read_configuration_frame(path, tap).config;
    if (std::memchr(head, '\0', got) != nullptr)
        throw std::runtime_error(path + ": neither a configurations.bin (it does not begin with \"ARCHCFG1\" or "
                                        "\"ARCHCFG2\") nor a LAMMPS data file (it is not text)");
    if (tap != kLastTap)
        throw std::runtime_error(path + ": tap " + std::to_string(tap) +
                                 ": a LAMMPS data file holds one configuration; a tap picks a frame of a "
                                 "configurations.bin only (expected -1)");
    return read_lammps_data(path, pile);
}

}  // namespace arches
