// The per-grain scalars of the render buffers that come from the pile's
// configuration, not from a grain's own state: one code for both embedding
// paths' fill_scalars (GranularPile, GrainField).
#pragma once

#include "arches/box2d/granular_pile.h"
#include "arches/configuration.h"

namespace arches::box2d::detail {

/// out[i] for every grain of `c`: Tr sigma_i of grain_stresses (StressTrace) or the
/// arch of find_arches over find_supports (ArchId). Not for Speed (a grain's own).
void fill_configuration_scalars(GranularPile::GrainScalar scalar, const Configuration& c, float* out);

}  // namespace arches::box2d::detail
