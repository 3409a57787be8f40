// Slab packing fraction with exact clipping of disks at the slab edges.
#include "arches/packing_fraction.h"

#include <algorithm>
#include <cmath>

#include "arches/errors.h"

namespace arches {
namespace {

// Area of a disk of radius r (centre at 0) below the height h: the disk area
// minus the circular segment above h. A(-r) = 0, A(0) = pi r^2 / 2, A(r) = pi r^2.
double area_below(double h, double r) {
    if (h <= -r) return 0.0;
    if (h >= r) return M_PI * r * r;
    return r * r * (M_PI - std::acos(h / r)) + h * std::sqrt(r * r - h * h);
}

}  // namespace

double disk_area_in_band(double zc, double r, double lo, double hi) {
    if (!(hi > lo)) return 0.0;
    return area_below(hi - zc, r) - area_below(lo - zc, r);
}

PackingFraction measure_packing_fraction(const Configuration& config, const PackingFractionDef& def) {
    if (!(def.slab_fraction > 0.0 && def.slab_fraction <= 1.0))
        throw InvalidParameter("packing_fraction.slab_fraction", format_value(def.slab_fraction), "0 < f <= 1");
    PackingFraction out;
    if (config.grains.empty() || !(config.box_width > 0.0)) return out;
    validate_sizes(config);
    double top = config.box_z, sum_z = 0.0;
    for (size_t i = 0; i < config.grains.size(); ++i) {
        top = std::max(top, config.grains[i].z + radius_of(config, i));
        sum_z += config.grains[i].z;
    }
    out.centre_of_mass_z = sum_z / static_cast<double>(config.grains.size());
    out.column_height = top - config.box_z;
    const double half = 0.5 * def.slab_fraction * out.column_height;
    out.slab_bottom = std::max(config.box_z, out.centre_of_mass_z - half);
    out.slab_top = out.centre_of_mass_z + half;
    const double slab_area = (out.slab_top - out.slab_bottom) * config.box_width;
    if (!(slab_area > 0.0)) return out;
    double covered = 0.0;
    for (size_t i = 0; i < config.grains.size(); ++i)
        covered += disk_area_in_band(config.grains[i].z, radius_of(config, i), out.slab_bottom, out.slab_top);
    out.phi = covered / slab_area;
    return out;
}

}  // namespace arches
