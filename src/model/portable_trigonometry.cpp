// sin and cos from + - * alone (arches/portable_trigonometry.h).
//
// x = k pi/2 + r, |r| <= pi/4, with k the nearest integer to x 2/pi; then the
// Taylor series of sin r and cos r, which at |r| <= pi/4 are within 1e-19 of
// their sums after the r^17 and r^18 terms; then the quadrant k mod 4 picks the
// signs and swaps the two. The order of every operation is fixed by the source,
// since the project compiles with -ffp-contract=off and without -ffast-math.
#include "arches/portable_trigonometry.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace arches {
namespace {

// pi/2 = kPio2Hi + kPio2Mid + kPio2Lo (Cody and Waite): the first two have 33
// significant bits, so k kPio2Hi and k kPio2Mid are exact for |k| < 2^20, and the
// third is the rest rounded to a double. Their sum is pi/2 to 1e-37.
constexpr double kPio2Hi = 0x1.921fb544p+0;
constexpr double kPio2Mid = 0x1.0b4611a6p-34;
constexpr double kPio2Lo = 0x1.3198a2e037073p-69;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;

// sin(r + r_lo) for |r| <= pi/4 and |r_lo| <= ulp(r): r - r^3/3! + ... - r^19/19!, in
// Horner form in r^2, plus r_lo cos r to first order (r_lo is the part of the reduced
// argument a double r cannot hold; leaving it out costs up to half an ulp).
double sin_kernel(double r, double r_lo) {
    const double z = r * r;
    const double p =
        -1.0 / 6.0 +
        z * (1.0 / 120.0 +
             z * (-1.0 / 5040.0 +
                  z * (1.0 / 362880.0 +
                       z * (-1.0 / 39916800.0 +
                            z * (1.0 / 6227020800.0 +
                                 z * (-1.0 / 1307674368000.0 +
                                      z * (1.0 / 355687428096000.0 + z * (-1.0 / 121645100408832000.0))))))));
    return r + (r * (z * p) + r_lo * (1.0 - 0.5 * z));
}

// The rounding error of z = r r: r r - z exactly (Dekker's product, with Veltkamp's
// split of r into two 26-bit halves; no fused multiply-add needed).
double square_error(double r, double z) {
    const double split = 134217729.0 * r;  // 2^27 + 1
    const double hi = split - (split - r);
    const double lo = r - hi;
    return ((hi * hi - z) + 2.0 * hi * lo) + lo * lo;
}

// cos(r + r_lo) for |r| <= pi/4: 1 - r^2/2! + ... + r^18/18!, minus r_lo sin r to first
// order. The leading 1 - r^2/2 is formed last, so that its rounding is that of one
// subtraction, and r^2/2 enters it with the rounding error of r r put back: near
// |r| = pi/4, where r^2/2 is 0.31, that error alone is a quarter of an ulp of cos r.
double cos_kernel(double r, double r_lo) {
    const double z = r * r;
    const double p =
        1.0 / 24.0 +
        z * (-1.0 / 720.0 +
             z * (1.0 / 40320.0 +
                  z * (-1.0 / 3628800.0 +
                       z * (1.0 / 479001600.0 +
                            z * (-1.0 / 87178291200.0 +
                                 z * (1.0 / 20922789888000.0 + z * (-1.0 / 6402373705728000.0)))))));
    const double half_z = 0.5 * z;
    return 1.0 - (half_z - ((z * (z * p) - r * r_lo) - 0.5 * square_error(r, z)));
}

}  // namespace

SinCos portable_sincos(double x) {
    if (!std::isfinite(x)) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan};
    }
    // Nearest integer to x 2/pi (floor is exact, so no rounding mode or libm enters).
    const double k = std::floor(x * kTwoOverPi + 0.5);
    // r + r_lo = x - k pi/2: a is exact (k kPio2Hi is, and x is within a factor 2 of it
    // or the difference is exact anyway), r + r_lo = a - k kPio2Mid exactly (Knuth's
    // two-sum with |a| >= |b|), and the third part goes into the tail.
    // The tail, k kPio2Lo included, can reach 10 ulp of r at |x| ~ 1e6; summed into r
    // once more (two-sum again), it is within half an ulp of r, where the kernels'
    // first-order corrections for it are exact enough.
    const double a = x - k * kPio2Hi;
    const double b = k * kPio2Mid;
    const double r0 = a - b;
    const double tail = ((a - r0) - b) - k * kPio2Lo;
    const double r = r0 + tail;
    const double r_lo = (r0 - r) + tail;
    const double s = sin_kernel(r, r_lo), c = cos_kernel(r, r_lo);
    const double q = k - 4.0 * std::floor(k * 0.25);  // k mod 4, exact
    if (q == 0.0) return {s, c};
    if (q == 1.0) return {c, -s};
    if (q == 2.0) return {-s, -c};
    return {-c, s};
}

}  // namespace arches
