// The standard normal CDF, quantile and deviate (see arches/normal_distribution.h).
#include "arches/normal_distribution.h"

#include <cmath>
#include <limits>

#include "arches/errors.h"

namespace arches {
namespace {

// Acklam's coefficients: central region numerator a / denominator b (in r = (p - 1/2)^2),
// tail numerator c / denominator d (in q = sqrt(-2 ln p)).
constexpr double kA[6] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr double kB[5] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01,  -1.328068155288572e+01};
constexpr double kC[6] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr double kD[4] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
constexpr double kTailBreak = 0.02425;

// Acklam's approximation for 0 < p <= 1/2 (x <= 0).
double acklam_lower(double p) {
    if (p < kTailBreak) {
        const double q = std::sqrt(-2.0 * std::log(p));
        return (((((kC[0] * q + kC[1]) * q + kC[2]) * q + kC[3]) * q + kC[4]) * q + kC[5]) /
               ((((kD[0] * q + kD[1]) * q + kD[2]) * q + kD[3]) * q + 1.0);
    }
    const double q = p - 0.5;
    const double r = q * q;
    return (((((kA[0] * r + kA[1]) * r + kA[2]) * r + kA[3]) * r + kA[4]) * r + kA[5]) * q /
           (((((kB[0] * r + kB[1]) * r + kB[2]) * r + kB[3]) * r + kB[4]) * r + 1.0);
}

}  // namespace

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normal_quantile(double p) {
    if (!(p >= 0.0 && p <= 1.0)) throw InvalidParameter("normal_quantile p", format_value(p), "0 <= p <= 1");
    if (p == 0.0) return -std::numeric_limits<double>::infinity();
    if (p == 1.0) return std::numeric_limits<double>::infinity();
    const bool upper = p > 0.5;
    const double q = upper ? 1.0 - p : p;  // exact for p in [1/2, 1] (Sterbenz)
    double x = acklam_lower(q);
    // One Halley step on f(x) = Phi(x) - q: with u = f / Phi'(x),
    // x <- x - u / (1 + x u / 2). Phi(x) for x <= 0 is erfc of a non-negative
    // argument, accurate to a few ulp relative even deep in the tail.
    const double e = normal_cdf(x) - q;
    const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
    if (std::isfinite(u)) x -= u / (1.0 + 0.5 * x * u);
    return upper ? -x : x;
}

double standard_normal_deviate(Rng& rng) {
    double u1 = rng.uniform();
    while (u1 <= 0.0) u1 = rng.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * rng.uniform());
}

}  // namespace arches
