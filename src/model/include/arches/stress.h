// Per-grain stress tensor, Eq. (3) of the paper (Latzel et al.):
//
//     sigma_i^{ab} = -1/(pi R_i^2) sum_j f_ij^a b_ij^b        [mg/d]
//
// f_ij: force on i from contact j (grain or wall: wall contacts are included),
// b_ij: branch vector from the centre of i to the contact point. Sign: the
// paper's formula gives a *negative* trace for compressive contacts (f_ij
// points against b_ij); the paper plots positive pressures, so we use the
// compression-positive convention of soil mechanics and put the minus sign in.
// In 2D the area of grain i is pi R_i^2 (its own radius in a polydisperse pile)
// and the stress has units force/length; sum_i pi R_i^2 sigma_i over a pile is
// then -sum over contacts of f (b_i - b_j), whatever the sizes.
//
// Scalars: Tr = sigma_xx + sigma_zz; Dev = sigma_zz - sigma_xx (the paper's
// scalar; the paper's delta/3 is a 3D form, irrelevant for Dev); shear
// sigma_xz = (sigma^{xz} + sigma^{zx}) / 2 (the two agree for a grain in
// torque balance).
#pragma once

#include <vector>

#include "arches/configuration.h"

namespace arches {

struct StressTensor {
    double xx = 0.0, xz = 0.0, zx = 0.0, zz = 0.0;  ///< [mg/d]; xz = f_x b_z term
    double trace() const { return xx + zz; }
    double deviator() const { return zz - xx; }
    double shear() const { return 0.5 * (xz + zx); }
};

/// Branch vectors of a contact: from the centre of i (resp. j) to the contact point [d],
/// for grains of diameters diameter_i and diameter_j [d].
void branch_vectors(const ContactState& c, double diameter_i, double diameter_j, double& bix, double& biz,
                    double& bjx, double& bjz);

/// Force on grain i of a contact [mg]: -F_n n + F_t t, t = (-n_z, n_x).
void force_on_i(const ContactState& c, double& fx, double& fz);

/// Stress of every grain of `config` (compression positive) [mg/d].
std::vector<StressTensor> grain_stresses(const Configuration& config);

}  // namespace arches
