// Loads on the box walls: the force the grains exert on the floor and on each side
// wall, summed over that wall's contacts and split into the wall's normal and
// tangential directions. Units: forces mg.
//
// From the contact convention of arches/configuration.h: the force on grain i of
// a wall contact is f_i = -F_n n + F_t t, t = (-n_z, n_x), with n pointing from
// the grain into the wall (floor (0,-1), left wall (-1,0), right wall (1,0)); the
// force on the wall is F = -f_i = F_n n - F_t t. Per wall:
//   floor       normal = -F_z = F_n   > 0: the grains push the floor down (compressive)
//               shear  =  F_x = -F_t  along +x
//   left wall   normal = -F_x = F_n   > 0: the grains push the wall outward (towards -x)
//               shear  =  F_z = F_t   along +z
//   right wall  normal =  F_x = F_n   > 0: the grains push the wall outward (towards +x)
//               shear  =  F_z = -F_t  along +z
// A side wall's shear is negative when the grains drag it down, i.e. when its
// friction holds grains up.
//
// Force balance. Summing m a_i = m g + (contact forces) over the grains, the
// grain-grain forces cancel and (g = (g_x, g_z), g_z = -1 for the paper's gravity)
//   sum_i m a_z,i = N m g_z + floor.normal - left.shear - right.shear
//   sum_i m a_x,i = N m g_x - floor.shear  + left.normal - right.normal
// The walls' force on the grains, support_z() = floor.normal - left.shear -
// right.shear and support_x() = left.normal - right.normal - floor.shear, thus
// equals -N m g (N m |g| upwards for a pile at rest) plus sum_i m a_i, which is
// sum_i of the grains' net forces (Pile::net_force, gravity included).
//
// An application's bodies (contacts whose j is a body id, is_body_contact: the
// b2World embedding's fixtures, box2d::GrainField) are supports too, but their
// normals point anywhere, so their loads are kept as forces in the world's axes,
// one BodyLoad per id: F = -f_i summed over the body's contacts. The supports'
// force on the grains then also counts them: support_z() subtracts sum F_z of the
// bodies, support_x() sum F_x. A pile held only by a GrainField's static bodies
// (a container drawn as edges and boxes) has no floor or wall contact at all, and
// support_z() is still N m |g| at rest.
//
// Pure: a function of the configuration's contact list (the forces stored with
// it), no state.
#pragma once

#include <cstdint>
#include <vector>

#include "arches/configuration.h"

namespace arches {

struct WallLoad {
    double normal = 0.0;   ///< along the wall's outward normal, > 0 compressive [mg]
    double shear = 0.0;    ///< floor: along +x; side walls: along +z [mg]
    int32_t contacts = 0;  ///< touching contacts with this wall [-]
};

/// The grains' force on one application body (a fixture child of the b2World
/// embedding), in the world's axes.
struct BodyLoad {
    int32_t id = kFirstBodyContact;  ///< the contacts' j (is_body_contact) [-]
    double fx = 0.0;                 ///< force of the grains on the body along +x [mg]
    double fz = 0.0;                 ///< force of the grains on the body along +z [mg]
    int32_t contacts = 0;            ///< touching contacts with this body [-]
};

struct WallLoads {
    WallLoad floor, left, right;
    /// One entry per body id that has a contact, ordered by id from
    /// kFirstBodyContact down (the field's fixture 0, 1, ...). Empty for the box.
    std::vector<BodyLoad> bodies;
    /// Vertical force of the walls and bodies on the grains [mg]: N m |g| for a
    /// pile at rest.
    double support_z() const;
    /// Horizontal force of the walls and bodies on the grains [mg]: 0 for a pile
    /// at rest (g_x = 0).
    double support_x() const;
    /// The load of body `id`, or a zero load with that id if it has no contact.
    BodyLoad body(int32_t id) const;
};

/// Sums the wall and body contacts of `config`. Throws InvalidParameter for a
/// contact whose j is negative but neither kFloor, kLeftWall, kRightWall nor a
/// body id (<= kFirstBodyContact).
WallLoads measure_wall_loads(const Configuration& config);

}  // namespace arches
