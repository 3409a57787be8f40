// Grain-size distributions of a pile, and the draw of N diameters from one.
//
// Monodisperse tapped disks crystallize (docs/reproduction.md, the pilot), so
// studies of arches without crystallization mix sizes; 50:50 at diameter
// ratio 1.4 is the standard 2D glass former. The kinds:
//   monodisperse          every grain d;
//   bidisperse            a number fraction `fraction` of large grains, `ratio`
//                         times the diameter of the small ones;
//   uniform               diameters uniform in [min, max];
//   lognormal             ln(diameter) normal with standard deviation `sigma`,
//                         truncated at `cut` standard deviations on each side of
//                         the median (so no grain is smaller than exp(-cut sigma)
//                         of it: the smallest grain sets the time step).
// Every draw is scaled so that the sample's mean diameter is exactly the
// requested d: the unit of length stays the mean diameter, as in the paper.
// Draws are a fixed function of the Rng stream (uniforms, and for the
// lognormal the normal quantile of a uniform: no rejection loop), so the same
// seed gives the same diameters on every platform with the same libm.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arches/rng.h"

namespace arches {

enum class SizeDistributionKind { Monodisperse, Bidisperse, Uniform, Lognormal };

/// The kind's name ("monodisperse", "bidisperse", "uniform", "lognormal").
const char* size_distribution_name(SizeDistributionKind kind);

struct SizeDistributionDef {
    SizeDistributionKind kind = SizeDistributionKind::Monodisperse;
    double ratio = 1.4;     ///< bidisperse: large / small diameter [-], > 1
    double fraction = 0.5;  ///< bidisperse: number fraction of large grains [-], in [0, 1]
    double min = 0.8;       ///< uniform: smallest diameter before the mean is scaled to d [d], > 0
    double max = 1.2;       ///< uniform: largest [d], >= min
    double sigma = 0.1;     ///< lognormal: standard deviation of ln(diameter) [-], >= 0
    double cut = 3.0;       ///< lognormal: truncation, in sigma on each side of the median [-], > 0
};
/// Throws InvalidParameter naming the field (e.g. "size_distribution.ratio"), its value and the range.
void validate(const SizeDistributionDef& def);

/// `count` diameters [d] drawn from `def` with `rng`, scaled so their mean is `mean_diameter`.
std::vector<double> draw_diameters(const SizeDistributionDef& def, int32_t count, double mean_diameter, Rng& rng);

/// One diameter relative to the distribution's mean [-] (its expectation is 1),
/// from one uniform u in [0, 1): the draw of draw_diameters, scaled by the
/// distribution's own mean instead of the sample's. For a stream of grains whose
/// number is not known in advance (an emitter): their mean tends to d, and no
/// grain depends on the ones after it.
double relative_diameter(const SizeDistributionDef& def, double u);

/// The coefficient of variation (sd / mean) of the distribution before scaling [-]:
/// what the sample's sd / mean tends to for many grains.
double size_distribution_cv(const SizeDistributionDef& def);

/// The smallest diameter a draw can give, relative to the distribution's mean [-]
/// (for the time-step check: the smallest grain has the shortest contact).
double smallest_relative_diameter(const SizeDistributionDef& def);

/// How a grain's mass follows from its diameter.
enum class MassRule {
    Area,     ///< m_i = m (d_i / d)^2: one areal density, that of a grain of diameter d and mass m
    Constant  ///< m_i = m whatever d_i (for comparison)
};
/// The rule's name ("area", "constant").
const char* mass_rule_name(MassRule rule);

/// The masses [m] of grains of `diameters` [d] under `rule`, for a pile whose
/// grain of diameter `mean_diameter` [d] has mass `mass` [m]. Under Area a grain
/// of diameter exactly mean_diameter gets exactly `mass`.
std::vector<double> grain_masses(const std::vector<double>& diameters, double mean_diameter, double mass,
                                 MassRule rule);

}  // namespace arches
