// Fabric tensor of the contact normals, F = <n n> (average of n (x) n over
// contacts; Tr F = 1), and two scalars of it:
//   deviator fraction (lambda_max - lambda_min) / (lambda_max + lambda_min)
//         = sqrt((F_zz - F_xx)^2 + 4 F_xz^2) / (F_xx + F_zz)          [-]
//     rotation invariant, >= 0 (0 for an isotropic contact network; the paper
//     reports < 5%);
//   vertical excess (F_zz - F_xx) / Tr F                              [-]
//     signed: > 0 when the normals lean to the vertical, the fabric analogue of
//     Dev sigma = sigma_zz - sigma_xx.
// With n = (cos a, sin a), F_zz - F_xx = -<cos 2a> and 2 F_xz = <sin 2a>, so the
// deviator fraction is |<exp(2 i a)>| and the vertical excess -<cos 2a>.
//
// Contact sets (FabricContacts): by default only the grain-grain contacts, whose
// normals come from the packing. The wall contacts can be added: their normals are
// fixed by the box, (0,-1) for the floor and (-1,0) / (1,0) for the left / right
// wall as the contacts store them, so they pull F towards the box's axes (floor
// contacts add vertical excess, side-wall contacts horizontal).
//
// Sampling noise: the deviator fraction is biased upwards. For N_c independent
// isotropic normals it is the modulus of the mean of N_c random unit phasors
// exp(2 i a), whose mean (a Rayleigh mean) is sqrt(pi / (4 N_c)) for large N_c
// (fabric_noise_floor); the signed vertical excess averages to 0 (its standard
// deviation is 1 / sqrt(2 N_c)). Contacts of a real pile are not independent (the
// contacts of one grain are correlated), so the floor is a reference scale, not
// an exact bias to subtract.
#pragma once

#include <cstdint>

#include "arches/configuration.h"

namespace arches {

struct FabricTensor {
    double xx = 0.0, xz = 0.0, zz = 0.0;  ///< [-]
    /// Contacts averaged over: the grain-grain ones, plus the wall ones if included.
    int32_t contacts = 0;
    int32_t wall_contacts = 0;            ///< wall contacts among `contacts` (0 for FabricContacts::GrainGrain)
    double trace() const { return xx + zz; }
    /// (lambda_max - lambda_min) / Tr F [-]; NaN without contacts.
    double deviator_fraction() const;
    /// (F_zz - F_xx) / Tr F: the signed vertical excess, the fabric analogue of Dev sigma [-]; NaN without contacts.
    double vertical_excess() const;
};

/// Which contacts enter F.
enum class FabricContacts : uint8_t {
    GrainGrain = 0,     ///< grain-grain contacts only (the default everywhere)
    WithWalls = 1,      ///< grain-grain and grain-wall contacts
};

/// Fabric of the grain-grain contacts whose contact point has z in [z_lo, z_hi]
/// (default: all of them).
FabricTensor contact_fabric(const Configuration& config, double z_lo = -1.0e300, double z_hi = 1.0e300);

/// Fabric of the contacts of `set` whose contact point has z in [z_lo, z_hi]
/// (default: all of them). FabricContacts::GrainGrain gives contact_fabric(config, z_lo, z_hi).
FabricTensor contact_fabric(const Configuration& config, FabricContacts set, double z_lo = -1.0e300,
                            double z_hi = 1.0e300);

/// Expected deviator fraction of N_c independent isotropic normals, sqrt(pi / (4 N_c)) [-]:
/// the mean modulus of the average of N_c random unit phasors exp(2 i a) in the
/// large-N_c (Gaussian) limit. The exact mean is larger by a factor
/// 1 + 1/(16 N_c) + O(N_c^-2): 2/pi against 0.627 at N_c = 2, 3.1e-4 relative at
/// N_c = 200 (numerical integration of E|S_N| = int_0^inf (1 - J0(t)^N) / t^2 dt).
/// Throws InvalidParameter unless contacts >= 1.
double fabric_noise_floor(int32_t contacts);

}  // namespace arches
