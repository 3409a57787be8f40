// The velocity-Verlet integrator of the pile's grains (pile.cpp has the scheme):
// the half kicks and the drift of every grain, in an SSE2 and a scalar path.
//
// Invariant: both paths perform, grain by grain, the same IEEE operations in the
// same order (the SSE2 path does the x and z components of one operation in two
// lanes at once), so they give the same bits; -ffp-contract=off keeps the compiler
// from fusing them. The second half kick of step n and the first of step n+1 use
// the same forces and run back to back on each grain in one pass (the same two
// additions, in the same order, as two passes); finish_kick() ends a run of steps,
// so that between Pile::step() calls the velocities are full-step values.
#pragma once

#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "grain_store.h"

namespace arches::detail {

// What one kick-and-drift pass needs besides the grains.
struct DriftStep {
    double dt;                     // [sqrt(d/g)]
    double inv_mass, inv_inertia;  // 1/m [1/m], 1/I [1/(m d^2)], of every grain unless kPoly
    double weight_x, weight_z;     // the force each grain's next evaluation starts from [mg], unless kPoly
    double gravity_x, gravity_z;   // [g]; with kPoly grain i's weight is gravity * m_i
    // A grain that touches no wall and has floor_clear < z, left_clear < x <
    // right_clear [d] cannot overlap a wall in the coming evaluation.
    double floor_clear, left_clear, right_clear;
};

// One pass over every grain: the pending second half kick of the last step (if
// kPendingKick), the first half kick of this one, the drift of x, z and theta,
// then the force reset to the weight and the torque to zero (after the kicks used
// them). It calls left_stay_box(i) for every grain whose centre left its stay box
// (a NaN position included), and writes the grains the wall pass must visit (not
// clear of the walls as DriftStep says, or touching one) to near_wall, ascending;
// it returns their count. near_wall has room for every grain. kPoly: each grain's
// 1/m, 1/I and weight from GrainStore::shape (the same operations per grain).
// kOnly (GrainKernel's sleeping; Pile never): only the grains only[0, only_count),
// ascending (the awake ones), are visited, each with the same operations; the
// others are not touched.
template <bool kPendingKick, bool kPoly, bool kOnly = false, class LeftStayBox>
inline int32_t kick_and_drift(GrainStore& grains, const DriftStep& s, int32_t* near_wall, LeftStayBox&& left_stay_box,
                              const int32_t* only = nullptr, int32_t only_count = 0) {
    const int32_t N = kOnly ? only_count : grains.size();
    const double h = 0.5 * s.dt, full = s.dt;
    const double im = s.inv_mass, ii = s.inv_inertia;
    const double gx = s.weight_x, gz = s.weight_z;
    const double floor_clear = s.floor_clear, left_clear = s.left_clear, right_clear = s.right_clear;
    int32_t* const NW = near_wall;
    int32_t listed = 0;
    const uint8_t* const WT = grains.wall_touching.data();
    GrainDyn* const G = grains.dyn.data();
    double* const TH = grains.theta.data();
    const StayBox* const S = grains.stay.data();
    const GrainShape* const SH = grains.shape.data();
#if defined(__SSE2__)
    // The same operations on the (x, z), (vx, vz) and (fx, fz) pairs, two lanes at
    // a time: each lane is the scalar loop's IEEE operation, so the same bits.
    const __m128d im2 = _mm_set1_pd(im), h2 = _mm_set1_pd(h), full2 = _mm_set1_pd(full);
    const __m128d weight = _mm_set_pd(gz, gx), clear_lo = _mm_set_pd(floor_clear, left_clear);
    for (int32_t n = 0; n < N; ++n) {
        const int32_t i = kOnly ? only[n] : n;
        GrainDyn& a = G[i];
        const __m128d k =
            _mm_mul_pd(_mm_mul_pd(_mm_loadu_pd(&a.fx), kPoly ? _mm_set1_pd(SH[i].inv_mass) : im2), h2);
        const double kw = a.tq * (kPoly ? SH[i].inv_inertia : ii) * h;
        _mm_storeu_pd(&a.fx, kPoly ? _mm_set_pd(s.gravity_z * SH[i].mass, s.gravity_x * SH[i].mass) : weight);
        a.tq = 0.0;
        __m128d v = _mm_loadu_pd(&a.vx);
        if (kPendingKick) {
            v = _mm_add_pd(v, k);
            a.om += kw;
        }
        v = _mm_add_pd(v, k);
        a.om += kw;
        _mm_storeu_pd(&a.vx, v);
        const __m128d x = _mm_add_pd(_mm_loadu_pd(&a.x), _mm_mul_pd(v, full2));
        _mm_storeu_pd(&a.x, x);
        TH[i] += a.om * full;
        // lo <= (x, z) <= hi in both lanes; false for NaN, which takes the exact test.
        const __m128d inside =
            _mm_and_pd(_mm_cmpge_pd(x, _mm_loadu_pd(&S[i].lo_x)), _mm_cmple_pd(x, _mm_loadu_pd(&S[i].hi_x)));
        if (_mm_movemask_pd(inside) != 3) left_stay_box(i);
        const bool clear =
            (WT[i] == 0) & (_mm_movemask_pd(_mm_cmpgt_pd(x, clear_lo)) == 3) & (_mm_cvtsd_f64(x) < right_clear);
        NW[listed] = i;
        listed += clear ? 0 : 1;
    }
#else
    for (int32_t n = 0; n < N; ++n) {
        const int32_t i = kOnly ? only[n] : n;
        GrainDyn& a = G[i];
        const double mi = kPoly ? SH[i].inv_mass : im, iii = kPoly ? SH[i].inv_inertia : ii;
        const double kx = a.fx * mi * h, kz = a.fz * mi * h, kw = a.tq * iii * h;
        a.fx = kPoly ? s.gravity_x * SH[i].mass : gx;
        a.fz = kPoly ? s.gravity_z * SH[i].mass : gz;
        a.tq = 0.0;
        if (kPendingKick) {
            a.vx += kx;
            a.vz += kz;
            a.om += kw;
        }
        a.vx += kx;
        a.vz += kz;
        a.om += kw;
        a.x += a.vx * full;
        a.z += a.vz * full;
        TH[i] += a.om * full;
        // Written so that NaN also takes the exact test (and faults there).
        if (!(a.x >= S[i].lo_x && a.z >= S[i].lo_z && a.x <= S[i].hi_x && a.z <= S[i].hi_z)) left_stay_box(i);
        // Without a branch: in a pile a tenth of the grains are listed, at random.
        const bool clear = (WT[i] == 0) & (a.z > floor_clear) & (a.x > left_clear) & (a.x < right_clear);
        NW[listed] = i;
        listed += clear ? 0 : 1;
    }
#endif
    return listed;
}

// The second half kick of the last step, with the forces of its evaluation.
// kOnly: the grains only[0, only_count) alone (kick_and_drift's).
template <bool kPoly, bool kOnly = false>
inline void finish_kick(GrainStore& grains, double dt, double inv_mass, double inv_inertia,
                        const int32_t* only = nullptr, int32_t only_count = 0) {
    const double h = 0.5 * dt;
    const int32_t N = kOnly ? only_count : grains.size();
    GrainDyn* const G = grains.dyn.data();
    const GrainShape* const SH = grains.shape.data();
    for (int32_t n = 0; n < N; ++n) {
        const int32_t i = kOnly ? only[n] : n;
        GrainDyn& a = G[i];
        const double im = kPoly ? SH[i].inv_mass : inv_mass, ii = kPoly ? SH[i].inv_inertia : inv_inertia;
        a.vx += a.fx * im * h;
        a.vz += a.fz * im * h;
        a.om += a.tq * ii * h;
    }
}

}  // namespace arches::detail
