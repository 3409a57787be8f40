// Internal to the engine: the pile's state and its hot loop, shared by
// pile.cpp (integration, contact loop, grain set-up) and pile_snapshot.cpp
// (read-only snapshots, statistics, hash, save/restore). See pile.cpp for the
// step's structure and the fixed event order. The per-grain columns are the
// grain store's (grain_store.h), the candidate pairs the candidate list's
// (candidate_list.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "arches/errors.h"
#include "arches/pile.h"
#include "broadphase.h"
#include "candidate_list.h"
#include "force_loop.h"
#include "grain_store.h"
#include "integrator.h"

namespace arches {

struct Pile::Impl {
    using Pair = detail::Pair;
    using PairFormation = detail::PairFormation;
    using WallSlot = detail::WallSlot;
    using StayBox = detail::StayBox;
    using GrainDyn = detail::GrainDyn;
    static constexpr int kWallsPerGrain = detail::kWallsPerGrain;
    PileDef def;
    double radius, diameter, inv_mass, inv_inertia, dt;  // radius .. inv_inertia: the pile's grain's (PileDef)
    detail::GrainShape default_shape;  // shape_of(PileDef::grain_diameter, PileDef::grain_mass)
    // Some grain's shape differs from default_shape: the force loop and the
    // integrator read every grain's own (GrainStore::shape). Never cleared.
    bool polydisperse = false;
    double largest_radius;  // over the grains (radius while there are none) [d]
    double smallest_mass;   // over the grains (grain_mass while there are none), for the dt check [m]
    int64_t step = 0;
    uint64_t next_order = 0;
    int64_t births = 0, deaths = 0;
    BoxPulse pulse;
    BoxKinematics box{0.0, 0.0};

    // Grains are stored in slots; the grain store and the pair list are indexed by
    // slot, the API by grain index (see reorder()).
    detail::GrainStore grains;
    // Slots the wall pass must visit this step, ascending: those touching a wall or
    // within detail::kStayMargin of one, found by advance() while it has the grain in
    // cache. Every other grain is skipped, so the wall pass does not stream the
    // whole grain array (at N = 32768 that is 2 MB, twice the L2). Scratch: rebuilt
    // each step, never saved.
    std::vector<int32_t> near_wall;
    int32_t near_wall_count = 0;
    detail::Broadphase broadphase;
    detail::CandidateList candidates;
    detail::ForceLoop force_loop;
    // Grains re-inserted into the broadphase since the last update_pairs().
    std::vector<detail::MovedGrain> moved;
    bool broadphase_dirty = false;
#ifdef ARCHES_PROFILE_STEP
    // Build with -DARCHES_PROFILE_STEP=ON for the per-phase cycle counts (candidate
    // list update and force loop, per step) that tools/perf/tap_phase_profile.cpp
    // reports; never in a normal build, so it cannot change a normal build's bits.
    uint64_t prof_update_cycles = 0, prof_force_cycles = 0, prof_updates = 0, prof_steps = 0;
    ~Impl() { std::fprintf(stderr, "PROFILE N=%d steps %llu updates %llu update cycles/step %.0f force cycles/step %.0f\n", n(), (unsigned long long)prof_steps, (unsigned long long)prof_updates, prof_steps ? double(prof_update_cycles) / prof_steps : 0.0, prof_steps ? double(prof_force_cycles) / prof_steps : 0.0); }
#endif
    ContactObserver* observer = nullptr;

    explicit Impl(const PileDef& d) : def(d) {
        validate(def);
        diameter = def.grain_diameter;
        radius = 0.5 * diameter;
        inv_mass = 1.0 / def.grain_mass;
        inv_inertia = 1.0 / (def.grain_mass * diameter * diameter / 8.0);
        dt = def.time_step;
        default_shape = detail::shape_of(diameter, def.grain_mass);
        largest_radius = radius;
        smallest_mass = def.grain_mass;
    }

    // Slot `slot` gets `shape`; the pile turns polydisperse if it is not the default.
    void set_shape(int32_t slot, const detail::GrainShape& shape) {
        grains.set_shape(slot, shape);
        if (!(shape == default_shape)) polydisperse = true;
        largest_radius = std::max(largest_radius, shape.radius);
        smallest_mass = std::min(smallest_mass, shape.mass);
    }

    int32_t n() const { return grains.size(); }

    // Every grain's diameter [d] and mass [m], by grain index.
    std::vector<double> diameters_in_grain_order() const {
        std::vector<double> out;
        out.reserve(grains.shape.size());
        for (const int32_t k : grains.slot_of) out.push_back(2.0 * grains.shape[k].radius);
        return out;
    }
    std::vector<double> masses_in_grain_order() const {
        std::vector<double> out;
        out.reserve(grains.shape.size());
        for (const int32_t k : grains.slot_of) out.push_back(grains.shape[k].mass);
        return out;
    }
    // Candidate pairs (entries of the candidate list that are not holes).
    size_t live_pairs() const { return candidates.live(); }

    double time() const { return static_cast<double>(step) * dt; }

    // Slots i, j (j may be a wall id) as grain indices, the lower one first.
    void public_pair(int32_t& i, int32_t& j) const {
        i = grains.id_of[i];
        if (j >= 0) {
            j = grains.id_of[j];
            if (j < i) std::swap(i, j);
        }
    }

    void notify(ContactEvent::Kind kind, uint64_t order, int32_t i, int32_t j) {
        if (!observer) return;
        public_pair(i, j);
        observer->on_contact_event({kind, step, order, i, j});
    }

    // `slot` is a storage slot; the message names the grain index.
    [[noreturn]] void fault(const std::string& what, int32_t slot) const {
        std::ostringstream os;
        os << "simulation blew up at step " << step << " (t = " << time() << "): " << what;
        if (slot >= 0 && slot < n())
            os << " at grain " << grains.id_of[slot] << " (x = " << grains.dyn[slot].x << ", z = " << grains.dyn[slot].z
               << ")";
        throw SimulationFault(os.str());
    }

    // Spatial re-sort (PileDef::reorder_interval). A pile deposited at random has
    // its neighbours at random indices, so each pair's G[j] is a random access
    // (27% more L1 misses at N = 8192; +15% speed there, none at 2048, measured in
    // docs/performance.md). Sorting the slots by (row, column) of one-diameter cells
    // puts a grain's neighbours within a few rows' worth of slots. The new order
    // depends only on positions and grain indices, never on the previous order.
    // Nothing but storage moves: the broadphase is rebuilt from the same anchors,
    // so it has the same fat boxes and hence the same candidate pairs, and each
    // pair keeps its history (the law is symmetric in i and j, see
    // contact_state()). What changes is the order of the force sums.
    void reorder() {
        const int32_t N = n();
        struct Key {
            int64_t row, col;
            int32_t id, slot;
        };
        std::vector<Key> keys(static_cast<size_t>(N));
        for (int32_t k = 0; k < N; ++k)
            keys[k] = {static_cast<int64_t>(std::floor(grains.dyn[k].z / diameter)),
                       static_cast<int64_t>(std::floor(grains.dyn[k].x / diameter)), grains.id_of[k], k};
        std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
            if (a.row != b.row) return a.row < b.row;
            if (a.col != b.col) return a.col < b.col;
            return a.id < b.id;
        });
        bool same = true;
        for (int32_t k = 0; k < N && same; ++k) same = keys[k].slot == k;
        if (same) return;
        std::vector<int32_t> from(static_cast<size_t>(N));  // new slot -> old slot
        for (int32_t k = 0; k < N; ++k) from[k] = keys[k].slot;
        permute_slots(from);
    }

    // Moves the grain in old slot from[k] to slot k, everything with it.
    void permute_slots(const std::vector<int32_t>& from) {
        const int32_t N = n();
        std::vector<int32_t> to(static_cast<size_t>(N));  // old slot -> new slot
        for (int32_t k = 0; k < N; ++k) to[from[k]] = k;
        grains.permute(from);

        std::vector<detail::FloatBox> anchors(static_cast<size_t>(N));
        for (int32_t k = 0; k < N; ++k) anchors[k] = broadphase.anchor(from[k]);
        broadphase.clear();
        for (const detail::FloatBox& a : anchors) broadphase.add(a);

        // Touching pairs carry their history; update_pairs() adds the rest of the
        // candidates (every pair is new to the rebuilt tree).
        candidates.relabel(to);
        moved.clear();
        update_pairs();
    }

    // The candidate list after the broadphase re-inserted the `moved` grains
    // (CandidateList::update()).
    void update_pairs() {
        candidates.update(broadphase, moved, n());
        moved.clear();
        broadphase_dirty = false;
    }

    // One force evaluation (force_loop.h), at the box's position after the drift.
    // `store_forces`: keep each pair's F_n, F_t (the last step of a step() call).
    void compute_forces(bool store_forces) {
        const detail::ForceStep s{def.contact_law, radius, diameter, polydisperse, def.max_overlap, dt, def.box_width,
                                  box.z, box.vz, def.sign_mask_min_pairs, store_forces};
        force_loop.evaluate(s, detail::ForceTarget<Impl>{grains, candidates, near_wall.data(), near_wall_count, *this});
    }

    [[noreturn, gnu::noinline, gnu::cold]] void overlap_fault(const char* kind, double overlap, int32_t i) const {
        fault(std::string(kind) + " overlap " + format_value(overlap), i);
    }

    // A contact is born (the caller has reset its history): its step, its order
    // number, the count and the event. The twin of end_contact().
    void begin_contact(int64_t& formed_step, uint64_t& formed_order, int32_t i, int32_t j) {
        formed_step = step;
        formed_order = next_order++;
        ++births;
        notify(ContactEvent::Kind::Begin, formed_order, i, j);
    }

    // Cold path: a contact ends (the caller has cleared its touching flag).
    [[gnu::noinline]] void end_contact(double& zeta, double& fn, double& ft, uint8_t& sliding, uint64_t order,
                                       int32_t i, int32_t j) {
        sliding = 0;
        zeta = 0.0;
        fn = 0.0;
        ft = 0.0;
        ++deaths;
        notify(ContactEvent::Kind::End, order, i, j);
    }

    void refresh_stay(int32_t i) {
        const detail::FloatBox& f = broadphase.fat(i);
        const double radius = grains.shape[i].radius;
        grains.stay[i] = {f.lo_x + radius + detail::kStayMargin, f.lo_z + radius + detail::kStayMargin,
                          f.hi_x - radius - detail::kStayMargin, f.hi_z - radius - detail::kStayMargin};
    }

    // One step (integrator.h): the kicks and the drift, then the candidate list and
    // the force evaluation. kPendingKick: the second half kick of the previous step
    // is still to do. `last`: the last step of a Pile::step() call (it stores the
    // pair forces).
    template <bool kPendingKick>
    void advance(bool last) {
        // At the start of the step, so the re-sort is a function of the step
        // number alone: how the caller splits step() calls does not matter.
        if (def.reorder_interval > 0 && step % def.reorder_interval == 0) reorder();
        // The box where the coming force evaluation sees it (the same bits as time()
        // after ++step).
        const BoxKinematics next_box = pulse.at(static_cast<double>(step + 1) * dt);
        // The drift pass also does the two per-grain jobs of the force evaluation, so
        // that it and the wall pass do not each stream the grain array again: it
        // resets the force to the weight and the torque to zero, and it lists the
        // grains the wall pass must visit (near_wall). A grain that touched no wall and
        // is clear of all three by detail::kStayMargin cannot overlap one (this
        // implies the wall pass's exact tests all fail); NaN positions are listed, and
        // fault there or in check_broadphase().
        detail::DriftStep drift;
        drift.dt = dt;
        drift.inv_mass = inv_mass;
        drift.inv_inertia = inv_inertia;
        drift.weight_x = def.gravity_x * def.grain_mass;
        drift.weight_z = def.gravity_z * def.grain_mass;
        drift.gravity_x = def.gravity_x;
        drift.gravity_z = def.gravity_z;
        // With the largest radius: a smaller grain is listed a little early, and the
        // wall pass's exact tests (its own radius) decide.
        drift.floor_clear = next_box.z + largest_radius + detail::kStayMargin;
        drift.left_clear = largest_radius + detail::kStayMargin;
        drift.right_clear = def.box_width - largest_radius - detail::kStayMargin;
        near_wall.resize(static_cast<size_t>(n()));
        auto left_stay_box = [this](int32_t i) { check_broadphase(i); };
        near_wall_count =
            polydisperse
                ? detail::kick_and_drift<kPendingKick, true>(grains, drift, near_wall.data(), left_stay_box)
                : detail::kick_and_drift<kPendingKick, false>(grains, drift, near_wall.data(), left_stay_box);
        ++step;
        box = next_box;
#ifdef ARCHES_PROFILE_STEP
        if (broadphase_dirty) {
            const uint64_t t0 = __builtin_ia32_rdtsc();
            update_pairs();
            prof_update_cycles += __builtin_ia32_rdtsc() - t0;
            ++prof_updates;
        }
        const uint64_t t1 = __builtin_ia32_rdtsc();
        compute_forces(last);
        prof_force_cycles += __builtin_ia32_rdtsc() - t1;
        ++prof_steps;
#else
        if (broadphase_dirty) update_pairs();
        compute_forces(last);
#endif
    }

    void finish_kick() {
        if (polydisperse)
            detail::finish_kick<true>(grains, dt, inv_mass, inv_inertia);
        else
            detail::finish_kick<false>(grains, dt, inv_mass, inv_inertia);
    }

    // Exact test: re-insert grain i when its tight float box left its fat box.
    [[gnu::noinline]] void check_broadphase(int32_t i) {
        if (!(std::fabs(grains.dyn[i].x) < 1e12 && std::fabs(grains.dyn[i].z) < 1e12)) fault("non-finite position", i);
        const detail::FloatBox tight = detail::tight_box(grains.dyn[i].x, grains.dyn[i].z, grains.shape[i].radius);
        if (!detail::contains(broadphase.fat(i), tight)) {
            moved.push_back({i, broadphase.fat(i)});
            broadphase.move(i, tight);
            refresh_stay(i);
            broadphase_dirty = true;
        }
    }

    // Slots i, j (or a wall id). The contact is reported from the grain with the
    // lower index, as in an engine that never re-sorts: the pair loop computes it
    // from the lower slot, but every force it gives is exactly symmetric (swapping
    // i and j negates dx, dz, the relative velocity and n exactly, so F_n, F_t, zeta
    // and the torque are the same bits).
    ContactState contact_state(int32_t i, int32_t j, double zeta, double fn, double ft, bool sliding,
                               int64_t formed_step, uint64_t formed_order) const {
        if (j >= 0 && grains.id_of[j] < grains.id_of[i]) std::swap(i, j);
        ContactState c{};
        c.i = grains.id_of[i];
        c.j = j >= 0 ? grains.id_of[j] : j;
        const GrainDyn& a = grains.dyn[i];
        // In a monodisperse pile R_i = d/2 exactly, so R_i + R_j is d's bits.
        const double radius = grains.shape[i].radius;
        double nx, nz, overlap;
        if (j >= 0) {
            const double dx = grains.dyn[j].x - a.x, dz = grains.dyn[j].z - a.z;
            const double r = std::sqrt(dx * dx + dz * dz);
            const ContactFrame n = frame_along<Normalise::ByDivision>(dx, dz, r);
            nx = n.nx;
            nz = n.nz;
            overlap = pair_overlap(radius + grains.shape[j].radius, r);
        } else if (j == kFloor) {
            nx = FloorFrame::nx;
            nz = FloorFrame::nz;
            overlap = floor_overlap(radius, a.z, box.z);
        } else if (j == kLeftWall) {
            nx = LeftWallFrame::nx;
            nz = LeftWallFrame::nz;
            overlap = left_wall_overlap(radius, a.x);
        } else {
            nx = RightWallFrame::nx;
            nz = RightWallFrame::nz;
            overlap = right_wall_overlap(radius, a.x, def.box_width);
        }
        c.nx = nx;
        c.nz = nz;
        c.overlap = overlap;
        const ContactPoint point = contact_point(a.x, a.z, radius, overlap, nx, nz);
        c.px = point.x;
        c.pz = point.z;
        c.zeta = zeta;
        c.normal_force = fn;
        c.tangential_force = ft;
        c.sliding = sliding;
        c.formed_step = formed_step;
        c.formed_order = formed_order;
        return c;
    }

    template <typename F>
    void for_each_contact(F&& f) const {
        const std::vector<Pair>& pairs = candidates.pairs();
        const std::vector<PairFormation>& formation = candidates.formation();
        for (size_t k = 0; k < pairs.size(); ++k) {
            const Pair& p = pairs[k];
            if (p.touching)
                f(contact_state(p.i, p.j, p.zeta, formation[k].fn, formation[k].ft, p.sliding, formation[k].formed_step,
                                formation[k].formed_order));
        }
        for (int32_t i = 0; i < n(); ++i)
            for (int k = 0; k < kWallsPerGrain; ++k) {
                const WallSlot& w = grains.walls[static_cast<size_t>(i) * kWallsPerGrain + k];
                if ((grains.wall_touching[i] >> k) & 1u)
                    f(contact_state(i, detail::kWallIds[k], w.zeta, w.fn, w.ft, w.sliding, w.formed_step, w.formed_order));
            }
    }
};

}  // namespace arches
