// The lane contacts (src/engine/pair_lanes.h: two pairs in SSE2, four in AVX where
// the CPU has it) against the force loop's scalar arithmetic for one pair (force_loop.h's touching_pair: contact_kinematics.h's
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

// One lane's results, out of the vector registers.
struct Lane {
    bool touching, bad_overlap, sliding;
    double fn, ft, zeta, fx, fz, torque;
};

template <class L, NormalLaw kNormal, TangentialLaw kTangential>
void lanes_of(const ContactLawDef& law, double dt, double R, double d, double max_ov, const PairCase* cases,
              Lane* out) {
    const PairLaneConstants<L> c(law, dt, R, d, max_ov);
    const GrainDyn* gi[L::width];
    const GrainDyn* gj[L::width];
    double zeta[L::width];
    for (int k = 0; k < L::width; ++k) {
        gi[k] = &cases[k].i;
        gj[k] = &cases[k].j;
        zeta[k] = cases[k].zeta;
    }
    const PairLaneResult<L> r = pair_lanes<L, kNormal, kTangential>(c, gi, gj, zeta);
    for (int k = 0; k < L::width; ++k) {
        const __m128d F = L::force(r.fx, r.fz, k);
        out[k] = {(r.touching >> k & 1) != 0, (r.bad_overlap >> k & 1) != 0, (r.sliding >> k & 1) != 0,
                  L::lane(r.fn, k), L::lane(r.ft, k), L::lane(r.zeta, k), Sse2Lanes::lane(F, 0),
                  Sse2Lanes::lane(F, 1), L::lane(r.torque, k)};
    }
}
#if ARCHES_AVX_LANES
// The AVX lanes run only inside an AVX function.
template <NormalLaw kNormal, TangentialLaw kTangential>
[[gnu::target("avx"), gnu::flatten, gnu::noinline]] void avx_lanes_of(const ContactLawDef& law, double dt, double R,
                                                                      double d, double max_ov, const PairCase* cases,
                                                                      Lane* out) {
    lanes_of<AvxLanes, kNormal, kTangential>(law, dt, R, d, max_ov, cases, out);
}
#endif

template <NormalLaw kNormal, TangentialLaw kTangential>
void expect_lanes_equal_scalar(bool avx) {
    ContactLawDef law;
    law.normal = kNormal;
    law.tangential = kTangential;
    const double dt = 1e-4, R = 0.5, d = 1.0, max_ov = 0.015;
    const int width = avx ? 4 : 2;
    std::mt19937_64 rng(12345);
    int touching = 0, sliding = 0, tension = 0, bad = 0;
    for (int n = 0; n < 12000; n += width) {
        PairCase cases[4];
        for (int k = 0; k < width; ++k) cases[k] = random_case(rng, (n + k) % 3);
        Lane lanes[4];
#if ARCHES_AVX_LANES
        if (avx)
            avx_lanes_of<kNormal, kTangential>(law, dt, R, d, max_ov, cases, lanes);
        else
#endif
            lanes_of<Sse2Lanes, kNormal, kTangential>(law, dt, R, d, max_ov, cases, lanes);
        for (int lane = 0; lane < width; ++lane) {
            const PairCase& p = cases[lane];
            const Lane& v = lanes[lane];
            const Scalar m = scalar_pair<SignSelect::Mask>(law, dt, R, d, max_ov, p.i, p.j, p.zeta);
            const Scalar br = scalar_pair<SignSelect::Branch>(law, dt, R, d, max_ov, p.i, p.j, p.zeta);
            ASSERT_EQ(m.touching, v.touching) << n << " lane " << lane;
            if (!m.touching) continue;
            ++touching;
            sliding += m.sliding;
            tension += m.fn < 0.0;
            bad += m.bad_overlap;
            ASSERT_EQ(m.bad_overlap, v.bad_overlap) << n << " lane " << lane;
            ASSERT_EQ(m.sliding, v.sliding) << n << " lane " << lane;
            for (const Scalar& s : {m, br}) {
                ASSERT_EQ(bits(s.fn), bits(v.fn)) << n << " lane " << lane;
                ASSERT_EQ(bits(s.ft), bits(v.ft)) << n << " lane " << lane;
                ASSERT_EQ(bits(s.zeta), bits(v.zeta)) << n << " lane " << lane;
                ASSERT_EQ(bits(s.fx), bits(v.fx)) << n << " lane " << lane;
                ASSERT_EQ(bits(s.fz), bits(v.fz)) << n << " lane " << lane;
                ASSERT_EQ(bits(s.torque), bits(v.torque)) << n << " lane " << lane;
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

void expect_all_families(bool avx) {
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::PaperLiteral>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::UntruncatedSignFs>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::TruncatedSpring>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::TruncatedSpringDashpot>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::PaperLiteral>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::UntruncatedSignFs>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::TruncatedSpring>(avx);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::TruncatedSpringDashpot>(avx);
}

}  // namespace

TEST(PairLanes, Sse2LanesEqualTheScalarPairBitForBitInEveryFamily) { expect_all_families(false); }

TEST(PairLanes, AvxLanesEqualTheScalarPairBitForBitInEveryFamily) {
    if (!avx_lanes_enabled()) GTEST_SKIP() << "this CPU, or this build (pair_lanes.h), has no AVX lanes";
    expect_all_families(true);
}
#endif
