// sin and cos whose bits are the same on every machine: the box's half-sine motion
// under /protocol/trigonometry = "portable" (arches/box_motion.h).
//
// Why: glibc picks its sin and cos by the CPU (a variant built with FMA where the
// CPU has FMA and AVX2), and the two variants round 176 of the 127 360 phases of 40
// taps differently (arches/physics_fingerprint.h), so a tapped pile's chain depends
// on the machine from its first tap on. These functions use only IEEE-754 double
// addition, subtraction and multiplication, in a fixed order, compiled with
// -ffp-contract=off like the engine (no fused multiply-add), so they round the same
// everywhere: a chain begun on one x86-64 machine resumes on any other.
//
// Accuracy, measured against 60-digit values at 15 000 phases in [0, pi] and 15 000
// arguments |x| <= 8.2e5: within 0.78 ulp (glibc's: 0.51), with no argument off by
// more than 1 ulp (tests/model/test_portable_trigonometry.cpp checks them against
// glibc). Up to |x| = 2^19 pi/2 (8.2e5) the reduction by pi/2 is exact to 1e-30;
// larger arguments keep the same bits on every machine but lose accuracy. The box's
// phase is in [0, pi]. Cost: one call a step while the box moves, 142 instructions
// (glibc's sincos: 122; callgrind, docs/model.md section 5).
#pragma once

namespace arches {

struct SinCos {
    double sin = 0.0;
    double cos = 1.0;
};

/// sin x and cos x [x in rad] from + - * alone (see above). NaN or infinite x gives NaN.
SinCos portable_sincos(double x);

}  // namespace arches
