// The geometry and kinematics of one contact, in the conventions of
// arches/configuration.h, shared by every place that builds the input of the
// contact law (arches/contact_law.h) or reports a contact: the engine's pair loop
// and wall pass, the engine's snapshot (Pile::configuration) and the b2World
// embedding (arches/box2d/).
//
//   n    unit normal from grain i towards j, or towards the wall [-]
//   t    = (-n_z, n_x)
//   xi   overlap [d], > 0 while touching
//   v_n  = -(v_i - v_j).n [sqrt(gd)], > 0 when the contact opens
//   v_t  = (v_i - v_j).t + R_i w_i + R_j w_j [sqrt(gd)] (a wall: R_j w_j = 0 and v_j the
//        velocity of the wall's material point at the contact)
//   the force on i  = -F_n n + F_t t [mg] (on j the opposite), the torque on i and
//        on j R F_t [mgd] each.
//
// Bits: every function is inline and spells its arithmetic in one fixed order, so
// each caller computes exactly what it always computed (-ffp-contract=off, no
// fast-math). Two things are not the same everywhere, and are named:
//   - the normal of a grain pair is (dx, dz) / r (Normalise::ByDivision: snapshots
//     and the embedding report that) or (dx, dz) * (1 / r) (ByReciprocal: the force
//     loop, one division for both components). The two may differ in the last bit; unifying
//     them would change either the trajectory or the reported normals.
//   - the box's walls are axis-aligned, so their frames (FloorFrame, LeftWallFrame,
//     RightWallFrame) drop the products with the zero components of n and t: the
//     general formula would give the same values but multiply by 0 (and turn an
//     infinite velocity into NaN), and cost the wall pass those multiplications.
#pragma once

#include "arches/contact_law.h"

namespace arches {

/// How the normal of a grain pair is divided by the centre distance r.
enum class Normalise {
    ByDivision,   ///< n = (dx / r, dz / r)
    ByReciprocal  ///< n = (dx * (1/r), dz * (1/r))
};

/// A contact frame with a normal known at run time (a grain pair, a Box2D edge).
struct ContactFrame {
    double nx = 0.0, nz = 0.0;  ///< unit normal from i towards j [-]

    double normal_velocity(double dvx, double dvz) const { return -(dvx * nx + dvz * nz); }
    double tangential_velocity(double dvx, double dvz) const { return -dvx * nz + dvz * nx; }
    /// The force on i, -F_n n + F_t t [mg].
    double force_x(double fn, double ft) const { return -fn * nx - ft * nz; }
    double force_z(double fn, double ft) const { return -fn * nz + ft * nx; }
};

/// The floor of the box: n = (0, -1), t = (1, 0).
struct FloorFrame {
    static constexpr double nx = 0.0, nz = -1.0;
    static double normal_velocity(double /*dvx*/, double dvz) { return dvz; }
    static double tangential_velocity(double dvx, double /*dvz*/) { return dvx; }
    static double force_x(double /*fn*/, double ft) { return ft; }
    static double force_z(double fn, double /*ft*/) { return fn; }
};
/// The left wall at x = 0: n = (-1, 0), t = (0, -1).
struct LeftWallFrame {
    static constexpr double nx = -1.0, nz = 0.0;
    static double normal_velocity(double dvx, double /*dvz*/) { return dvx; }
    static double tangential_velocity(double /*dvx*/, double dvz) { return -dvz; }
    static double force_x(double fn, double /*ft*/) { return fn; }
    static double force_z(double /*fn*/, double ft) { return -ft; }
};
/// The right wall at x = L: n = (1, 0), t = (0, 1).
struct RightWallFrame {
    static constexpr double nx = 1.0, nz = 0.0;
    static double normal_velocity(double dvx, double /*dvz*/) { return -dvx; }
    static double tangential_velocity(double /*dvx*/, double dvz) { return dvz; }
    static double force_x(double fn, double /*ft*/) { return -fn; }
    static double force_z(double /*fn*/, double ft) { return ft; }
};

/// The frame whose normal points along (dx, dz), of length r > 0 [d]: for a grain
/// pair the centre offset r_j - r_i, for a Box2D edge the offset from the centre
/// to the closest point of the edge.
template <Normalise kHow>
inline ContactFrame frame_along(double dx, double dz, double r) {
    if (kHow == Normalise::ByReciprocal) {
        const double inv = 1.0 / r;
        return {dx * inv, dz * inv};
    }
    return {dx / r, dz / r};
}

/// Overlap of two grains whose radii sum to `contact_distance` [d], centres r apart [d].
inline double pair_overlap(double contact_distance, double r) { return contact_distance - r; }
/// Overlap of a grain of radius R centred at height z with the floor at floor_z [d].
inline double floor_overlap(double R, double z, double floor_z) { return R - (z - floor_z); }
/// Overlap of a grain of radius R centred at x with the left wall at x = 0 [d].
inline double left_wall_overlap(double R, double x) { return R - x; }
/// Overlap of a grain of radius R centred at x with the right wall at x = L [d].
inline double right_wall_overlap(double R, double x, double L) { return R - (L - x); }

/// The law's input: overlap xi [d], and v_n, v_t [sqrt(gd)] from the relative
/// velocity (dvx, dvz) = v_i - v_j of the centres (for a wall, of the wall's
/// material point) and the rolling term R_i w_i + R_j w_j [sqrt(gd)].
template <class Frame>
inline ContactKinematics contact_kinematics(const Frame& n, double overlap, double dvx, double dvz, double rolling) {
    return {overlap, n.normal_velocity(dvx, dvz), n.tangential_velocity(dvx, dvz) + rolling};
}

/// The contact point, in the middle of the overlap on the line of centres:
/// r_i + (R - xi/2) n [d] (configuration.h).
struct ContactPoint {
    double x, z;
};
inline ContactPoint contact_point(double xi, double zi, double R, double overlap, double nx, double nz) {
    return {xi + (R - 0.5 * overlap) * nx, zi + (R - 0.5 * overlap) * nz};
}

}  // namespace arches
