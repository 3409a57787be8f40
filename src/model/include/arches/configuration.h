// A read-only snapshot of a pile: grains and contacts at one instant.
//
// This is the interface between the engine and everything downstream
// (analysis, outputs, viewers). It holds plain values only; building it never
// changes the simulation.
//
// Geometry and sign conventions (all quantities in reduced units d, m, g):
//   x horizontal (0 at the left wall, box_width at the right wall), z vertical up,
//   the floor at z = box_z. Angles and angular velocities counter-clockwise.
//   For a contact (i, j): n = unit vector from the centre of i towards j (for a
//   wall, towards the wall), t = (-n_z, n_x). The force on i is
//       f_i = -normal_force * n + tangential_force * t
//   and the force on j (if j is a grain) is -f_i. The contact point lies on the
//   line of centres, in the middle of the overlap: c = r_i + (R_i - overlap/2) n,
//   so the branch vector of i is b_i = (R_i - overlap/2) n and, for a grain j,
//   b_j = -(R_j - overlap/2) n.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace arches {

/// Ids used in place of a grain index for the box walls (a wall is an
/// infinite-radius, infinite-mass disk).
enum WallId : int32_t {
    kFloor = -1,
    kLeftWall = -2,
    kRightWall = -3,
};
inline bool is_wall(int32_t id) { return id < 0; }
/// Ids from kFirstBodyContact down name one of an application's bodies in place of
/// a grain j: the b2World embedding's fixture children (box2d::GrainField numbers
/// its k-th as kFirstBodyContact - k). Such a contact is a wall to the analysis (an
/// infinite-mass support with a normal and a contact point), but not one of the
/// paper's box: the ids between kRightWall and kFirstBodyContact are unused.
constexpr int32_t kFirstBodyContact = -16;
inline bool is_body_contact(int32_t id) { return id <= kFirstBodyContact; }

struct GrainState {
    double x;      ///< centre, horizontal [d]
    double z;      ///< centre, vertical [d]
    double theta;  ///< orientation [rad]
    double vx;     ///< velocity [sqrt(gd)]
    double vz;     ///< velocity [sqrt(gd)]
    double omega;  ///< angular velocity [sqrt(g/d)], counter-clockwise
};

struct ContactState {
    int32_t i;                ///< grain index
    int32_t j;                ///< grain index (> i), a WallId (< 0) or a body (is_body_contact)
    double nx, nz;            ///< unit normal from i towards j [-]
    double px, pz;            ///< contact point [d]
    double overlap;           ///< xi [d]
    double zeta;              ///< tangential spring elongation [d]
    double normal_force;      ///< F_n [mg], > 0 repulsive
    double tangential_force;  ///< F_t [mg] along t on i
    bool sliding;             ///< at the Coulomb limit in the last step
    int64_t formed_step;      ///< step at which this contact began
    uint64_t formed_order;    ///< global formation sequence number (strict order of births)
};

struct Configuration {
    int64_t step = 0;           ///< steps since the pile was created
    double time = 0.0;          ///< [sqrt(d/g)]
    double box_width = 0.0;     ///< L [d]
    double box_z = 0.0;         ///< current floor height [d] (the box moves during a tap)
    double box_vz = 0.0;        ///< current box velocity [sqrt(gd)]
    double grain_diameter = 1.0;///< d [d]: every grain's, or the mean of `diameters`
    double grain_mass = 1.0;    ///< m [m]: every grain's, or the mass of a grain of diameter d
    std::vector<GrainState> grains;
    std::vector<ContactState> contacts;  ///< touching contacts, ordered by (i, j)
    /// Per-grain diameters [d] and masses [m], index-aligned with `grains`, for
    /// a polydisperse pile; both empty for a monodisperse one (every grain
    /// grain_diameter and grain_mass). Read them through diameter_of / mass_of.
    std::vector<double> diameters, masses;
};

/// Diameter of grain i [d].
inline double diameter_of(const Configuration& c, std::size_t i) {
    return c.diameters.empty() ? c.grain_diameter : c.diameters[i];
}
/// Radius of grain i [d].
inline double radius_of(const Configuration& c, std::size_t i) { return 0.5 * diameter_of(c, i); }
/// Mass of grain i [m].
inline double mass_of(const Configuration& c, std::size_t i) { return c.masses.empty() ? c.grain_mass : c.masses[i]; }
/// The largest grain diameter [d].
double largest_diameter(const Configuration& c);
/// Throws InvalidParameter unless `diameters` and `masses` are both empty or
/// both hold one finite positive value per grain.
void validate_sizes(const Configuration& c);

}  // namespace arches
