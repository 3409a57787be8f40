// The contact of several grain pairs at once, one pair per SIMD lane: the force
// loop's touching-pair arithmetic (force_loop.h), and its "touches?" test of the
// gap walk, for a monodisperse pile (EqualRadii: every grain R = d/2) and for a
// polydisperse one (PairRadii: each lane its pair's R_i and R_j, gathered from
// the grains' radius column, GrainStore::radius). Two lane sets: SSE2 (two pairs, baseline
// x86-64, always available) and AVX (four pairs, used only where the CPU has it,
// chosen at run time: see avx_lanes_enabled()).
//
// Invariant: each lane performs exactly the IEEE operations of the scalar code,
// in its order: the pair's kinematics (contact_kinematics.h, ByReciprocal
// normal; monodisperse: overlap d - r, rolling R (w_i + w_j), torque R F_t on
// both grains; polydisperse: overlap (R_i + R_j) - r, rolling R_i w_i + R_j w_j,
// torques R_i F_t and R_j F_t) and evaluate_contact
// (contact_law.h) for the same law families. The packed add, sub, mul, div and
// sqrt of SSE2 and AVX round each lane as the scalar addsd, subsd, mulsd, divsd
// and sqrtsd do, a negation is a sign-bit flip in all of them, no FMA is used
// anywhere (the AVX target does not include FMA, and -ffp-contract=off keeps the
// compiler from fusing); so each lane gives the scalar code's bits, whatever the
// lane set. The scalar code's branches on per-pair data become selects between
// the same two values:
//   - the tension clamp `fn < 0 ? 0 : fn` is max(0, fn) (maxpd(a, b) = a > b ? a : b,
//     so NaN and -0 pass through as in the scalar code);
//   - the Coulomb minimum `cap < afs ? cap : afs` is min(cap, afs) (minpd likewise);
//   - sign(F_s) is detail::with_sign_of's mask in each lane;
//   - the sliding cut is computed for all lanes when any slides, and kept only in
//     the sliding lane(s).
// The caller adds the forces to the grains afterwards, pair by pair in the scalar
// loop's order; nothing here writes memory.
//
// Other targets take the scalar loop (ARCHES_PAIR_LANES is 0 there).
#pragma once

#if defined(__SSE2__)
#define ARCHES_PAIR_LANES 1
#include <immintrin.h>

#include "arches/contact_law.h"
#include "grain_store.h"

// The lane-generic templates below take and return __m256d by value when
// instantiated for AVX; they are only ever inlined into AVX functions
// ([[gnu::flatten]] walks), so the ABI note GCC gives for their out-of-line form
// does not apply (the engine and its tests build with -Wno-psabi).

namespace arches::detail {

// The SSE2 lanes: two pairs.
struct Sse2Lanes {
    static constexpr int width = 2;
    using V = __m128d;
    static V set1(double x) { return _mm_set1_pd(x); }
    static V zero() { return _mm_setzero_pd(); }
    static V add(V a, V b) { return _mm_add_pd(a, b); }
    static V sub(V a, V b) { return _mm_sub_pd(a, b); }
    static V mul(V a, V b) { return _mm_mul_pd(a, b); }
    static V div(V a, V b) { return _mm_div_pd(a, b); }
    static V sqrt(V a) { return _mm_sqrt_pd(a); }
    static V min(V a, V b) { return _mm_min_pd(a, b); }
    static V max(V a, V b) { return _mm_max_pd(a, b); }
    static V bit_and(V a, V b) { return _mm_and_pd(a, b); }
    static V bit_or(V a, V b) { return _mm_or_pd(a, b); }
    static V and_not(V a, V b) { return _mm_andnot_pd(a, b); }  // ~a & b
    static V bit_xor(V a, V b) { return _mm_xor_pd(a, b); }
    static V lt(V a, V b) { return _mm_cmplt_pd(a, b); }
    static V le(V a, V b) { return _mm_cmple_pd(a, b); }
    static V gt(V a, V b) { return _mm_cmpgt_pd(a, b); }
    static int mask(V a) { return _mm_movemask_pd(a); }
    // j's (x, z) minus i's, lane by lane: (x, z) is 16-byte aligned in the 64-byte line.
    static void offsets(const GrainDyn* const* i, const GrainDyn* const* j, V& dx, V& dz) {
        const __m128d a = _mm_sub_pd(_mm_load_pd(&j[0]->x), _mm_load_pd(&i[0]->x));
        const __m128d b = _mm_sub_pd(_mm_load_pd(&j[1]->x), _mm_load_pd(&i[1]->x));
        dx = _mm_unpacklo_pd(a, b);
        dz = _mm_unpackhi_pd(a, b);
    }
    // i's (vx, vz) minus j's.
    static void velocity_differences(const GrainDyn* const* i, const GrainDyn* const* j, V& dvx, V& dvz) {
        const __m128d a = _mm_sub_pd(_mm_load_pd(&i[0]->vx), _mm_load_pd(&j[0]->vx));
        const __m128d b = _mm_sub_pd(_mm_load_pd(&i[1]->vx), _mm_load_pd(&j[1]->vx));
        dvx = _mm_unpacklo_pd(a, b);
        dvz = _mm_unpackhi_pd(a, b);
    }
    static V spins(const GrainDyn* const* g) { return _mm_loadh_pd(_mm_load_sd(&g[0]->om), &g[1]->om); }
    static V values(const double* x) { return _mm_set_pd(x[1], x[0]); }
    // x[k[lane]] in each lane.
    static V at(const double* x, const int32_t* k) { return _mm_loadh_pd(_mm_load_sd(x + k[0]), x + k[1]); }
    // (F_x, F_z) of lane `lane`.
    static __m128d force(V fx, V fz, int lane) {
        return lane == 0 ? _mm_unpacklo_pd(fx, fz) : _mm_unpackhi_pd(fx, fz);
    }
    static double lane(V v, int lane) { return _mm_cvtsd_f64(lane == 0 ? v : _mm_unpackhi_pd(v, v)); }
};

// The AVX lane set needs GCC: clang refuses to pass __m256d between the
// lane-generic templates below (not AVX functions themselves) and AvxLanes' AVX
// functions, even where everything is inlined. A clang build runs the SSE2 walk,
// which gives the same bits.
#if defined(__GNUC__) && !defined(__clang__)
#define ARCHES_AVX_LANES 1
#else
#define ARCHES_AVX_LANES 0
#endif

#if ARCHES_AVX_LANES
// The AVX lanes: four pairs. Lanes 0 and 1 are the low 128 bits, 2 and 3 the high.
// Every function has the AVX target, so the walk that uses them must have it too
// (and runs only where avx_lanes_enabled()).
#define ARCHES_AVX [[gnu::target("avx")]]
struct AvxLanes {
    static constexpr int width = 4;
    using V = __m256d;
    ARCHES_AVX static V set1(double x) { return _mm256_set1_pd(x); }
    ARCHES_AVX static V zero() { return _mm256_setzero_pd(); }
    ARCHES_AVX static V add(V a, V b) { return _mm256_add_pd(a, b); }
    ARCHES_AVX static V sub(V a, V b) { return _mm256_sub_pd(a, b); }
    ARCHES_AVX static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
    ARCHES_AVX static V div(V a, V b) { return _mm256_div_pd(a, b); }
    ARCHES_AVX static V sqrt(V a) { return _mm256_sqrt_pd(a); }
    ARCHES_AVX static V min(V a, V b) { return _mm256_min_pd(a, b); }
    ARCHES_AVX static V max(V a, V b) { return _mm256_max_pd(a, b); }
    ARCHES_AVX static V bit_and(V a, V b) { return _mm256_and_pd(a, b); }
    ARCHES_AVX static V bit_or(V a, V b) { return _mm256_or_pd(a, b); }
    ARCHES_AVX static V and_not(V a, V b) { return _mm256_andnot_pd(a, b); }
    ARCHES_AVX static V bit_xor(V a, V b) { return _mm256_xor_pd(a, b); }
    // The ordered predicates: false for NaN, as SSE2's cmplt/cmple/cmpgt.
    ARCHES_AVX static V lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
    ARCHES_AVX static V le(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
    ARCHES_AVX static V gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
    ARCHES_AVX static int mask(V a) { return _mm256_movemask_pd(a); }
    // Four (x, z) differences in 128 bits each, then (a | c) and (b | d) unpacked.
    ARCHES_AVX static void transpose(__m128d a, __m128d b, __m128d c, __m128d d, V& lo, V& hi) {
        const V ac = _mm256_insertf128_pd(_mm256_castpd128_pd256(a), c, 1);
        const V bd = _mm256_insertf128_pd(_mm256_castpd128_pd256(b), d, 1);
        lo = _mm256_unpacklo_pd(ac, bd);
        hi = _mm256_unpackhi_pd(ac, bd);
    }
    ARCHES_AVX static void offsets(const GrainDyn* const* i, const GrainDyn* const* j, V& dx, V& dz) {
        transpose(_mm_sub_pd(_mm_load_pd(&j[0]->x), _mm_load_pd(&i[0]->x)),
                  _mm_sub_pd(_mm_load_pd(&j[1]->x), _mm_load_pd(&i[1]->x)),
                  _mm_sub_pd(_mm_load_pd(&j[2]->x), _mm_load_pd(&i[2]->x)),
                  _mm_sub_pd(_mm_load_pd(&j[3]->x), _mm_load_pd(&i[3]->x)), dx, dz);
    }
    ARCHES_AVX static void velocity_differences(const GrainDyn* const* i, const GrainDyn* const* j, V& dvx, V& dvz) {
        transpose(_mm_sub_pd(_mm_load_pd(&i[0]->vx), _mm_load_pd(&j[0]->vx)),
                  _mm_sub_pd(_mm_load_pd(&i[1]->vx), _mm_load_pd(&j[1]->vx)),
                  _mm_sub_pd(_mm_load_pd(&i[2]->vx), _mm_load_pd(&j[2]->vx)),
                  _mm_sub_pd(_mm_load_pd(&i[3]->vx), _mm_load_pd(&j[3]->vx)), dvx, dvz);
    }
    ARCHES_AVX static V spins(const GrainDyn* const* g) { return _mm256_set_pd(g[3]->om, g[2]->om, g[1]->om, g[0]->om); }
    ARCHES_AVX static V values(const double* x) { return _mm256_set_pd(x[3], x[2], x[1], x[0]); }
    ARCHES_AVX static V at(const double* x, const int32_t* k) {
        return _mm256_set_pd(x[k[3]], x[k[2]], x[k[1]], x[k[0]]);
    }
    ARCHES_AVX static __m128d force(V fx, V fz, int lane) {
        const V v = (lane & 1) == 0 ? _mm256_unpacklo_pd(fx, fz) : _mm256_unpackhi_pd(fx, fz);
        return lane < 2 ? _mm256_castpd256_pd128(v) : _mm256_extractf128_pd(v, 1);
    }
    ARCHES_AVX static double lane(V v, int lane) {
        const __m128d h = lane < 2 ? _mm256_castpd256_pd128(v) : _mm256_extractf128_pd(v, 1);
        return _mm_cvtsd_f64((lane & 1) == 0 ? h : _mm_unpackhi_pd(h, h));
    }
};
#endif  // ARCHES_AVX_LANES

// Whether this CPU (and its OS) runs AVX, and the build has the AVX lanes: the
// four-pair walk is used only then.
// Tests switch it off to run the two-pair walk on the same host
// (set_avx_lanes_enabled); both give the same bits.
bool avx_lanes_enabled();
void set_avx_lanes_enabled(bool on);  // on only where the CPU has AVX

// The law's coefficients and the pile's constants in every lane, made once per walk.
template <class L>
struct PairLaneConstants {
    using V = typename L::V;
    V kn, gn, neg_ks, gs, mu, dt, ks;  // k_n, gamma_n, -k_s, gamma_s, mu, dt, k_s
    V max_overlap;                     // [d]

    PairLaneConstants(const ContactLawDef& law, double dt_, double max_ov)
        : kn(L::set1(law.normal_stiffness)),
          gn(L::set1(law.normal_damping)),
          // evaluate_contact's -law.tangential_stiffness, negated the same way.
          neg_ks(L::set1(-law.tangential_stiffness)),
          gs(L::set1(law.tangential_damping)),
          mu(L::set1(law.friction)),
          dt(L::set1(dt_)),
          ks(L::set1(law.tangential_stiffness)),
          max_overlap(L::set1(max_ov)) {}
};

// The sizes of the lanes' pairs, one of two kinds with the same four functions,
// each the scalar force loop's arithmetic for that kind (force_loop.h's
// touching_pair and touch2).
//
// A monodisperse pile: every grain of radius R = d/2, made once per walk. Its
// arithmetic is the one the pinned hashes hold: d - r, R (w_i + w_j), R F_t.
template <class L>
struct EqualRadii {
    using V = typename L::V;
    V radius, diameter, diameter2;  // R, d [d], d^2 [d^2]

    EqualRadii(double R, double d) : radius(L::set1(R)), diameter(L::set1(d)), diameter2(L::set1(d * d)) {}
    V contact_distance() const { return diameter; }  // [d]
    V contact_distance2() const { return diameter2; }  // [d^2]
    V rolling(V om_i, V om_j) const { return L::mul(radius, L::add(om_i, om_j)); }  // [sqrt(gd)]
    V torque_i(V ft) const { return L::mul(radius, ft); }  // [mgd]
    V torque_j(V ft) const { return L::mul(radius, ft); }
};
// A polydisperse pile: lane k the radii of pair k's grains i[k] and j[k], gathered
// per group of pairs from the radii R[slot] (GrainStore::radius).
template <class L>
struct PairRadii {
    using V = typename L::V;
    V ri, rj;  // R_i, R_j [d]
    V sum;     // R_i + R_j [d]

    PairRadii(const double* R, const int32_t* i, const int32_t* j)
        : ri(L::at(R, i)), rj(L::at(R, j)), sum(L::add(ri, rj)) {}
    V contact_distance() const { return sum; }
    V contact_distance2() const { return L::mul(sum, sum); }
    V rolling(V om_i, V om_j) const { return L::add(L::mul(ri, om_i), L::mul(rj, om_j)); }
    V torque_i(V ft) const { return L::mul(ri, ft); }
    V torque_j(V ft) const { return L::mul(rj, ft); }
};

// The pairs' results, lane k pair k. Lane masks are movemask bits (bit k pair k).
template <class L>
struct PairLaneResult {
    using V = typename L::V;
    int touching;     // r^2 < d^2: the others' values are meaningless
    int bad_overlap;  // touching and not overlap <= max_overlap (the scalar fault test)
    int sliding;      // ContactForces::sliding
    V overlap;        // [d], for the fault message
    V fn, ft;         // F_n, F_t [mg]
    V zeta;           // the spring after this step [d]
    V fx, fz;         // the force on each pair's grain i [mg] (on j the opposite)
    V torque_i;       // R_i F_t [mgd], on each pair's grain i (monodisperse: R F_t)
    V torque_j;       // R_j F_t [mgd], on grain j (monodisperse: the same R F_t)
};

// The centre offsets of the pairs (i[k], j[k]), dx = x_j - x_i and dz = z_j - z_i
// [d], their squares r^2 = dx^2 + dz^2 [d^2], and which touch (r^2 < d^2, or
// (R_i + R_j)^2): the scalar test of the gap walk and of the contact walk.
template <class L>
struct PairLaneOffsets {
    typename L::V dx, dz, r2;
    int touching;  // bit k pair k
};
template <class L, class Radii>
inline PairLaneOffsets<L> pair_offsets(const Radii& radii, const GrainDyn* const* i, const GrainDyn* const* j) {
    PairLaneOffsets<L> o;
    L::offsets(i, j, o.dx, o.dz);
    o.r2 = L::add(L::mul(o.dx, o.dx), L::mul(o.dz, o.dz));
    o.touching = L::mask(L::lt(o.r2, radii.contact_distance2()));
    return o;
}

// Pairs (i[k], j[k]) of sizes `radii` (EqualRadii or PairRadii), springs before
// this step zeta[k] [d], k < L::width.
template <class L, NormalLaw kNormal, TangentialLaw kTangential, class Radii>
inline PairLaneResult<L> pair_lanes(const PairLaneConstants<L>& c, const Radii& radii, const GrainDyn* const* i,
                                    const GrainDyn* const* j, const double* zeta_before) {
    using V = typename L::V;
    const V sign_bit = L::set1(-0.0);
    auto neg = [&](V x) { return L::bit_xor(x, sign_bit); };
    auto abs = [&](V x) { return L::and_not(sign_bit, x); };
    // mask ? a : b, lane by lane (mask all ones or all zeros).
    auto select = [](V mask, V a, V b) { return L::bit_or(L::bit_and(mask, a), L::and_not(mask, b)); };

    PairLaneResult<L> out;
    const PairLaneOffsets<L> o = pair_offsets<L>(radii, i, j);
    out.touching = o.touching;
    // frame_along<ByReciprocal>: n = (dx, dz) * (1 / r).
    const V r = L::sqrt(o.r2);
    const V inv = L::div(L::set1(1.0), r);
    const V nx = L::mul(o.dx, inv), nz = L::mul(o.dz, inv);
    const V overlap = L::sub(radii.contact_distance(), r);
    out.overlap = overlap;
    out.bad_overlap = out.touching & ~L::mask(L::le(overlap, c.max_overlap));

    // R (w_i + w_j), or R_i w_i + R_j w_j; dv = v_i - v_j.
    const V rolling = radii.rolling(L::spins(i), L::spins(j));
    V dvx, dvz;
    L::velocity_differences(i, j, dvx, dvz);
    // v_n = -(dvx nx + dvz nz); v_t = (-dvx) nz + dvz nx + rolling.
    const V vn = neg(L::add(L::mul(dvx, nx), L::mul(dvz, nz)));
    const V vt = L::add(L::add(L::mul(neg(dvx), nz), L::mul(dvz, nx)), rolling);

    // evaluate_contact, lane by lane.
    V fn = L::sub(L::mul(c.kn, overlap), L::mul(c.gn, vn));
    if (kNormal == NormalLaw::LinearDashpotNoTension) fn = L::max(L::zero(), fn);
    V zeta = L::add(L::values(zeta_before), L::mul(vt, c.dt));
    const V fs = L::sub(L::mul(c.neg_ks, zeta), L::mul(c.gs, vt));
    const V cap = L::mul(c.mu, abs(fn));
    const V afs = abs(fs);
    const V sliding = L::gt(afs, cap);
    out.sliding = L::mask(sliding);
    const V mag = L::min(cap, afs);
    V ft;
    if (kTangential == TangentialLaw::PaperLiteral) {
        // zeta > 0 ? -mag : (zeta < 0 ? mag : 0)
        const V zero = L::zero();
        ft = L::bit_or(L::bit_and(L::gt(zeta, zero), neg(mag)), L::bit_and(L::lt(zeta, zero), mag));
    } else {
        // with_sign_of(mag, fs): flip mag's sign bit unless 0 <= fs.
        ft = L::bit_xor(mag, L::and_not(L::le(L::zero(), fs), sign_bit));
    }
    if (__builtin_expect(out.sliding != 0, 0)) {
        if (kTangential == TangentialLaw::TruncatedSpring) {
            // zcap = cap / k_s; zeta = zeta > zcap ? zcap : (zeta < -zcap ? -zcap : zeta)
            const V zcap = L::div(cap, c.ks), neg_zcap = neg(zcap);
            const V cut = select(L::gt(zeta, zcap), zcap, select(L::lt(zeta, neg_zcap), neg_zcap, zeta));
            zeta = select(sliding, cut, zeta);
        } else if (kTangential == TangentialLaw::TruncatedSpringDashpot) {
            // zeta = -(F_t + gamma_s v_t) / k_s
            const V cut = L::div(neg(L::add(ft, L::mul(c.gs, vt))), c.ks);
            zeta = select(sliding, cut, zeta);
        }
    }
    out.fn = fn;
    out.ft = ft;
    out.zeta = zeta;
    // ContactFrame::force_x/z: -F_n n_x - F_t n_z, -F_n n_z + F_t n_x.
    const V neg_fn = neg(fn);
    out.fx = L::sub(L::mul(neg_fn, nx), L::mul(ft, nz));
    out.fz = L::add(L::mul(neg_fn, nz), L::mul(ft, nx));
    out.torque_i = radii.torque_i(ft);
    out.torque_j = radii.torque_j(ft);
    return out;
}

}  // namespace arches::detail

#else
#define ARCHES_PAIR_LANES 0
#endif
