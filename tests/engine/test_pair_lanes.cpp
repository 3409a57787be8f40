// The lane contacts (src/engine/pair_lanes.h: two pairs in SSE2, four in AVX where
// the CPU has it) against the force loop's scalar arithmetic for one pair
// (force_loop.h's touching_pair and touch2: contact_kinematics.h's ByReciprocal
// frame and evaluate_contact, with the monodisperse sizes, overlap d - r, rolling
// R (w_i + w_j), torque R F_t on both grains, or the polydisperse ones, overlap
// (R_i + R_j) - r, rolling R_i w_i + R_j w_j, torques R_i F_t and R_j F_t), bit for
// bit, for every family of the law and for inputs that take each branch of the
// scalar law: sliding or not, tension, zeta = 0, F_s of either sign. The
// polydisperse pairs are of unequal radii and masses: the two species of the 50:50
// mix at ratio 1.4, and radii drawn uniformly from [0.3, 0.7] d.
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

// The sizes of the grains of a case: the pile's (monodisperse, the path whose bits
// the pinned hashes hold), or each grain's own.
enum class Sizes { Equal, Bidisperse, Uniform };
constexpr double kR = 0.5, kD = 1.0;  // the monodisperse radius and diameter [d]

// One pair's scalar results, as touching_pair computes them.
struct Scalar {
    bool touching, bad_overlap, sliding;
    double fn, ft, zeta, fx, fz, torque_i, torque_j;
};

// A case: grain j near grain i (touching or not), of the shapes si and sj.
struct PairCase {
    GrainDyn i, j;
    GrainShape si, sj;
    double zeta;
};

// touching_pair and touch2 of force_loop.h for one pair: kPoly the polydisperse
// arithmetic with the shapes' radii, else the monodisperse one with R and d.
template <SignSelect kSign, bool kPoly>
Scalar scalar_pair(const ContactLawDef& law, double dt, double max_ov, const PairCase& c) {
    const GrainDyn &i = c.i, &j = c.j;
    const double R = kR, d = kD;
    Scalar s{};
    const double dx = j.x - i.x, dz = j.z - i.z;
    const double r2 = dx * dx + dz * dz;
    const double Ri = kPoly ? c.si.radius : R, Rj = kPoly ? c.sj.radius : R;
    const double sum = Ri + Rj;
    s.touching = r2 < (kPoly ? sum * sum : d * d);
    const double r = std::sqrt(r2);
    const ContactFrame n = frame_along<Normalise::ByReciprocal>(dx, dz, r);
    const double overlap = pair_overlap(kPoly ? Ri + Rj : d, r);
    s.bad_overlap = s.touching && !(overlap <= max_ov);
    const double rolling = kPoly ? Ri * i.om + Rj * j.om : R * (i.om + j.om);
    const ContactKinematics kin = contact_kinematics(n, overlap, i.vx - j.vx, i.vz - j.vz, rolling);
    const ContactForces f = evaluate_contact<kSign>(law, kin, c.zeta, dt);
    s.sliding = f.sliding;
    s.fn = f.normal;
    s.ft = f.tangential;
    s.zeta = f.zeta;
    s.fx = n.force_x(f.normal, f.tangential);
    s.fz = n.force_z(f.normal, f.tangential);
    s.torque_i = kPoly ? Ri * f.tangential : R * f.tangential;
    s.torque_j = kPoly ? Rj * f.tangential : R * f.tangential;
    return s;
}

// A grain's shape of diameter dia [d], its mass by area (m = dia^2 [m]).
GrainShape shape_by_area(double dia) { return shape_of(dia, dia * dia); }
GrainShape random_shape(std::mt19937_64& rng, Sizes sizes) {
    // The 50:50 mix at ratio 1.4 of mean diameter d: 1/1.2 and 1.4/1.2.
    const double small = 1.0 / 1.2, large = 1.4 / 1.2;
    switch (sizes) {
        case Sizes::Equal:
            return shape_of(kD, 1.0);
        case Sizes::Bidisperse:
            return shape_by_area(std::bernoulli_distribution(0.5)(rng) ? large : small);
        case Sizes::Uniform:
            return shape_by_area(std::uniform_real_distribution<double>(0.6, 1.4)(rng));
    }
    return {};
}

// Velocities and spins of the given kind's scale; j at (R_i + R_j) (1 + gap) from i.
PairCase random_case(std::mt19937_64& rng, int kind, Sizes sizes) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), gap(-0.02, 0.01), angle(0.0, 6.283185307179586);
    PairCase c{};
    c.si = random_shape(rng, sizes);
    c.sj = random_shape(rng, sizes);
    c.i.x = 5.0 + u(rng);
    c.i.z = 3.0 + u(rng);
    const double r = (c.si.radius + c.sj.radius) * (1.0 + gap(rng)), a = angle(rng);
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
    double fn, ft, zeta, fx, fz, torque_i, torque_j;
};

// The lanes of L::width cases, with the pile's sizes (EqualRadii, as the
// monodisperse walk) or each pair's (PairRadii from the cases' shapes, as the
// polydisperse walk); `swap` gives each lane its grains' radii the wrong way round
// (R_j for i, R_i for j), to show that the comparison sees a radius misplaced.
template <class L, NormalLaw kNormal, TangentialLaw kTangential, bool kPoly>
void lanes_of(const ContactLawDef& law, double dt, double max_ov, const PairCase* cases, bool swap, Lane* out) {
    const PairLaneConstants<L> c(law, dt, max_ov);
    const GrainDyn* gi[L::width];
    const GrainDyn* gj[L::width];
    // The radius column of the lanes' grains, as GrainStore::radius: lane k's grain i
    // at slot 2k, its grain j at 2k + 1 (swapped: the other way round).
    double radius[2 * L::width];
    int32_t si[L::width], sj[L::width];
    double zeta[L::width];
    for (int k = 0; k < L::width; ++k) {
        gi[k] = &cases[k].i;
        gj[k] = &cases[k].j;
        radius[2 * k] = cases[k].si.radius;
        radius[2 * k + 1] = cases[k].sj.radius;
        si[k] = swap ? 2 * k + 1 : 2 * k;
        sj[k] = swap ? 2 * k : 2 * k + 1;
        zeta[k] = cases[k].zeta;
    }
    PairLaneResult<L> r;
    if constexpr (kPoly)
        r = pair_lanes<L, kNormal, kTangential>(c, PairRadii<L>(radius, si, sj), gi, gj, zeta);
    else
        r = pair_lanes<L, kNormal, kTangential>(c, EqualRadii<L>(kR, kD), gi, gj, zeta);
    for (int k = 0; k < L::width; ++k) {
        const __m128d F = L::force(r.fx, r.fz, k);
        out[k] = {(r.touching >> k & 1) != 0, (r.bad_overlap >> k & 1) != 0, (r.sliding >> k & 1) != 0,
                  L::lane(r.fn, k), L::lane(r.ft, k), L::lane(r.zeta, k), Sse2Lanes::lane(F, 0),
                  Sse2Lanes::lane(F, 1), L::lane(r.torque_i, k), L::lane(r.torque_j, k)};
    }
}
#if ARCHES_AVX_LANES
// The AVX lanes run only inside an AVX function.
template <NormalLaw kNormal, TangentialLaw kTangential, bool kPoly>
[[gnu::target("avx"), gnu::flatten, gnu::noinline]] void avx_lanes_of(const ContactLawDef& law, double dt,
                                                                      double max_ov, const PairCase* cases,
                                                                      bool swap, Lane* out) {
    lanes_of<AvxLanes, kNormal, kTangential, kPoly>(law, dt, max_ov, cases, swap, out);
}
#endif

// Whether every result of a lane has the scalar pair's bits (its touching test
// only, where the pair does not touch).
bool same_bits(const Scalar& s, const Lane& v) {
    if (s.touching != v.touching) return false;
    if (!s.touching) return true;
    return s.bad_overlap == v.bad_overlap && s.sliding == v.sliding && bits(s.fn) == bits(v.fn) &&
           bits(s.ft) == bits(v.ft) && bits(s.zeta) == bits(v.zeta) && bits(s.fx) == bits(v.fx) &&
           bits(s.fz) == bits(v.fz) && bits(s.torque_i) == bits(v.torque_i) && bits(s.torque_j) == bits(v.torque_j);
}

template <NormalLaw kNormal, TangentialLaw kTangential, bool kPoly>
void expect_lanes_equal_scalar(bool avx, Sizes sizes) {
    ContactLawDef law;
    law.normal = kNormal;
    law.tangential = kTangential;
    const double dt = 1e-4, max_ov = 0.015;
    const int width = avx ? 4 : 2;
    std::mt19937_64 rng(12345);
    int touching = 0, sliding = 0, tension = 0, bad = 0, unequal = 0, swapped_caught = 0;
    for (int n = 0; n < 12000; n += width) {
        PairCase cases[4];
        for (int k = 0; k < width; ++k) cases[k] = random_case(rng, (n + k) % 3, sizes);
        Lane lanes[4], swapped[4];
        for (const bool swap : {false, true}) {
            Lane* const out = swap ? swapped : lanes;
#if ARCHES_AVX_LANES
            if (avx)
                avx_lanes_of<kNormal, kTangential, kPoly>(law, dt, max_ov, cases, swap, out);
            else
#endif
                lanes_of<Sse2Lanes, kNormal, kTangential, kPoly>(law, dt, max_ov, cases, swap, out);
        }
        for (int lane = 0; lane < width; ++lane) {
            const PairCase& p = cases[lane];
            const Lane& v = lanes[lane];
            const Scalar m = scalar_pair<SignSelect::Mask, kPoly>(law, dt, max_ov, p);
            const Scalar br = scalar_pair<SignSelect::Branch, kPoly>(law, dt, max_ov, p);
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
                ASSERT_EQ(bits(s.torque_i), bits(v.torque_i)) << n << " lane " << lane;
                ASSERT_EQ(bits(s.torque_j), bits(v.torque_j)) << n << " lane " << lane;
            }
            if (p.si.radius != p.sj.radius) {
                ++unequal;
                swapped_caught += !same_bits(m, swapped[lane]);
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
    if (kPoly) {
        // Pairs of unequal radii, and the comparison sees their radii swapped in
        // nearly every one (not in a pair at rest with zeta = 0: no torque, no rolling).
        EXPECT_GT(unequal, touching / 3);
        EXPECT_GT(swapped_caught, unequal / 2);
    }
}

template <bool kPoly>
void expect_all_families(bool avx, Sizes sizes) {
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::PaperLiteral, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::UntruncatedSignFs, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::TruncatedSpring, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpot, TangentialLaw::TruncatedSpringDashpot, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::PaperLiteral, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::UntruncatedSignFs, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::TruncatedSpring, kPoly>(avx, sizes);
    expect_lanes_equal_scalar<NormalLaw::LinearDashpotNoTension, TangentialLaw::TruncatedSpringDashpot, kPoly>(avx,
                                                                                                             sizes);
}

#define ARCHES_SKIP_WITHOUT_AVX() \
    if (!avx_lanes_enabled()) GTEST_SKIP() << "this CPU, or this build (pair_lanes.h), has no AVX lanes"

}  // namespace

TEST(PairLanes, Sse2LanesEqualTheScalarPairBitForBitInEveryFamily) { expect_all_families<false>(false, Sizes::Equal); }

TEST(PairLanes, AvxLanesEqualTheScalarPairBitForBitInEveryFamily) {
    ARCHES_SKIP_WITHOUT_AVX();
    expect_all_families<false>(true, Sizes::Equal);
}

// The polydisperse lanes against the scalar polydisperse pair.
TEST(PairLanes, Sse2LanesEqualTheScalarBidispersePairBitForBitInEveryFamily) {
    expect_all_families<true>(false, Sizes::Bidisperse);
}
TEST(PairLanes, AvxLanesEqualTheScalarBidispersePairBitForBitInEveryFamily) {
    ARCHES_SKIP_WITHOUT_AVX();
    expect_all_families<true>(true, Sizes::Bidisperse);
}
TEST(PairLanes, Sse2LanesEqualTheScalarPolydispersePairBitForBitInEveryFamily) {
    expect_all_families<true>(false, Sizes::Uniform);
}
TEST(PairLanes, AvxLanesEqualTheScalarPolydispersePairBitForBitInEveryFamily) {
    ARCHES_SKIP_WITHOUT_AVX();
    expect_all_families<true>(true, Sizes::Uniform);
}
#endif
