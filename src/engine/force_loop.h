// The force evaluation of one step: every touching candidate pair, then every
// grain near a wall, through the contact law (arches/contact_law.h) and the
// contact kinematics (arches/contact_kinematics.h).
//
// Invariant: the arithmetic, and its order, is that of one plain loop: pairs in
// ascending k (the candidate list's (i, j) order), each grain summing its pair
// forces in that order, then for each listed grain in ascending slot its floor,
// left-wall and right-wall contacts. Contact events (births and deaths) and their
// order numbers are those of a single walk over all candidates in ascending k,
// whatever the split into gap and contact lists, then the walls in the same order
// (the pinned chronology of tests/engine/test_determinism.cpp holds this).
// Pairs are computed two (SSE2) or four (AVX, where the CPU has it) at a time in
// SIMD lanes (pair_lanes.h), monodisperse or polydisperse, each lane the scalar
// arithmetic of its kind, and stored in that order; so the invariant holds
// whichever walk runs.
//
// The events are the caller's: `Events` has
//   begin_contact(int64_t& formed_step, uint64_t& formed_order, int32_t i, int32_t j)
//     a contact is born (its history already reset): number it, count it, report it;
//   end_contact(double& zeta, double& fn, double& ft, uint8_t& sliding, uint64_t order, int32_t i, int32_t j)
//     a contact ends (its touching flag already cleared): clear its history, count, report;
//   overlap_fault(const char* kind, double overlap, int32_t i), [[noreturn]], for an
//     overlap above ForceStep::max_overlap.
// i, j are slots (j may be a wall id).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "arches/contact_kinematics.h"
#include "arches/contact_law.h"
#include "arches/pile.h"
#include "candidate_list.h"
#include "grain_store.h"
#include "pair_lanes.h"

namespace arches::detail {

// What one evaluation reads besides the grains and the candidates.
struct ForceStep {
    ContactLawDef law;
    double radius, diameter;      // [d], of every grain unless polydisperse
    bool polydisperse;            // grains of their own shapes (GrainStore::shape)
    double max_overlap;           // [d]
    double dt;                    // [sqrt(d/g)]
    double box_width;             // L [d]
    double box_z, box_vz;         // the floor's height [d] and velocity [sqrt(gd)], at the evaluation's time
    int64_t sign_mask_min_pairs;  // PileDef::sign_mask_min_pairs
    bool store_forces;            // keep each pair's F_n, F_t (the last step of a Pile::step() call)
};

// What one evaluation writes: the forces and torques of the grains (which start
// at the weight and zero), the pairs' and wall slots' histories, the events. The
// wall pass visits only near_wall[0, near_wall_count), ascending slots.
template <class Events>
struct ForceTarget {
    GrainStore& grains;
    CandidateList& candidates;
    const int32_t* near_wall;
    int32_t near_wall_count;
    Events& events;
    // GrainKernel's sleeping (Pile: nullptr): the pairs of two grains with asleep[]
    // != 0 are not walked. Neither grain moves, so such a pair's force is constant
    // and neither integrates it; the others are walked in the same ascending k.
    const uint8_t* asleep = nullptr;
    // The candidates or the mask changed since the last evaluation with `asleep`:
    // the lists without the sleeping pairs are made again (else the last ones serve).
    bool asleep_changed = true;
};

class ForceLoop {
public:
    // One force evaluation. The law's families are dispatched once here, to a loop
    // compiled for them, so evaluate_contact's family switches fold away inside
    // the pair loop (the coefficients stay run-time values).
    template <class Events>
    void evaluate(const ForceStep& s, const ForceTarget<Events>& t) {
        // Made once per step from the candidate count (PileDef::sign_mask_min_pairs);
        // both choices give the same bits.
        const bool mask = static_cast<int64_t>(t.candidates.live()) >= s.sign_mask_min_pairs;
        if (s.polydisperse)
            with_sign<true>(mask, s, t);
        else
            with_sign<false>(mask, s, t);
    }

    // f(name, group, vector) for every container, for the memory report.
    template <class F>
    void for_each_container(F&& f) const {
        f("born", PileMemoryGroup::Scratch, born_);
        f("died", PileMemoryGroup::Scratch, died_);
        f("walk", PileMemoryGroup::Scratch, walk_);
    }

    // The last evaluation's births and deaths (pair indices k, ascending), and with
    // ForceTarget::asleep its walked contacts of one sleeping and one awake grain:
    // what GrainKernel's wake rules read.
    const std::vector<uint32_t>& born() const { return born_; }
    const std::vector<uint32_t>& died() const { return died_; }
    const std::vector<uint32_t>& boundary() const { return boundary_; }

private:
    // kPoly: each grain's radius and the sum of radii from GrainStore::radius; else
    // every grain's is ForceStep::radius, and the arithmetic is the monodisperse
    // one (R (w_i + w_j), d - r), whose bits the pinned hashes hold.
    template <bool kPoly, class Events>
    void with_sign(bool mask, const ForceStep& s, const ForceTarget<Events>& t) {
        if (mask) {
            if (s.store_forces)
                for_store<kPoly, SignSelect::Mask, true>(s, t);
            else
                for_store<kPoly, SignSelect::Mask, false>(s, t);
        } else {
            if (s.store_forces)
                for_store<kPoly, SignSelect::Branch, true>(s, t);
            else
                for_store<kPoly, SignSelect::Branch, false>(s, t);
        }
    }

    template <bool kPoly, SignSelect kSign, bool kStore, class Events>
    void for_store(const ForceStep& s, const ForceTarget<Events>& t) {
        if (s.law.normal == NormalLaw::LinearDashpotNoTension)
            for_normal<kPoly, kSign, NormalLaw::LinearDashpotNoTension, kStore>(s, t);
        else
            for_normal<kPoly, kSign, NormalLaw::LinearDashpot, kStore>(s, t);
    }

    template <bool kPoly, SignSelect kSign, NormalLaw kNormal, bool kStore, class Events>
    void for_normal(const ForceStep& s, const ForceTarget<Events>& t) {
        switch (s.law.tangential) {
            case TangentialLaw::PaperLiteral:
                return run<kPoly, kSign, kNormal, TangentialLaw::PaperLiteral, kStore>(s, t);
            case TangentialLaw::UntruncatedSignFs:
                return run<kPoly, kSign, kNormal, TangentialLaw::UntruncatedSignFs, kStore>(s, t);
            case TangentialLaw::TruncatedSpring:
                return run<kPoly, kSign, kNormal, TangentialLaw::TruncatedSpring, kStore>(s, t);
            case TangentialLaw::TruncatedSpringDashpot:
                return run<kPoly, kSign, kNormal, TangentialLaw::TruncatedSpringDashpot, kStore>(s, t);
        }
    }

    template <bool kPoly, SignSelect kSign, NormalLaw kNormal, TangentialLaw kTangential, bool kStore, class Events>
    void run(const ForceStep& s, const ForceTarget<Events>& t) {
        // A local copy with compile-time families: after inlining, the coefficients
        // live in registers and the switches disappear.
        ContactLawDef law = s.law;
        law.normal = kNormal;
        law.tangential = kTangential;
        // Raw local pointers: the byte stores into the pair list (sliding,
        // touching) may alias anything, which would otherwise force the compiler
        // to reload the vectors' data pointers after each of them. (Not restrict:
        // the cold paths call the observer, which may read the pile.)
        GrainDyn* const G = t.grains.dyn.data();
        const double R = s.radius, d = s.diameter, d2 = s.diameter * s.diameter, max_ov = s.max_overlap, h = s.dt;
        const double* const RS = t.grains.radius.data();  // each slot's R [d], read only if kPoly
        // The centre distance below which grains i and j touch, squared [d^2].
        auto touch2 = [&](int32_t i, int32_t j) {
            if (!kPoly) return d2;
            const double sum = RS[i] + RS[j];
            return sum * sum;
        };

        Pair* const P = t.candidates.pair_data();
        PairFormation* const PF = t.candidates.formation_data();
        // The force of touching pair k (r2 = dx^2 + dz^2 < d^2) on its two grains; a
        // birth has been handled (history reset) before.
        auto touching_pair = [&](size_t k, int32_t i, int32_t j, double dx, double dz, double r2) {
            Pair& p = P[k];
            const double r = std::sqrt(r2);
            const ContactFrame n = frame_along<Normalise::ByReciprocal>(dx, dz, r);
            const double Ri = kPoly ? RS[i] : R, Rj = kPoly ? RS[j] : R;
            const double overlap = pair_overlap(kPoly ? Ri + Rj : d, r);
            if (__builtin_expect(!(overlap <= max_ov), 0)) t.events.overlap_fault("grain-grain", overlap, i);
            const double rolling = kPoly ? Ri * G[i].om + Rj * G[j].om : R * (G[i].om + G[j].om);
            const ContactKinematics kin = contact_kinematics(n, overlap, G[i].vx - G[j].vx, G[i].vz - G[j].vz, rolling);
            const ContactForces f = evaluate_contact<kSign>(law, kin, p.zeta, h);
            p.zeta = f.zeta;
            p.sliding = f.sliding;
            if (kStore) {
                PF[k].fn = f.normal;
                PF[k].ft = f.tangential;
            }
            const double Fx = n.force_x(f.normal, f.tangential);
            const double Fz = n.force_z(f.normal, f.tangential);
            G[i].fx += Fx;
            G[i].fz += Fz;
            G[j].fx -= Fx;
            G[j].fz -= Fz;
            if (kPoly) {
                G[i].tq += Ri * f.tangential;
                G[j].tq += Rj * f.tangential;
            } else {
                const double torque = R * f.tangential;
                G[i].tq += torque;
                G[j].tq += torque;
            }
        };
        // The pair loop walks the candidates in two lists, the gaps and then the
        // contacts as of the start of the step, instead of all of them with a branch
        // on "touches?": in a moving pile that branch is a coin flip (two thirds of
        // the candidates touch) which the predictor learns only in small piles. In
        // each list the branch that is left, birth or death, is rarely taken.
        //
        // The gaps: is one born? Rarely, so the branch is predicted. A birth's
        // history is reset before the contact walk; its order number and its
        // event wait for emit_pair_events(), which numbers births in ascending k.
        const uint32_t* GI = t.candidates.gaps();
        size_t gaps = t.candidates.gap_count(), contacts = t.candidates.contact_count();
        const uint32_t* CI = t.candidates.contacts();
        if (t.asleep) {
            if (t.asleep_changed || !awake_lists_valid_) skip_sleeping_pairs(P, t.asleep, GI, gaps, CI, contacts);
            GI = awake_gaps_.data();
            gaps = awake_gap_count_;
            CI = awake_contacts_.data();
            contacts = awake_contact_count_;
        }
        born_.clear();
        size_t g = 0;
#if ARCHES_PAIR_LANES
        // Two gaps at a time (pair_lanes.h's pair_offsets: the scalar test per lane).
        const PairLaneConstants<Sse2Lanes> c(law, h, max_ov);
        const EqualRadii<Sse2Lanes> equal(R, d);
        for (; g + 1 < gaps; g += 2) {
            const uint32_t ka = GI[g], kb = GI[g + 1];
            const Pair* const p[2] = {&P[ka], &P[kb]};
            const GrainDyn* const gi[2] = {&G[p[0]->i], &G[p[1]->i]};
            const GrainDyn* const gj[2] = {&G[p[0]->j], &G[p[1]->j]};
            const int born = pair_offsets<Sse2Lanes>(lane_radii<Sse2Lanes, kPoly>(equal, RS, p), gi, gj).touching;
            if (__builtin_expect(born != 0, 0)) {
                if (born & 1) born_.push_back(ka);
                if (born & 2) born_.push_back(kb);
            }
        }
#endif
        for (; g < gaps; ++g) {
            const uint32_t k = GI[g];
            const Pair& p = P[k];
            const double dx = G[p.j].x - G[p.i].x, dz = G[p.j].z - G[p.i].z;
            if (__builtin_expect(dx * dx + dz * dz < touch2(p.i, p.j), 0)) born_.push_back(k);
        }
        // The contacts, with the newborn merged in at their place in k, so every
        // grain sums its forces in ascending k as in the one-pass loop. That a
        // contact dies is rare too. (One code path for both, so the force is
        // inlined once and the law's families fold away.)
        const size_t born_count = born_.size();
        died_.clear();
        // The walk: the contacts, or on a step with births the contacts and the
        // newborn merged in ascending k (disjoint lists), the newborn's history
        // reset first (each pair's reset is read only by its own force).
        const uint32_t* W = CI;
        size_t walk = contacts;
        if (__builtin_expect(born_count > 0, 0)) {
            // The newborn are few (ascending, as the gap walk found them): the runs
            // of contacts between them are block copies, not a merge's compare and
            // branch per contact (6 % of a collapsing field's instructions).
            walk_.resize(contacts + born_count);
            uint32_t* out = walk_.data();
            const uint32_t *from = CI, *const end = CI + contacts;
            for (const uint32_t k : born_) {
                const uint32_t* const at = std::lower_bound(from, end, k);
                out = std::copy(from, at, out);
                *out++ = k;
                from = at;
            }
            std::copy(from, end, out);
            for (const uint32_t k : born_) {
                P[k].touching = 1;
                P[k].zeta = 0.0;
            }
            W = walk_.data();
            walk = walk_.size();
        }
        // One pair by the scalar code: its force, or its death.
        auto one_pair = [&](uint32_t k) {
            const Pair& p = P[k];
            const int32_t i = p.i, j = p.j;
            const double dx = G[j].x - G[i].x, dz = G[j].z - G[i].z;
            const double r2 = dx * dx + dz * dz;
            if (__builtin_expect(r2 < touch2(i, j), 1))  // always, for the newborn
                touching_pair(k, i, j, dx, dz, r2);
            else
                died_.push_back(k);
        };
        size_t u = 0;
#if ARCHES_PAIR_LANES
        {
            // Consecutive pairs of the walk in SIMD lanes (pair_lanes.h: each lane
            // is the scalar arithmetic), then their stores in the scalar order:
            // pair a's fault test, history and forces, then pair b's, and so on.
            // A pair's inputs are positions, velocities and its own spring, which
            // the other pairs' stores do not touch, so this is the scalar loop's
            // arithmetic and order.
            //
            // Two pairs in SSE2 lanes, at walk positions u and u + 1, deaths and
            // faults included.
            auto two_pairs = [&](size_t u2) {
                const uint32_t ka = W[u2], kb = W[u2 + 1];
                Pair &pa = P[ka], &pb = P[kb];
                const Pair* const p[2] = {&pa, &pb};
                GrainDyn* const gi[2] = {&G[pa.i], &G[pb.i]};
                GrainDyn* const gj[2] = {&G[pa.j], &G[pb.j]};
                const double zeta[2] = {pa.zeta, pb.zeta};
                const PairLaneResult<Sse2Lanes> res = pair_lanes<Sse2Lanes, kNormal, kTangential>(
                    c, lane_radii<Sse2Lanes, kPoly>(equal, RS, p), gi, gj, zeta);
                if (__builtin_expect(res.touching == 3 && res.bad_overlap == 0, 1)) {
                    store_lane<Sse2Lanes, kStore>(res, 0, pa, PF[ka], *gi[0], *gj[0]);
                    store_lane<Sse2Lanes, kStore>(res, 1, pb, PF[kb], *gi[1], *gj[1]);
                    return;
                }
                // A death (never a newborn) or a fault: lane by lane in ascending k,
                // the touching lane's fault test and stores, the other's death.
                for (int lane = 0; lane < 2; ++lane) {
                    const uint32_t k = lane == 0 ? ka : kb;
                    if (!(res.touching & (1 << lane))) {
                        died_.push_back(k);
                        continue;
                    }
                    if (res.bad_overlap & (1 << lane))
                        t.events.overlap_fault("grain-grain", Sse2Lanes::lane(res.overlap, lane), P[k].i);
                    store_lane<Sse2Lanes, kStore>(res, lane, P[k], PF[k], *gi[lane], *gj[lane]);
                }
            };
            // Four pairs in AVX lanes where the CPU has AVX, up to a group of four
            // with a death or a fault, which the two-pair walk does.
#if ARCHES_AVX_LANES
            if (avx_lanes_enabled()) {
                for (;;) {
                    u = avx_walk<kPoly, kNormal, kTangential, kStore>(law, h, R, d, max_ov, W, walk, u, P, PF, G, RS);
                    if (u + 4 > walk) break;
                    two_pairs(u);
                    two_pairs(u + 2);
                    u += 4;
                }
            }
#endif
            for (; u + 1 < walk; u += 2) two_pairs(u);
        }
#endif
        for (; u < walk; ++u) one_pair(W[u]);
        if (__builtin_expect(born_count + died_.size() > 0, 0)) {
            emit_pair_events(t);
            awake_lists_valid_ = false;  // the index lists moved
        }

        const double L = s.box_width, zb = s.box_z, vb = s.box_vz;
        uint8_t* const WT = t.grains.wall_touching.data();
        const int32_t* const NW = t.near_wall;
        // Wall slot `slot` (wall `wall_id`, frame `frame`) of grain i: its force, or the
        // end of its contact. Every wall moves with the box, at (0, vb) [sqrt(gd)].
        auto wall = [&](auto frame, int slot, int32_t wall_id, int32_t i, double overlap, WallSlot& w) {
            using Frame = decltype(frame);
            const uint8_t bit = static_cast<uint8_t>(1u << slot);
            if (overlap > 0.0) {
                const double Ri = kPoly ? RS[i] : R;
                const ContactKinematics kin = contact_kinematics(frame, overlap, G[i].vx, G[i].vz - vb, Ri * G[i].om);
                const ContactForces f = wall_contact<kSign>(s, law, t.events, w, WT[i], bit, kin, i, wall_id);
                G[i].fx += Frame::force_x(f.normal, f.tangential);
                G[i].fz += Frame::force_z(f.normal, f.tangential);
                G[i].tq += Ri * f.tangential;
            } else if (WT[i] & bit) {
                WT[i] &= static_cast<uint8_t>(~bit);
                t.events.end_contact(w.zeta, w.fn, w.ft, w.sliding, w.formed_order, i, wall_id);
            }
        };
        for (int32_t w_k = 0; w_k < t.near_wall_count; ++w_k) {
            const int32_t i = NW[w_k];
            const double Ri = kPoly ? RS[i] : R;
            const double ov_floor = floor_overlap(Ri, G[i].z, zb);
            const double ov_left = left_wall_overlap(Ri, G[i].x);
            const double ov_right = right_wall_overlap(Ri, G[i].x, L);
            WallSlot* w = &t.grains.walls[static_cast<size_t>(i) * kWallsPerGrain];
            wall(FloorFrame{}, 0, kFloor, i, ov_floor, w[0]);
            wall(LeftWallFrame{}, 1, kLeftWall, i, ov_left, w[1]);
            wall(RightWallFrame{}, 2, kRightWall, i, ov_right, w[2]);
        }
    }

#if ARCHES_PAIR_LANES
    // The sizes of a group of L::width pairs p[k] for pair_lanes: the pile's
    // (`equal`), or with kPoly each pair's own radii from the radii RS [d] by slot.
    template <class L, bool kPoly>
    static auto lane_radii(const EqualRadii<L>& equal, const double* RS, const Pair* const* p) {
        if constexpr (kPoly) {
            int32_t i[L::width], j[L::width];
            for (int k = 0; k < L::width; ++k) {
                i[k] = p[k]->i;
                j[k] = p[k]->j;
            }
            return PairRadii<L>(RS, i, j);
        } else {
            (void)RS;
            (void)p;
            return equal;
        }
    }

    // The stores of lane `lane` of a walk's result, pair p (formation pf) of grains
    // gi and gj: its spring and sliding flag, its forces (kStore), and its force and
    // torques added to its grains, in the scalar touching_pair's order.
    template <class L, bool kStore>
    static void store_lane(const PairLaneResult<L>& res, int lane, Pair& p, PairFormation& pf, GrainDyn& gi,
                           GrainDyn& gj) {
        p.zeta = L::lane(res.zeta, lane);
        p.sliding = static_cast<uint8_t>((res.sliding >> lane) & 1);
        if (kStore) {
            pf.fn = L::lane(res.fn, lane);
            pf.ft = L::lane(res.ft, lane);
        }
        const __m128d F = L::force(res.fx, res.fz, lane);  // (F_x, F_z)
        _mm_storeu_pd(&gi.fx, _mm_add_pd(_mm_loadu_pd(&gi.fx), F));
        _mm_storeu_pd(&gj.fx, _mm_sub_pd(_mm_loadu_pd(&gj.fx), F));
        gi.tq += L::lane(res.torque_i, lane);
        gj.tq += L::lane(res.torque_j, lane);
    }

#if ARCHES_AVX_LANES
    // The contact walk from position u, four pairs at a time in AVX lanes, while
    // all four of a group touch and none faults; returns where it stopped: at a
    // group the caller's two-pair walk does (a death or a fault), or with fewer
    // than four pairs left. Only where avx_lanes_enabled(). [[gnu::flatten]]
    // inlines the lane-generic code into this AVX function.
    // kPoly: each pair's radii from the radii RS [d] by slot (else unread).
    template <bool kPoly, NormalLaw kNormal, TangentialLaw kTangential, bool kStore>
    [[gnu::target("avx"), gnu::flatten, gnu::noinline]] static size_t avx_walk(
        const ContactLawDef& law, double h, double R, double d, double max_ov, const uint32_t* W, size_t walk,
        size_t u, Pair* P, PairFormation* PF, GrainDyn* G, const double* RS) {
        const PairLaneConstants<AvxLanes> c(law, h, max_ov);
        const EqualRadii<AvxLanes> equal(R, d);
        for (; u + 4 <= walk; u += 4) {
            const uint32_t k0 = W[u], k1 = W[u + 1], k2 = W[u + 2], k3 = W[u + 3];
            Pair &p0 = P[k0], &p1 = P[k1], &p2 = P[k2], &p3 = P[k3];
            const Pair* const p[4] = {&p0, &p1, &p2, &p3};
            GrainDyn* const gi[4] = {&G[p0.i], &G[p1.i], &G[p2.i], &G[p3.i]};
            GrainDyn* const gj[4] = {&G[p0.j], &G[p1.j], &G[p2.j], &G[p3.j]};
            const double zeta[4] = {p0.zeta, p1.zeta, p2.zeta, p3.zeta};
            const PairLaneResult<AvxLanes> res = pair_lanes<AvxLanes, kNormal, kTangential>(
                c, lane_radii<AvxLanes, kPoly>(equal, RS, p), gi, gj, zeta);
            if (__builtin_expect(res.touching != 15 || res.bad_overlap != 0, 0)) break;
            store_lane<AvxLanes, kStore>(res, 0, p0, PF[k0], *gi[0], *gj[0]);
            store_lane<AvxLanes, kStore>(res, 1, p1, PF[k1], *gi[1], *gj[1]);
            store_lane<AvxLanes, kStore>(res, 2, p2, PF[k2], *gi[2], *gj[2]);
            store_lane<AvxLanes, kStore>(res, 3, p3, PF[k3], *gi[3], *gj[3]);
        }
        return u;
    }
#endif  // ARCHES_AVX_LANES
#endif  // ARCHES_PAIR_LANES

    // After a pair loop with births or deaths: their bookkeeping and events in
    // ascending k, interleaved, births numbered in that order. Then the newborn
    // move from the gap list to the contact list and the dead back, by merges of the
    // index lists (no pass over the pairs).
    template <class Events>
    [[gnu::noinline]] void emit_pair_events(const ForceTarget<Events>& t) {
        Pair* const P = t.candidates.pair_data();
        PairFormation* const PF = t.candidates.formation_data();
        size_t b = 0, e = 0;
        while (b < born_.size() || e < died_.size()) {
            if (e == died_.size() || (b < born_.size() && born_[b] < died_[e])) {
                const uint32_t k = born_[b++];
                t.events.begin_contact(PF[k].formed_step, PF[k].formed_order, P[k].i, P[k].j);
            } else {
                // A grain-grain contact ends (history cleared, chronology, observer).
                const uint32_t k = died_[e++];
                P[k].touching = 0;
                t.events.end_contact(P[k].zeta, PF[k].fn, PF[k].ft, P[k].sliding, PF[k].formed_order, P[k].i, P[k].j);
            }
        }
        t.candidates.move_events(born_, died_);
    }

    template <SignSelect kSign, class Events>
    static ContactForces wall_contact(const ForceStep& s, const ContactLawDef& law, Events& events, WallSlot& w,
                                      uint8_t& touching_bits, uint8_t bit, const ContactKinematics& kin, int32_t i,
                                      int32_t wall) {
        if (__builtin_expect(!(kin.overlap <= s.max_overlap), 0)) events.overlap_fault("grain-wall", kin.overlap, i);
        if (!(touching_bits & bit)) {
            touching_bits |= bit;
            w.zeta = 0.0;
            events.begin_contact(w.formed_step, w.formed_order, i, wall);
        }
        const ContactForces f = evaluate_contact<kSign>(law, kin, w.zeta, s.dt);
        w.zeta = f.zeta;
        w.fn = f.normal;
        w.ft = f.tangential;
        w.sliding = f.sliding;
        return f;
    }

    // With ForceTarget::asleep: the gap and contact lists without the pairs of two
    // sleeping grains (subsequences, so ascending k), and the boundary() contacts.
    // A pass over the lists, a load of each pair's grains and two mask bytes, made
    // only when the candidates, the index lists or the mask changed: a sleeping
    // pile reuses its lists from step to step.
    [[gnu::noinline]] void skip_sleeping_pairs(const Pair* P, const uint8_t* asleep, const uint32_t* gaps,
                                               size_t gap_count, const uint32_t* contacts, size_t contact_count) {
        awake_gaps_.resize(gap_count);
        awake_contacts_.resize(contact_count);
        boundary_.clear();
        size_t n = 0;
        for (size_t g = 0; g < gap_count; ++g) {
            const uint32_t k = gaps[g];
            awake_gaps_[n] = k;
            n += (asleep[P[k].i] & asleep[P[k].j]) ? 0 : 1;
        }
        awake_gap_count_ = n;
        n = 0;
        for (size_t c = 0; c < contact_count; ++c) {
            const uint32_t k = contacts[c];
            const uint8_t a = asleep[P[k].i], b = asleep[P[k].j];
            awake_contacts_[n] = k;
            n += (a & b) ? 0 : 1;
            if (__builtin_expect(a != b, 0)) boundary_.push_back(k);
        }
        awake_contact_count_ = n;
        awake_lists_valid_ = true;
    }

    std::vector<uint32_t> born_, died_;  // scratch of one pair loop, ascending k
    // skip_sleeping_pairs' (not in the memory report: Pile never fills them).
    std::vector<uint32_t> awake_gaps_, awake_contacts_, boundary_;
    size_t awake_gap_count_ = 0, awake_contact_count_ = 0;
    bool awake_lists_valid_ = false;
    std::vector<uint32_t> walk_;         // contacts and newborn merged, on a step with births
};

}  // namespace arches::detail
