// An external start of a tapping run: a static configuration read from a file
// (a LAMMPS data file, arches/lammps_data.h, or a frame of a run's
// configurations.bin, arches/configuration_frames.h), and its check against the
// pile it will seed. Placing it into the pile is place_configuration() in
// arches/scene.h. Units: d, m, g; z vertical, the floor at z = box_z.
#pragma once

#include <cstdint>
#include <string>

#include "arches/configuration.h"
#include "arches/configuration_frames.h"
#include "arches/pile.h"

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

/// Checks that `c` can seed a pile of `grain_count` grains built from `pile`,
/// and throws InvalidParameter naming `source` (the file, say) and the first
/// problem, in this order:
///   - the grain count differs (names the expected and the found count);
///   - the grain diameter or the box width differs from the pile's by more than
///     1e-12 relative (the engine is monodisperse; the walls are the pile's);
///   - a non-finite grain value or floor height (names the grain and the field);
///   - a grain outside the box: its centre closer than d/2 - max_overlap to a side
///     wall or to the floor z = c.box_z (names the grain, its atom id = index + 1
///     as in a LAMMPS data file or dump, its position and the bound);
///   - two grains overlapping by more than max_overlap (names both, the overlap and
///     their distance; the largest such overlap, with the number of pairs over it).
/// max_overlap is pile.max_overlap, the engine's blow-up bound. Overlaps are found
/// on a cell grid of one diameter: O(N), for N up to 1e5 and beyond.
void validate_start_configuration(const Configuration& c, const PileDef& pile, int32_t grain_count,
                                  const std::string& source);

}  // namespace arches
