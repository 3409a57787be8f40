// Packing fraction of a static pile, measured as in the paper: in a horizontal
// slab of full box width that covers a fraction (50%) of the column height and
// is vertically centred on the centre of mass. Disk areas are clipped exactly at
// the slab's edges (circular segments), so a disk cut by an edge contributes only
// the part inside the slab (notes section 2.6).
//
// Column height H: from the floor (Configuration::box_z) to the highest point of
// any grain (max z_i + R). The slab is [z_cm - f H / 2, z_cm + f H / 2], clipped
// to the floor if it would reach below it.
#pragma once

#include "arches/configuration.h"

namespace arches {

struct PackingFractionDef {
    double slab_fraction = 0.5;  ///< slab height / column height [-], 0 < f <= 1
};

struct PackingFraction {
    double phi = 0.0;            ///< disk area inside the slab / slab area [-]
    double slab_bottom = 0.0;    ///< [d], absolute z
    double slab_top = 0.0;       ///< [d], absolute z
    double column_height = 0.0;  ///< H [d], measured from the floor
    double centre_of_mass_z = 0.0;  ///< z_cm [d], absolute
};

/// Area [d^2] of a disk of radius r centred at height zc that lies between the
/// heights lo and hi (lo <= hi). Exact (circular segments).
double disk_area_in_band(double zc, double r, double lo, double hi);

/// Throws InvalidParameter if the slab fraction is not in (0, 1].
PackingFraction measure_packing_fraction(const Configuration& config, const PackingFractionDef& def = {});

}  // namespace arches
