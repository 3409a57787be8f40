// Depth into the pile, measured from its free surface.
//
// The surface height is estimated robustly against a lone grain sitting on
// top: the box is cut into vertical columns of width ~ column_width (the number
// of columns is floor(L / column_width), so they tile the box exactly); in each
// column the highest grain top (z + d/2) of the grains whose centre lies in it
// is taken; the surface is the mean of these heights over non-empty columns.
// depth(z) = surface - z [d]: a point at the top of a column of grains has
// depth ~0, a grain centre in the top layer depth ~d/2.
#pragma once

#include "arches/configuration.h"

namespace arches {

/// Free-surface height [d] (absolute z), config.box_z if there are no grains.
double free_surface_height(const Configuration& config, double column_width = 1.0);

}  // namespace arches
