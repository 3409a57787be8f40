// Loads on the box walls (see arches/wall_loads.h).
#include "arches/wall_loads.h"

#include <string>

#include "arches/errors.h"
#include "arches/stress.h"

namespace arches {

WallLoads measure_wall_loads(const Configuration& config) {
    WallLoads w;
    for (size_t k = 0; k < config.contacts.size(); ++k) {
        const ContactState& c = config.contacts[k];
        if (!is_wall(c.j)) continue;
        double fx, fz;
        force_on_i(c, fx, fz);  // force on the grain; the wall gets (-fx, -fz)
        // The stored normal is the wall's outward direction, so the normal load is
        // the wall force along it; the shear is the wall force along the wall.
        const double normal = -(fx * c.nx + fz * c.nz);
        switch (c.j) {
            case kFloor:
                w.floor.normal += normal;
                w.floor.shear += -fx;
                ++w.floor.contacts;
                break;
            case kLeftWall:
                w.left.normal += normal;
                w.left.shear += -fz;
                ++w.left.contacts;
                break;
            case kRightWall:
                w.right.normal += normal;
                w.right.shear += -fz;
                ++w.right.contacts;
                break;
            default:
                throw InvalidParameter("configuration.contacts[" + std::to_string(k) + "].j", std::to_string(c.j),
                                       "a grain index >= 0 or a wall id kFloor, kLeftWall, kRightWall (-1, -2, -3)");
        }
    }
    return w;
}

}  // namespace arches
