// Free-surface height of a pile (see arches/pile_depth.h).
#include "arches/pile_depth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "arches/errors.h"

namespace arches {

double free_surface_height(const Configuration& config, double column_width) {
    if (!(column_width > 0.0))
        throw InvalidParameter("surface column_width", format_value(column_width), "> 0 [d]");
    if (config.grains.empty() || !(config.box_width > 0.0)) return config.box_z;
    const int columns = std::max(1, static_cast<int>(std::floor(config.box_width / column_width)));
    const double width = config.box_width / columns;
    validate_sizes(config);
    std::vector<double> top(static_cast<size_t>(columns), -1.0e300);
    for (size_t i = 0; i < config.grains.size(); ++i) {
        const GrainState& g = config.grains[i];
        const int k = std::clamp(static_cast<int>(std::floor(g.x / width)), 0, columns - 1);
        top[static_cast<size_t>(k)] = std::max(top[static_cast<size_t>(k)], g.z + radius_of(config, i));
    }
    double sum = 0.0;
    int used = 0;
    for (double t : top)
        if (t > -1.0e299) {
            sum += t;
            ++used;
        }
    return sum / used;
}

}  // namespace arches
