// Hand-made static configurations for the analysis tests: grains placed by
// hand, contacts whose geometry (normal, contact point, overlap) is computed
// exactly as the engine does (arches/configuration.h), with chosen forces and
// formation order.
#pragma once

#include <cmath>
#include <utility>

#include "arches/configuration.h"

namespace arches::test {

class HandMadeConfiguration {
public:
    explicit HandMadeConfiguration(double box_width, double floor_z = 0.0) {
        config_.box_width = box_width;
        config_.box_z = floor_z;
    }
    int32_t grain(double x, double z) {
        config_.grains.push_back({x, z, 0.0, 0.0, 0.0, 0.0});
        if (!config_.diameters.empty()) add_size(config_.grain_diameter);
        return static_cast<int32_t>(config_.grains.size()) - 1;
    }
    /// A grain of its own diameter [d]: the configuration becomes polydisperse
    /// (masses proportional to area, grain_mass at grain_diameter).
    int32_t grain(double x, double z, double diameter) {
        if (config_.diameters.empty())
            for (size_t k = 0; k < config_.grains.size(); ++k) add_size(config_.grain_diameter);
        config_.grains.push_back({x, z, 0.0, 0.0, 0.0, 0.0});
        add_size(diameter);
        return static_cast<int32_t>(config_.grains.size()) - 1;
    }
    /// Contact of grain i with grain or wall j, born at `order`; F_n, F_t in mg.
    ContactState& contact(int32_t i, int32_t j, uint64_t order, double fn = 0.0, double ft = 0.0) {
        if (j >= 0 && j < i) std::swap(i, j);  // F_n, F_t are unchanged by the swap (n and t flip)
        const GrainState& a = config_.grains[static_cast<size_t>(i)];
        const double r = radius_of(config_, static_cast<size_t>(i));
        ContactState c{};
        c.i = i;
        c.j = j;
        if (j >= 0) {
            const GrainState& b = config_.grains[static_cast<size_t>(j)];
            const double dx = b.x - a.x, dz = b.z - a.z, d = std::sqrt(dx * dx + dz * dz);
            c.nx = dx / d;
            c.nz = dz / d;
            c.overlap = r + radius_of(config_, static_cast<size_t>(j)) - d;
        } else if (j == kFloor) {
            c.nx = 0.0;
            c.nz = -1.0;
            c.overlap = r - (a.z - config_.box_z);
        } else if (j == kLeftWall) {
            c.nx = -1.0;
            c.nz = 0.0;
            c.overlap = r - a.x;
        } else {
            c.nx = 1.0;
            c.nz = 0.0;
            c.overlap = r - (config_.box_width - a.x);
        }
        c.px = a.x + (r - 0.5 * c.overlap) * c.nx;
        c.pz = a.z + (r - 0.5 * c.overlap) * c.nz;
        c.normal_force = fn;
        c.tangential_force = ft;
        c.formed_order = order;
        c.formed_step = static_cast<int64_t>(order);
        config_.contacts.push_back(c);
        return config_.contacts.back();
    }
    const Configuration& get() const { return config_; }
    Configuration& get() { return config_; }

private:
    void add_size(double diameter) {
        config_.diameters.push_back(diameter);
        const double ratio = diameter / config_.grain_diameter;
        config_.masses.push_back(config_.grain_mass * ratio * ratio);
    }
    Configuration config_;
};

/// Polar offset: the point at distance `dist` from (x, z) in direction `deg` degrees.
inline std::pair<double, double> polar(double x, double z, double dist, double deg) {
    const double a = deg * M_PI / 180.0;
    return {x + dist * std::cos(a), z + dist * std::sin(a)};
}

/// A 3-grain arch A-B-C bridging a gap above two floor grains X and Y (the
/// arch bases): grains 0 X, 1 Y, 2 A, 3 B (the top, at (3, 3)), 4 C. From B, A
/// and C sit at 210 and 330 deg; X at 240 deg from A, Y at 300 deg from C.
/// A's contacts with X (240 deg) and B (30 deg) enclose the downward vertical:
/// the chord crosses x_A 0.183 d below its centre. Contacts 0-1: X, Y on the
/// floor (F_n 3 mg); 2-3: X-A, Y-C (F_n other_force, F_t +-0.25 mg); 4-5: A-B,
/// B-C, the MSCs (F_n msc_force, F_t +-0.5 mg); formation orders 0..5.
inline HandMadeConfiguration bridge_over_gap(double msc_force = 0.0, double other_force = 0.0) {
    const double bx = 3.0, bz = 3.0;
    const auto [ax, az] = polar(bx, bz, 1.0, 210);
    const auto [cx, cz] = polar(bx, bz, 1.0, 330);
    const auto [xx, xz] = polar(ax, az, 1.0, 240);
    const auto [yx, yz] = polar(cx, cz, 1.0, 300);
    HandMadeConfiguration h(6.0, xz - 0.5);  // the floor touches X and Y
    h.grain(xx, xz);
    h.grain(yx, yz);
    h.grain(ax, az);
    h.grain(bx, bz);
    h.grain(cx, cz);
    h.contact(0, kFloor, 0, 3.0, 0.0);
    h.contact(1, kFloor, 1, 3.0, 0.0);
    h.contact(0, 2, 2, other_force, 0.25);
    h.contact(1, 4, 3, other_force, -0.25);
    h.contact(2, 3, 4, msc_force, 0.5);
    h.contact(3, 4, 5, msc_force, -0.5);
    return h;
}

}  // namespace arches::test
