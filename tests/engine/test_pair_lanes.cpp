// The two-lane contact (src/engine/pair_lanes.h) against the force loop's scalar
// arithmetic for one pair (force_loop.h's touching_pair: contact_kinematics.h's
// ByReciprocal frame, overlap d - r, rolling R (w_i + w_j), evaluate_contact),
// bit for bit, for every family of the law and for inputs that take each branch
// of the scalar law: sliding or not, tension, zeta = 0, F_s of either sign.
// The pinned hashes hold the default families along real trajectories; this
// holds the others, which no pinned run uses.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

#include "arches/contact_kinematics.h"
#include "arches/contact_law.h"
#include "pair_lanes.h"

using namespace arches;
using namespace arches::detail;

#if ARCHES_PAIR_LANES
namespace {

uint64_t bits(double x) {
    uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

// One pair's scalar results, as touching_pair computes them.
struct Scalar {
    bool touching, bad_overlap, sliding;
    double fn, ft, zeta, fx, fz, torque;
};

template <SignSelect kSign>
Scalar scalar_pair(const ContactLawDef& law, double dt, double R, double d, double max_ov, const GrainDyn& i,
                   const GrainDyn& j, double zeta_before) {
    Scalar s{};
    const double dx = j.x - i.x, dz = j.z - i.z;
    const double r2 = dx * dx + dz * dz;
    s.touching = r2 < d * d;
    const double r = std::sqrt(r2);
    const ContactFrame n = frame_along<Normalise::ByReciprocal>(dx, dz, r);
    const double overlap = pair_overlap(d, r);
    s.bad_overlap = s.touching && !(overlap <= max_ov);
    const double rolling = R * (i.om + j.om);
    const ContactKinematics kin = contact_kinematics(n, overlap, i.vx - j.vx, i.vz - j.vz, rolling);
    const ContactForces f = evaluate_contact<kSign>(law, kin, zeta_before, dt);
    s.sliding = f.sliding;
    s.fn = f.normal;
    s.ft = f.tangential;
    s.zeta = f.zeta;
    s.fx = n.force_x(f.normal, f.tangential);
    s.fz = n.force_z(f.normal, f.tangential);
    s.torque = R * f.tangential;
    return s;
}

// Grain j near grain i (touching or not), velocities and spins of the given scale.
struct PairCase {
    GrainDyn i, j;
    double zeta;
};
PairCase random_case(std::mt19937_64& rng, int kind) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), gap(-0.02, 0.01), angle(0.0, 6.283185307179586);
    PairCase c{};
    c.i.x = 5.0 + u(rng);
    c.i.z = 3.0 + u(rng);
    const double r = 1.0 + gap(rng), a = angle(rng);
    c.j.x = c.i.x + r * std::cos(a);
    c.j.z = c.i.z + r * std::sin(a);
    const double v = kind == 0 ? 1e-3 : (kind == 1 ? 1.0 : 0.0);  // slow, fast (sliding, tension), at rest
    c.i.vx = v * u(rng);
    c.i.vz = v * u(rng);
    c.j.vx = v * u(rng);
    c.j.vz = v * u(rng);
    c.i.om = v * u(rng);
    c.j.om = v * u(rng);
    c.zeta = kind == 2 ? 0.0 : 1e-3 * u(rng);
    return c;
}

template <NormalLaw kNormal, TangentialLaw kTangential>
void expect_lanes_equal_scalar() {
    ContactLawDef law;
    law.normal = kNormal;
    law.tangential = kTangential;
    const double dt = 1e-4, R = 0.5, d = 1.0, max_ov = 0.015;
    const PairLaneConstants c(law, dt, R, d, max_ov);
    std::mt19937_64 rng(12345);
    int touching = 0, sliding = 0, tension = 0, bad = 0;
    for (int n = 0; n < 6000; ++n) {
        const PairCase a = random_case(rng, n % 3), b = random_case(rng, (n / 3) % 3);
        const PairLaneResult lanes = pair_lanes<kNormal, kTangential>(c, a.i, a.j, b.i, b.j, a.zeta, b.zeta);
        for (int lane = 0; lane < 2; ++lane) {
            const PairCase& p = lane == 0 ? a : b;
            const Scalar m = scalar_pair<SignSelect::Mask>(law, dt, R, d, max_ov, p.i, p.j, p.zeta);
            const Scalar br = scalar_pair<SignSelect::Branch>(law, dt, R, d, max_ov, p.i, p.j, p.zeta);
            const int bit = 1 << lane;
            ASSERT_EQ(m.touching, (lanes.touching & bit) != 0) << n << " lane " << lane;
            if (!m.touching) continue;
            ++touching;
            sliding += m.sliding;
            tension += m.fn < 0.0;
            bad += m.bad_overlap;
            ASSERT_EQ(m.bad_overlap, (lanes.bad_overlap & bit) != 0) << n << " lane " << lane;
            ASSERT_EQ(m.sliding, (lanes.sliding & bit) != 0) << n << " lane " << lane;
            const __m128d F = lane == 0 ? lanes.force_a : lanes.force_b;
            for (const Scalar& s : {m, br}) {
                ASSERT_EQ(bits(s.fn), bits(lane_value(lanes.fn, lane))) << n << " lane " << lane;
                ASSERT_EQ(bits(s.ft), bits(lane_value(lanes.ft, lane))) << n << " lane " << lane;
                ASSERT_EQ(bits(s.zeta), bits(lane_value(lanes.zeta, lane))) << n << " lane " << lane;
                ASSERT_EQ(bits(s.fx), bits(lane_value(F, 0))) << n << " lane " << lane;
                ASSERT_EQ(bits(s.fz), bits(lane_value(F, 1))) << n << " lane " << lane;
                ASSERT_EQ(bits(s.torque), bits(lane_value(lanes.torque, lane))) << n << " lane " << lane;
            }
        }
    }
    // Every branch of the scalar law was taken.
    EXPECT_GT(touching, 2000);
    EXPECT_GT(sliding, 100);
    EXPECT_GT(touching - sliding, 100);
    EXPECT_GT(bad, 10);
    if (kNormal == NormalLaw::LinearDashpot) {
        EXPECT_GT(tension, 100);
    }
}

}  // namespace

TEST(PairLanes, EqualTheScalarPairBitForBitInEveryFamily) {
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::PaperLiteral>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::UntruncatedSignFs>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::TruncatedSpring>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::TruncatedSpringDashpot>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::PaperLiteral>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::UntruncatedSignFs>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::TruncatedSpring>();
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::TruncatedSpringDashpot>();
}
#endif
