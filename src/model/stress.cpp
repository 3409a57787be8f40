// Per-grain stress tensor, Eq. (3) (see arches/stress.h).
#include "arches/stress.h"

#include <cmath>

namespace arches {

void branch_vectors(const ContactState& c, double diameter_i, double diameter_j, double& bix, double& biz,
                    double& bjx, double& bjz) {
    // The contact point is mid-overlap on the line of centres (configuration.h).
    const double reach_i = 0.5 * diameter_i - 0.5 * c.overlap;
    const double reach_j = 0.5 * diameter_j - 0.5 * c.overlap;
    bix = reach_i * c.nx;
    biz = reach_i * c.nz;
    bjx = -(reach_j * c.nx);
    bjz = -(reach_j * c.nz);
}

void force_on_i(const ContactState& c, double& fx, double& fz) {
    const double tx = -c.nz, tz = c.nx;
    fx = -c.normal_force * c.nx + c.tangential_force * tx;
    fz = -c.normal_force * c.nz + c.tangential_force * tz;
}

std::vector<StressTensor> grain_stresses(const Configuration& config) {
    validate_sizes(config);
    std::vector<StressTensor> out(config.grains.size());
    auto add = [&](size_t i, double fx, double fz, double bx, double bz) {
        const double r = radius_of(config, i);
        const double scale = -1.0 / (M_PI * r * r);  // each grain's own area; compression positive
        StressTensor& s = out[i];
        s.xx += scale * fx * bx;
        s.xz += scale * fx * bz;
        s.zx += scale * fz * bx;
        s.zz += scale * fz * bz;
    };
    for (const ContactState& c : config.contacts) {
        const size_t i = static_cast<size_t>(c.i);
        const bool wall = is_wall(c.j);
        // A wall is an infinite disk: its branch vector is never used.
        const double dj = wall ? diameter_of(config, i) : diameter_of(config, static_cast<size_t>(c.j));
        double fx, fz, bix, biz, bjx, bjz;
        force_on_i(c, fx, fz);
        branch_vectors(c, diameter_of(config, i), dj, bix, biz, bjx, bjz);
        add(i, fx, fz, bix, biz);
        if (!wall) add(static_cast<size_t>(c.j), -fx, -fz, bjx, bjz);
    }
    return out;
}

}  // namespace arches
