// An external start of a tapping run: a static configuration read from a file
// (a LAMMPS data file, arches/lammps_data.h, or a frame of a run's
// configurations.bin, arches/configuration_frames.h). Its check against the pile
// it will seed is validate_start_configuration() in arches/start_validation.h
// (included here; it reads no file, so it lives with the scene builders), and
// placing it into the pile is place_configuration() in arches/scene.h. Units: d,
// m, g; z vertical, the floor at z = box_z.
#pragma once

#include <cstdint>
#include <string>

#include "arches/configuration.h"
#include "arches/configuration_frames.h"
#include "arches/pile.h"
#include "arches/start_validation.h"  // validate_start_configuration (scene)

namespace arches {

/// Reads the configuration in `path`, telling the formats apart by content: a
/// file that begins with the frame magic "ARCHCFG1" is a configurations.bin, and
/// `tap` picks its frame (a tap number, or kLastTap = -1 for the last frame;
/// read_configuration_frame()); a text file is a LAMMPS data file, read with
/// read_lammps_data(path, pile) (floor at LAMMPS y = 0), and `tap` must then be
/// kLastTap (the file holds one configuration). A frame keeps its own box,
/// contacts, step and time (place_configuration() uses only the grains). Throws
/// std::runtime_error naming the file when it is missing, empty, of neither
/// format, or when the chosen reader rejects it. Does not validate: see below.
Configuration load_start_configuration(const std::string& path, int32_t tap, const PileDef& pile);

}  // namespace arches
