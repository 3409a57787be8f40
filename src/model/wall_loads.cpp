// Loads on the box walls (see arches/wall_loads.h).
#include "arches/wall_loads.h"

#include <algorithm>
#include <string>

#include "arches/errors.h"
#include "arches/stress.h"

namespace arches {

double WallLoads::support_z() const {
    double z = floor.normal - left.shear - right.shear;
    for (const BodyLoad& b : bodies) z -= b.fz;
    return z;
}

double WallLoads::support_x() const {
    double x = left.normal - right.normal - floor.shear;
    for (const BodyLoad& b : bodies) x -= b.fx;
    return x;
}

BodyLoad WallLoads::body(int32_t id) const {
    for (const BodyLoad& b : bodies)
        if (b.id == id) return b;
    BodyLoad none;
    none.id = id;
    return none;
}

namespace {

/// The entry of body `id` in `bodies` (ordered by id descending), inserted if new.
BodyLoad& body_entry(std::vector<BodyLoad>& bodies, int32_t id) {
    auto it = std::lower_bound(bodies.begin(), bodies.end(), id,
                               [](const BodyLoad& b, int32_t v) { return b.id > v; });
    if (it == bodies.end() || it->id != id) {
        BodyLoad fresh;
        fresh.id = id;
        it = bodies.insert(it, fresh);
    }
    return *it;
}

}  // namespace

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
                if (is_body_contact(c.j)) {
                    BodyLoad& b = body_entry(w.bodies, c.j);
                    b.fx += -fx;
                    b.fz += -fz;
                    ++b.contacts;
                    break;
                }
                throw InvalidParameter("configuration.contacts[" + std::to_string(k) + "].j", std::to_string(c.j),
                                       "a grain index >= 0, a wall id kFloor, kLeftWall, kRightWall (-1, -2, -3) or a body id (<= kFirstBodyContact = -16)");
        }
    }
    return w;
}

}  // namespace arches
