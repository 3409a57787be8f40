// Fabric tensor of the contact normals (see arches/fabric.h).
#include "arches/fabric.h"

#include <cmath>
#include <limits>
#include <string>

#include "arches/errors.h"

namespace arches {

double FabricTensor::deviator_fraction() const {
    const double tr = trace();
    if (!(tr > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt((zz - xx) * (zz - xx) + 4.0 * xz * xz) / tr;
}

double FabricTensor::vertical_excess() const {
    const double tr = trace();
    return tr > 0.0 ? (zz - xx) / tr : std::numeric_limits<double>::quiet_NaN();
}

FabricTensor contact_fabric(const Configuration& config, double z_lo, double z_hi) {
    return contact_fabric(config, FabricContacts::GrainGrain, z_lo, z_hi);
}

FabricTensor contact_fabric(const Configuration& config, FabricContacts set, double z_lo, double z_hi) {
    const bool with_walls = set == FabricContacts::WithWalls;
    FabricTensor f;
    for (const ContactState& c : config.contacts) {
        const bool wall = is_wall(c.j);
        if ((wall && !with_walls) || c.pz < z_lo || c.pz > z_hi) continue;
        f.xx += c.nx * c.nx;
        f.xz += c.nx * c.nz;
        f.zz += c.nz * c.nz;
        ++f.contacts;
        f.wall_contacts += wall ? 1 : 0;
    }
    if (f.contacts > 0) {
        const double inv = 1.0 / f.contacts;
        f.xx *= inv;
        f.xz *= inv;
        f.zz *= inv;
    }
    return f;
}

double fabric_noise_floor(int32_t contacts) {
    if (contacts < 1) throw InvalidParameter("fabric contacts", std::to_string(contacts), ">= 1");
    return std::sqrt(M_PI / (4.0 * contacts));
}

}  // namespace arches
