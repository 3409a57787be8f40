// Per-grain sizes of a configuration (arches/configuration.h).
#include "arches/configuration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/errors.h"

namespace arches {

double largest_diameter(const Configuration& c) {
    double d = c.diameters.empty() ? c.grain_diameter : 0.0;
    for (double x : c.diameters) d = std::max(d, x);
    return d;
}

void validate_sizes(const Configuration& c) {
    if (c.diameters.empty() != c.masses.empty())
        throw InvalidParameter("configuration sizes",
                               std::to_string(c.diameters.size()) + " diameters and " +
                                   std::to_string(c.masses.size()) + " masses",
                               "both empty (monodisperse) or one of each per grain");
    if (c.diameters.empty()) return;
    if (c.diameters.size() != c.grains.size() || c.masses.size() != c.grains.size())
        throw InvalidParameter("configuration sizes", std::to_string(c.diameters.size()) + " diameters",
                               "one per grain (" + std::to_string(c.grains.size()) + ")");
    for (size_t i = 0; i < c.grains.size(); ++i) {
        if (!(c.diameters[i] > 0.0 && std::isfinite(c.diameters[i])))
            throw InvalidParameter("diameter of grain " + std::to_string(i), format_value(c.diameters[i]),
                                   "a finite number > 0 [d]");
        if (!(c.masses[i] > 0.0 && std::isfinite(c.masses[i])))
            throw InvalidParameter("mass of grain " + std::to_string(i), format_value(c.masses[i]),
                                   "a finite number > 0 [m]");
    }
}

}  // namespace arches
