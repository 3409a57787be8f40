// The check an external start must pass before it seeds a pile: a static
// configuration (read by arches/start_configuration.h, or built by hand) against
// the pile definition and grain count it is for. Units: d, m, g; z vertical, the
// floor at z = box_z.
#pragma once

#include <cstdint>
#include <string>

#include "arches/configuration.h"
#include "arches/pile.h"

namespace arches {

/// Checks that `c` can seed a pile of `grain_count` grains built from `pile`,
/// and throws InvalidParameter naming `source` (the file, say) and the first
/// problem, in this order:
///   - the grain count differs (names the expected and the found count);
///   - the grain diameter or the box width differs from the pile's by more than
///     1e-12 relative (the walls are the pile's);
///   - `c` has per-grain diameters (place_configuration builds monosized grains);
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
