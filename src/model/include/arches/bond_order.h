// Bond-orientational order psi6 of the grains of a configuration: how close the
// neighbourhood of each grain is to a hexagonal crystal, per grain and summarised
// over a set of grains (e.g. the packing-fraction slab, arches/packing_fraction.h).
//
// Definitions (lengths in d, angles in rad, counter-clockwise from +x):
//   neighbours of grain i: the other grains j whose centres lie at a distance
//       |r_j - r_i| < neighbour_cutoff (strictly), or, with per-grain diameters,
//       < neighbour_cutoff (d_i + d_j) / 2: the cutoff counts in units of the
//       pair's contact distance. Walls are never neighbours.
//   psi6_i = (1 / max(n_i, 6)) * sum_j exp(6 i theta_ij)                [-]
//       n_i the number of neighbours, theta_ij the angle of r_j - r_i from the
//       x axis. psi6_i = 0 for a grain without neighbours.
//   The normalisation by max(n_i, 6), not n_i, keeps |psi6_i| <= 1 and stops a
//   grain with one or two neighbours from counting as ordered (with 1/n_i a lone
//   pair would give |psi6| = 1). Consequences: only a grain with six neighbours at
//   multiples of 60 degrees reaches 1; a grain of a perfect crystal that touches a
//   wall (walls are not neighbours) has at most 4 neighbours, so |psi6| <= 4/6, and
//   a grain in a corner 2/6 to 3/6; a grain with n < 6 aligned bonds gets n/6.
//   |psi6_i| does not change when the configuration is rotated; its phase
//   arg(psi6_i) turns by 6 times the rotation angle (the crystal's orientation).
//
// The default cutoff, 1.2 d, lies between the first peak of g(r) at d (touching
// grains) and sqrt(3) d, the second-neighbour distance of a hexagonal crystal.
//
// Summary over a set of grains (NaN when the set is empty):
//   mean_modulus         <|psi6_i|>
//   crystalline_fraction fraction of the grains with |psi6_i| > crystalline_threshold
//   global_order         |<psi6_i>|, the modulus of the mean complex value (1 only for
//                        one crystal orientation; grains of differently oriented
//                        crystallites cancel)
//   mean_neighbours      <n_i>
// Grains with no neighbours count, with psi6 = 0.
//
// Cost: O(N) with a cell grid (cells of at least the cutoff); the neighbours of
// each grain are summed in increasing index order, so the result is bit for bit
// independent of the grid and equal to that of an all-pairs search in that order.
// Pure: a function of the configuration, no state.
#pragma once

#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

#include "arches/configuration.h"

namespace arches {

struct BondOrderDef {
    /// Centre distance below which two grains are neighbours [d]; > 0. Between the
    /// contact distance d and the hexagonal second-neighbour distance sqrt(3) d.
    double neighbour_cutoff = 1.2;
    /// |psi6_i| above which grain i counts as crystalline [-]; 0 <= t < 1.
    double crystalline_threshold = 0.7;
};
/// Throws InvalidParameter naming the first bad field.
void validate(const BondOrderDef& def);

struct GrainBondOrder {
    std::complex<double> psi6{0.0, 0.0};  ///< psi6_i [-], |psi6_i| <= 1
    int32_t neighbours = 0;               ///< n_i [-]
    int32_t unlike_neighbours = 0;        ///< of the other species (large_species); 0 if monodisperse [-]
    double modulus() const { return std::abs(psi6); }  ///< |psi6_i| [-]
    double phase() const { return std::arg(psi6); }    ///< arg psi6_i in (-pi, pi] [rad]
};

struct BondOrderSummary {
    int32_t grains = 0;  ///< grains summarised
    double mean_modulus = std::numeric_limits<double>::quiet_NaN();          ///< <|psi6_i|> [-]
    double crystalline_fraction = std::numeric_limits<double>::quiet_NaN();  ///< [-]
    double global_order = std::numeric_limits<double>::quiet_NaN();          ///< |<psi6_i>| [-]
    double mean_neighbours = std::numeric_limits<double>::quiet_NaN();       ///< <n_i> [-]
};

/// psi6 of every grain of `config`, indexed like config.grains. Validates `def`;
/// throws InvalidParameter if a grain's position is not finite.
std::vector<GrainBondOrder> grain_bond_order(const Configuration& config, const BondOrderDef& def = {});

/// Summary over the grains listed in `grains` (indices into `per_grain`; a grain
/// listed twice counts twice). Validates `def`; throws InvalidParameter for an
/// index out of range.
BondOrderSummary summarize_bond_order(const std::vector<GrainBondOrder>& per_grain,
                                      const std::vector<int32_t>& grains, const BondOrderDef& def = {});

/// Species of a polydisperse configuration: 1 for a grain larger than the mean
/// diameter, 0 otherwise (the two species of a bidisperse mix); empty if monodisperse.
std::vector<uint8_t> large_species(const Configuration& config);

/// How the species mix among neighbours (the bonds of grain_bond_order):
///   unlike_fraction         bonds joining a large and a small grain / all bonds [-]
///   random_unlike_fraction  its value for a random mix, 2 x (1 - x), x the large fraction [-]
///   mixing_index            unlike / random: 1 random, < 1 demixed (like with like), > 1 alternating
/// All NaN for a monodisperse configuration.
struct NeighbourMixing {
    double large_fraction = std::numeric_limits<double>::quiet_NaN();
    double unlike_fraction = std::numeric_limits<double>::quiet_NaN();
    double random_unlike_fraction = std::numeric_limits<double>::quiet_NaN();
    double mixing_index = std::numeric_limits<double>::quiet_NaN();
};
NeighbourMixing neighbour_mixing(const Configuration& config, const BondOrderDef& def = {});
/// The same from grain_bond_order's result and large_species of that configuration
/// (no second neighbour search).
NeighbourMixing neighbour_mixing(const std::vector<GrainBondOrder>& per_grain, const std::vector<uint8_t>& large);

/// Summary over the grains whose centres have z in [z_lo, z_hi] (absolute heights,
/// edges included; default: every grain). Neighbours are searched in the whole
/// configuration, so a grain near the band's edge keeps its neighbours outside it.
/// For the paper's slab: measure_packing_fraction(config) gives slab_bottom/slab_top.
BondOrderSummary measure_bond_order(const Configuration& config, const BondOrderDef& def = {},
                                    double z_lo = -1.0e300, double z_hi = 1.0e300);

}  // namespace arches
