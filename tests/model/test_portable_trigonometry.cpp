// portable_sincos (arches/portable_trigonometry.h): as accurate as the box needs, and
// the same bits wherever it runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "arches/box_motion.h"
#include "arches/portable_trigonometry.h"

using namespace arches;

namespace {

// |a - b| in units of the last place of b.
double ulps(double a, double b) {
    const double u = std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
    return std::fabs(a - b) / u;
}

}  // namespace

// Against glibc's sin and cos. Measured against 60-digit values at 15 000 phases in
// [0, pi] and 15 000 arguments |x| <= 8.2e5, ours are within 0.78 ulp and glibc's within
// 0.51, so the two may differ by 1.29 ulp; 1.5 is asserted over 10^5 phases of the
// box's range and 10^4 large arguments, whose maxima may exceed those of the smaller
// sample. The old kernels (no tail of the reduced argument, r^2 rounded) reached 2 ulp.
TEST(PortableTrigonometry, AgreesWithTheMathsLibraryToItsAccuracy) {
    std::mt19937_64 rng(20261218);
    std::uniform_real_distribution<double> phase(0.0, M_PI), wide(-8.2e5, 8.2e5);
    double worst_phase = 0.0, worst_wide = 0.0;
    for (int i = 0; i < 110000; ++i) {
        const bool in_pulse = i < 100000;
        const double x = in_pulse ? phase(rng) : wide(rng);
        const SinCos sc = portable_sincos(x);
        const double e = std::max(ulps(sc.sin, std::sin(x)), ulps(sc.cos, std::cos(x)));
        (in_pulse ? worst_phase : worst_wide) = std::max(in_pulse ? worst_phase : worst_wide, e);
    }
    EXPECT_LE(worst_phase, 1.5);
    EXPECT_LE(worst_wide, 1.5);
}

// The ends and the middle of a pulse, where the box starts, turns and stops: sin 0 and
// cos 0 are exact; sin(pi) and cos(pi/2) of the nearest doubles are 1.2246e-16 and
// 6.1232e-17 (the distance of the double from the true pi or pi/2), which a reduction
// by a 53-bit pi/2 would get wrong in every digit. Not finite: NaN.
TEST(PortableTrigonometry, TheEndsOfAPulseAreExact) {
    EXPECT_EQ(portable_sincos(0.0).sin, 0.0);
    EXPECT_EQ(portable_sincos(0.0).cos, 1.0);
    EXPECT_LE(ulps(portable_sincos(M_PI).sin, 1.2246467991473532e-16), 1.0);
    EXPECT_EQ(portable_sincos(M_PI).cos, -1.0);
    EXPECT_LE(ulps(portable_sincos(M_PI / 2.0).cos, 6.123233995736766e-17), 1.0);
    EXPECT_EQ(portable_sincos(M_PI / 2.0).sin, 1.0);
    EXPECT_TRUE(std::isnan(portable_sincos(std::numeric_limits<double>::infinity()).sin));
    EXPECT_TRUE(std::isnan(portable_sincos(std::numeric_limits<double>::quiet_NaN()).cos));
}

// The bits of 10^4 phases of a tap, mixed into one number (FNV-1a): the same on
// every machine, whatever its CPU or maths library (the point of the functions), so
// the value is pinned. A change of the constants, the series or the order of the
// operations changes it, and with it every portable run's taps.
TEST(PortableTrigonometry, ItsBitsArePinned) {
    uint64_t h = 1469598103934665603ull;
    const BoxPulse pulse = BoxPulse::tap(4.93, 0.25, M_PI / 2.0, 1.0, BoxTrigonometry::portable);
    for (int n = 0; n < 10000; ++n) {
        const BoxKinematics b = pulse.at(pulse.start_time + pulse.duration() * n / 10000.0);
        for (const double v : {b.z, b.vz}) {
            uint64_t w = 0;
            std::memcpy(&w, &v, sizeof w);
            for (int k = 0; k < 8; ++k) {
                h ^= (w >> (8 * k)) & 0xffu;
                h *= 1099511628211ull;
            }
        }
    }
    EXPECT_EQ(h, 0xfe2d63a7d34a9e62ull) << std::hex << h;
}
