// The contact of two monodisperse grain pairs at once, one pair per SSE2 lane:
// the force loop's touching-pair arithmetic (force_loop.h) for pairs a and b,
// and its "touches?" test of the gap walk.
//
// Invariant: each lane performs exactly the IEEE operations of the scalar code,
// in its order: the pair's kinematics (contact_kinematics.h, ByReciprocal
// normal, overlap d - r, rolling R (w_i + w_j)) and evaluate_contact
// (contact_law.h) for the same law families. addpd, subpd, mulpd, divpd and
// sqrtpd round each lane as addsd, subsd, mulsd, divsd and sqrtsd do, a negation
// is a sign-bit flip in both, and -ffp-contract=off keeps the compiler from
// fusing any of them; so each lane gives the scalar code's bits. The scalar
// code's branches on per-pair data become selects between the same two values:
//   - the tension clamp `fn < 0 ? 0 : fn` is maxpd(0, fn) (maxpd(a, b) = a > b ? a : b,
//     so NaN and -0 pass through as in the scalar code);
//   - the Coulomb minimum `cap < afs ? cap : afs` is minpd(cap, afs);
//   - sign(F_s) is detail::with_sign_of's mask in each lane;
//   - the sliding cut is computed for both lanes when either slides, and kept
//     only in the sliding lane(s).
// The caller adds the forces to the grains afterwards, pair a then pair b, in
// the scalar loop's order; nothing here writes memory.
//
// SSE2 is baseline x86-64, so every x86-64 host runs these lanes; other targets
// take the scalar loop (ARCHES_PAIR_LANES is 0 there).
#pragma once

#if defined(__SSE2__)
#define ARCHES_PAIR_LANES 1
#include <emmintrin.h>

#include "arches/contact_law.h"
#include "grain_store.h"

namespace arches::detail {

// The law's coefficients and the pile's constants, in both lanes, made once per
// force evaluation.
struct PairLaneConstants {
    __m128d kn, gn, neg_ks, gs, mu, dt, ks;  // k_n, gamma_n, -k_s, gamma_s, mu, dt, k_s
    __m128d radius, diameter, diameter2;     // R, d [d], d^2 [d^2]
    __m128d max_overlap;                     // [d]

    PairLaneConstants(const ContactLawDef& law, double dt_, double R, double d, double max_ov)
        : kn(_mm_set1_pd(law.normal_stiffness)),
          gn(_mm_set1_pd(law.normal_damping)),
          // evaluate_contact's -law.tangential_stiffness, negated the same way.
          neg_ks(_mm_set1_pd(-law.tangential_stiffness)),
          gs(_mm_set1_pd(law.tangential_damping)),
          mu(_mm_set1_pd(law.friction)),
          dt(_mm_set1_pd(dt_)),
          ks(_mm_set1_pd(law.tangential_stiffness)),
          radius(_mm_set1_pd(R)),
          diameter(_mm_set1_pd(d)),
          diameter2(_mm_set1_pd(d * d)),
          max_overlap(_mm_set1_pd(max_ov)) {}
};

// Two pairs' results, lane 0 pair a, lane 1 pair b. Lane masks are movemask bits
// (bit 0 pair a, bit 1 pair b).
struct PairLaneResult {
    int touching;       // r^2 < d^2: the others' values are meaningless
    int bad_overlap;    // touching and not overlap <= max_overlap (the scalar fault test)
    int sliding;        // ContactForces::sliding
    __m128d overlap;    // [d], for the fault message
    __m128d fn, ft;     // F_n, F_t [mg]
    __m128d zeta;       // the spring after this step [d]
    __m128d force_a;    // (F_x, F_z) on pair a's grain i [mg] (on j the opposite)
    __m128d force_b;    // the same for pair b
    __m128d torque;     // R F_t [mgd], on both grains of each pair
};

namespace lanes {
inline __m128d sign_bit() { return _mm_set1_pd(-0.0); }
inline __m128d neg(__m128d x) { return _mm_xor_pd(x, sign_bit()); }
inline __m128d abs(__m128d x) { return _mm_andnot_pd(sign_bit(), x); }
// mask ? a : b, lane by lane (mask all ones or all zeros).
inline __m128d select(__m128d mask, __m128d a, __m128d b) {
    return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
}
// (lo of a, lo of b) and (hi of a, hi of b): two (x, z) pairs into an x and a z vector.
inline __m128d lows(__m128d a, __m128d b) { return _mm_unpacklo_pd(a, b); }
inline __m128d highs(__m128d a, __m128d b) { return _mm_unpackhi_pd(a, b); }
}  // namespace lanes

// Lane 0 or 1 of v.
inline double lane_value(__m128d v, int lane) {
    return _mm_cvtsd_f64(lane == 0 ? v : _mm_unpackhi_pd(v, v));
}

// The centre offsets of pairs a = (ia, ja) and b = (ib, jb), dx = x_j - x_i and
// dz = z_j - z_i [d], their squares r^2 = dx^2 + dz^2 [d^2], and which touch
// (r^2 < d^2): the scalar test of the gap walk and of the contact walk.
struct PairLaneOffsets {
    __m128d dx, dz, r2;
    int touching;  // bit 0 pair a, bit 1 pair b
};
inline PairLaneOffsets pair_offsets(const PairLaneConstants& c, const GrainDyn& ia, const GrainDyn& ja,
                                    const GrainDyn& ib, const GrainDyn& jb) {
    // (x, z) is 16-byte aligned in the 64-byte line.
    const __m128d da = _mm_sub_pd(_mm_load_pd(&ja.x), _mm_load_pd(&ia.x));
    const __m128d db = _mm_sub_pd(_mm_load_pd(&jb.x), _mm_load_pd(&ib.x));
    PairLaneOffsets o;
    o.dx = lanes::lows(da, db);
    o.dz = lanes::highs(da, db);
    o.r2 = _mm_add_pd(_mm_mul_pd(o.dx, o.dx), _mm_mul_pd(o.dz, o.dz));
    o.touching = _mm_movemask_pd(_mm_cmplt_pd(o.r2, c.diameter2));
    return o;
}

// Pair a = (ia, ja), pair b = (ib, jb), springs before this step zeta_a, zeta_b [d].
template <NormalLaw kNormal, TangentialLaw kTangential>
inline PairLaneResult pair_lanes(const PairLaneConstants& c, const GrainDyn& ia, const GrainDyn& ja,
                                 const GrainDyn& ib, const GrainDyn& jb, double zeta_a, double zeta_b) {
    using namespace lanes;
    PairLaneResult out;
    const PairLaneOffsets o = pair_offsets(c, ia, ja, ib, jb);
    const __m128d dx = o.dx, dz = o.dz, r2 = o.r2;
    out.touching = o.touching;

    // frame_along<ByReciprocal>: n = (dx, dz) * (1 / r).
    const __m128d r = _mm_sqrt_pd(r2);
    const __m128d inv = _mm_div_pd(_mm_set1_pd(1.0), r);
    const __m128d nx = _mm_mul_pd(dx, inv), nz = _mm_mul_pd(dz, inv);
    const __m128d overlap = _mm_sub_pd(c.diameter, r);
    out.overlap = overlap;
    out.bad_overlap = out.touching & ~_mm_movemask_pd(_mm_cmple_pd(overlap, c.max_overlap));

    // R (w_i + w_j); dv = v_i - v_j.
    const __m128d om_i = _mm_loadh_pd(_mm_load_sd(&ia.om), &ib.om);
    const __m128d om_j = _mm_loadh_pd(_mm_load_sd(&ja.om), &jb.om);
    const __m128d rolling = _mm_mul_pd(c.radius, _mm_add_pd(om_i, om_j));
    const __m128d dva = _mm_sub_pd(_mm_load_pd(&ia.vx), _mm_load_pd(&ja.vx));
    const __m128d dvb = _mm_sub_pd(_mm_load_pd(&ib.vx), _mm_load_pd(&jb.vx));
    const __m128d dvx = lows(dva, dvb), dvz = highs(dva, dvb);
    // v_n = -(dvx nx + dvz nz); v_t = (-dvx) nz + dvz nx + rolling.
    const __m128d vn = neg(_mm_add_pd(_mm_mul_pd(dvx, nx), _mm_mul_pd(dvz, nz)));
    const __m128d vt = _mm_add_pd(_mm_add_pd(_mm_mul_pd(neg(dvx), nz), _mm_mul_pd(dvz, nx)), rolling);

    // evaluate_contact, lane by lane.
    __m128d fn = _mm_sub_pd(_mm_mul_pd(c.kn, overlap), _mm_mul_pd(c.gn, vn));
    if (kNormal == NormalLaw::LinearDashpotNoTension) fn = _mm_max_pd(_mm_setzero_pd(), fn);
    __m128d zeta = _mm_add_pd(_mm_set_pd(zeta_b, zeta_a), _mm_mul_pd(vt, c.dt));
    const __m128d fs = _mm_sub_pd(_mm_mul_pd(c.neg_ks, zeta), _mm_mul_pd(c.gs, vt));
    const __m128d cap = _mm_mul_pd(c.mu, abs(fn));
    const __m128d afs = abs(fs);
    const __m128d sliding = _mm_cmpgt_pd(afs, cap);
    out.sliding = _mm_movemask_pd(sliding);
    const __m128d mag = _mm_min_pd(cap, afs);
    __m128d ft;
    if (kTangential == TangentialLaw::PaperLiteral) {
        // zeta > 0 ? -mag : (zeta < 0 ? mag : 0)
        const __m128d zero = _mm_setzero_pd();
        ft = _mm_or_pd(_mm_and_pd(_mm_cmpgt_pd(zeta, zero), neg(mag)), _mm_and_pd(_mm_cmplt_pd(zeta, zero), mag));
    } else {
        // with_sign_of(mag, fs): flip mag's sign bit unless 0 <= fs.
        ft = _mm_xor_pd(mag, _mm_andnot_pd(_mm_cmple_pd(_mm_setzero_pd(), fs), sign_bit()));
    }
    if (__builtin_expect(out.sliding != 0, 0)) {
        if (kTangential == TangentialLaw::TruncatedSpring) {
            // zcap = cap / k_s; zeta = zeta > zcap ? zcap : (zeta < -zcap ? -zcap : zeta)
            const __m128d zcap = _mm_div_pd(cap, c.ks), neg_zcap = neg(zcap);
            const __m128d cut =
                select(_mm_cmpgt_pd(zeta, zcap), zcap, select(_mm_cmplt_pd(zeta, neg_zcap), neg_zcap, zeta));
            zeta = select(sliding, cut, zeta);
        } else if (kTangential == TangentialLaw::TruncatedSpringDashpot) {
            // zeta = -(F_t + gamma_s v_t) / k_s
            const __m128d cut = _mm_div_pd(neg(_mm_add_pd(ft, _mm_mul_pd(c.gs, vt))), c.ks);
            zeta = select(sliding, cut, zeta);
        }
    }
    out.fn = fn;
    out.ft = ft;
    out.zeta = zeta;
    // ContactFrame::force_x/z: -F_n n_x - F_t n_z, -F_n n_z + F_t n_x.
    const __m128d neg_fn = neg(fn);
    const __m128d fx = _mm_sub_pd(_mm_mul_pd(neg_fn, nx), _mm_mul_pd(ft, nz));
    const __m128d fz = _mm_add_pd(_mm_mul_pd(neg_fn, nz), _mm_mul_pd(ft, nx));
    out.force_a = lows(fx, fz);
    out.force_b = highs(fx, fz);
    out.torque = _mm_mul_pd(c.radius, ft);
    return out;
}

}  // namespace arches::detail

#else
#define ARCHES_PAIR_LANES 0
#endif
