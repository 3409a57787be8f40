// Prescribed motion of the box (floor and both side walls move together).
//
// A tap is a half-sine pulse z(t) = A sin(w (t - t0)) for t0 <= t <= t0 + pi/w,
// and z = 0 otherwise. The paper's frequency nu = pi/2 gives w = 2 pi nu = pi^2
// and a pulse of 1/pi = 0.318 time units; Gamma = A w^2 / g.
#pragma once

#include <cmath>
#include <cstdint>

#include "arches/portable_trigonometry.h"

namespace arches {

/// How the pulse's sin and cos are evaluated (scenario /protocol/trigonometry).
enum class BoxTrigonometry : uint8_t {
    /// std::sin and std::cos: the published studies' bits, which depend on the CPU
    /// through glibc's choice of variant (arches/physics_fingerprint.h).
    libm = 0,
    /// portable_sincos: the same bits on every machine (arches/portable_trigonometry.h).
    portable = 1,
};

struct BoxKinematics {
    double z;   ///< box displacement [d]
    double vz;  ///< box velocity [sqrt(gd)]
};

struct BoxPulse {
    double amplitude = 0.0;              ///< A [d]; 0 = box at rest
    double angular_frequency = M_PI * M_PI; ///< w = 2 pi nu [sqrt(g/d)]
    double start_time = 0.0;             ///< t0 [sqrt(d/g)]
    BoxTrigonometry trigonometry = BoxTrigonometry::libm;  ///< how sin and cos are evaluated

    /// Pulse of intensity Gamma = A w^2 / g starting at t0.
    static BoxPulse tap(double gamma, double start_time, double nu = M_PI / 2.0, double g = 1.0,
                        BoxTrigonometry trigonometry = BoxTrigonometry::libm) {
        BoxPulse p;
        p.angular_frequency = 2.0 * M_PI * nu;
        p.amplitude = gamma * g / (p.angular_frequency * p.angular_frequency);
        p.start_time = start_time;
        p.trigonometry = trigonometry;
        return p;
    }
    double duration() const { return M_PI / angular_frequency; }
    double end_time() const { return start_time + duration(); }

    /// Position and exact velocity at time t (velocity is one-sided: A w at t0+,
    /// -A w at the end, 0 outside the pulse).
    BoxKinematics at(double t) const {
        if (amplitude == 0.0 || t < start_time || t > end_time()) return {0.0, 0.0};
        const double ph = angular_frequency * (t - start_time);
        if (trigonometry == BoxTrigonometry::portable) {
            const SinCos sc = portable_sincos(ph);
            return {amplitude * sc.sin, amplitude * angular_frequency * sc.cos};
        }
        return {amplitude * std::sin(ph), amplitude * angular_frequency * std::cos(ph)};
    }
};

}  // namespace arches
