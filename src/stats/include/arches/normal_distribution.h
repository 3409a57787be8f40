// The standard normal distribution: its CDF, its inverse (the quantile
// function) and a deviate drawn from the project's Rng. Dimensionless.
//
//   normal_cdf(x)      = Phi(x) = erfc(-x / sqrt 2) / 2
//   normal_quantile(p) = Phi^{-1}(p), 0 <= p <= 1
//
// The quantile is P. J. Acklam's rational approximation ("An algorithm for
// computing the inverse normal cumulative distribution function", 2003; a
// central rational function for 0.02425 <= p <= 0.97575 and a tail one in
// q = sqrt(-2 ln p) outside, relative error < 1.15e-9), refined by one step of
// Halley's method on Phi(x) - p (cubic convergence, so the result is accurate to
// a few ulp wherever erfc is; see e.g. W. H. Press et al., Numerical Recipes,
// 3rd ed., sec. 9.4). It is computed on the lower half, q = min(p, 1 - p) (1 - p
// is exact there), and reflected, so Phi^{-1}(1 - p) = -Phi^{-1}(p) exactly and
// the upper tail loses no digits. The refinement is skipped below p ~ 1e-308,
// where exp(x^2 / 2) overflows (the approximation alone is then used).
//
// The deviate is Box-Muller on Rng::uniform (G. E. P. Box and M. E. Muller,
// Ann. Math. Statist. 29, 610, 1958): two uniforms per draw, the sine branch
// discarded, so one draw is a fixed function of two Rng outputs (deterministic
// on every platform with the same libm).
#pragma once

#include "arches/rng.h"

namespace arches {

/// Phi(x), the standard normal CDF.
double normal_cdf(double x);

/// Phi^{-1}(p); -inf at p = 0, +inf at p = 1. Throws InvalidParameter for p
/// outside [0, 1] or NaN.
double normal_quantile(double p);

/// One N(0, 1) deviate from `rng` (Box-Muller, two uniforms).
double standard_normal_deviate(Rng& rng);

}  // namespace arches
