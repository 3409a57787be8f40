// The records the engine's force loop streams, one grain and one candidate pair
// each, shared by the engine's grain store and candidate list and by the hosts of
// its grain kernel (arches/grain_kernel.h: box2d::GrainField reads and writes its
// grains and pairs through them). Units are the host's: reduced (d, m, sqrt(d/g))
// in the engine, SI in a world of metres.
#pragma once

#include <cstdint>

namespace arches::detail {

// Everything the force loop reads or writes for one grain, in one cache line: a
// candidate pair touches two lines instead of sixteen scattered ones.
struct alignas(64) GrainDyn {
    double x, z;    // [d]
    double vx, vz;  // [sqrt(gd)]
    double om;      // [sqrt(g/d)]
    double fx, fz;  // [mg], last force evaluation
    double tq;      // [mgd]
};

// A grain's size and inertia. A monodisperse pile gives every grain the same
// shape, the pile's (shape_of(PileDef::grain_diameter, PileDef::grain_mass)),
// whose radius R = d/2 is exact, so R_i + R_j == d bit for bit.
struct GrainShape {
    double radius;       // R [d]
    double mass;         // m [m]
    double inv_mass;     // 1/m [1/m]
    double inv_inertia;  // 1/I = 1/(m d^2/8) [1/(m d^2)]
};
inline GrainShape shape_of(double diameter, double mass) {
    return {0.5 * diameter, mass, 1.0 / mass, 1.0 / (mass * diameter * diameter / 8.0)};
}
inline bool operator==(const GrainShape& a, const GrainShape& b) {
    return a.radius == b.radius && a.mass == b.mass && a.inv_mass == b.inv_mass && a.inv_inertia == b.inv_inertia;
}

// A candidate pair as the force loop streams it (24 bytes): only what feeds the
// dynamics back (the spring) and the flags. Its formation data and the forces of
// the last evaluation, which nothing in the step reads, sit in a parallel array:
// the forces are stored only by the last step of a Pile::step() call, the one a
// snapshot can see, so most steps stream 24 bytes a pair instead of 40.
struct Pair {
    int32_t i, j;
    double zeta;  // tangential spring [d]
    uint8_t touching;
    uint8_t sliding;
};
struct PairFormation {
    int64_t formed_step = 0;  // valid while touching
    uint64_t formed_order = 0;
    double fn = 0.0, ft = 0.0;  // forces of the last stored evaluation [mg]
};

}  // namespace arches::detail
