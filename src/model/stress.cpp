// Per-grain stress tensor, Eq. (3) (see arches/stress.h).
#include "arches/stress.h"

#include <cmath>

namespace arches {

void branch_vectors(const ContactState& c, double diameter, double& bix, double& biz, double& bjx, double& bjz) {
    // The contact point is mid-overlap on the line of centres (configuration.h).
    const double reach = 0.5 * diameter - 0.5 * c.overlap;
    bix = reach * c.nx;
    biz = reach * c.nz;
    bjx = -bix;
    bjz = -biz;
}

void force_on_i(const ContactState& c, double& fx, double& fz) {
    const double tx = -c.nz, tz = c.nx;
    fx = -c.normal_force * c.nx + c.tangential_force * tx;
    fz = -c.normal_force * c.nz + c.tangential_force * tz;
}

std::vector<StressTensor> grain_stresses(const Configuration& config) {
    std::vector<StressTensor> out(config.grains.size());
    const double r = 0.5 * config.grain_diameter;
    const double scale = -1.0 / (M_PI * r * r);  // compression positive
    auto add = [&](StressTensor& s, double fx, double fz, double bx, double bz) {
        s.xx += scale * fx * bx;
        s.xz += scale * fx * bz;
        s.zx += scale * fz * bx;
        s.zz += scale * fz * bz;
    };
    for (const ContactState& c : config.contacts) {
        double fx, fz, bix, biz, bjx, bjz;
        force_on_i(c, fx, fz);
        branch_vectors(c, config.grain_diameter, bix, biz, bjx, bjz);
        add(out[static_cast<size_t>(c.i)], fx, fz, bix, biz);
        if (!is_wall(c.j)) add(out[static_cast<size_t>(c.j)], -fx, -fz, bjx, bjz);
    }
    return out;
}

}  // namespace arches
