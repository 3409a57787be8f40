// The pile's per-grain state, one column (std::vector) per field, every column
// indexed by storage slot.
//
// Invariant: with N = size(), every column listed by for_each_column() holds
// N * stride elements (stride 1, or kWallsPerGrain for the wall slots), slot k's
// elements being [k * stride, (k + 1) * stride); id_of is a permutation of
// 0..N-1 (slot -> grain index) and slot_of its inverse (grain index -> slot).
//
// A new per-grain field is one line in for_each_column(): add(), permute(),
// reset() (the restore) and the memory accounting (pile_memory.cpp) all walk the
// columns there. Its value after add() and reset() is the element's default; a
// field that must survive save/restore also needs its column in PileState.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "arches/grain_records.h"
#include "arches/pile.h"
#include "arches/pile_memory.h"

namespace arches::detail {

// History of one grain-wall contact. Whether it is touching lives in the grain's
// wall bit mask (GrainStore::wall_touching), which the wall pass reads for every
// grain without touching these 48-byte slots.
struct WallSlot {
    double zeta = 0.0, fn = 0.0, ft = 0.0;  // [d], [mg], [mg]
    int64_t formed_step = 0;
    uint64_t formed_order = 0;
    uint8_t sliding = 0;
};

// Region in which a grain's centre may move without its tight box leaving its fat
// box, shrunk by kStayMargin so that "inside" here implies the exact float test
// passes; only grains outside it take the exact test (which alone decides).
struct StayBox {
    double lo_x, lo_z, hi_x, hi_z;  // [d]
};
constexpr double kStayMargin = 1.0e-6;  // [d], far above double rounding at these coordinates

constexpr int kWallsPerGrain = 3;  // floor, left, right
constexpr int32_t kWallIds[kWallsPerGrain] = {kFloor, kLeftWall, kRightWall};
inline int wall_slot_of(int32_t wall_id) { return wall_id == kFloor ? 0 : (wall_id == kLeftWall ? 1 : 2); }

// What for_each_column() tells its visitor about a column besides the vector.
struct GrainColumn {
    const char* name;       // as the memory report names it
    size_t stride;          // elements per slot
    PileMemoryGroup group;  // for the memory report
};

struct GrainStore {
    std::vector<GrainDyn> dyn;
    std::vector<double> theta;           // [rad], never read by the force loop
    std::vector<WallSlot> walls;         // kWallsPerGrain per slot, in the order of kWallIds
    std::vector<uint8_t> wall_touching;  // bit k set while wall slot k touches
    std::vector<StayBox> stay;           // see StayBox
    std::vector<GrainShape> shape;       // see GrainShape
    // R [d], = shape[k].radius (set_shape below writes both): the polydisperse
    // force loop's radii, 8 bytes a slot, so its lanes gather each with one scaled
    // load of the pair's index instead of the address of a 32-byte shape.
    std::vector<double> radius;
    std::vector<int32_t> id_of;          // slot -> grain index
    std::vector<int32_t> slot_of;        // grain index -> slot: the inverse of id_of, not a slot column

    // A slot's shape and its radius column together: the polydisperse lanes read the
    // column, everything else the shape, so they must never disagree.
    void set_shape(int32_t slot, const GrainShape& g) {
        shape[static_cast<size_t>(slot)] = g;
        radius[static_cast<size_t>(slot)] = g.radius;
    }

    // f(const GrainColumn&, std::vector<T>&) for every slot column.
    template <class F>
    void for_each_column(F&& f) {
        visit(*this, f);
    }
    template <class F>
    void for_each_column(F&& f) const {
        visit(*this, f);
    }

    int32_t size() const { return static_cast<int32_t>(dyn.size()); }

    // A grain at the new last slot, with grain index = slot and every field at its
    // default; returns the slot.
    int32_t add() {
        const int32_t slot = size();
        for_each_column([](const GrainColumn& c, auto& v) { v.resize(v.size() + c.stride); });
        id_of.back() = slot;
        slot_of.push_back(slot);
        return slot;
    }

    // N = order.size() grains, slot k holding grain order[k] (a permutation), every
    // field at its default.
    void reset(const std::vector<int32_t>& order) {
        const size_t n = order.size();
        for_each_column([n](const GrainColumn& c, auto& v) {
            v.assign(n * c.stride, typename std::remove_reference_t<decltype(v)>::value_type{});
        });
        id_of = order;
        slot_of.resize(n);
        for (size_t k = 0; k < n; ++k) slot_of[id_of[k]] = static_cast<int32_t>(k);
    }

    // Moves the grain of old slot from[k] to slot k, every column with it.
    void permute(const std::vector<int32_t>& from) {
        const int32_t n = size();
        for_each_column([&](const GrainColumn& c, auto& v) {
            std::remove_reference_t<decltype(v)> out(v.size());
            for (int32_t k = 0; k < n; ++k)
                std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(from[k] * c.stride), c.stride,
                            out.begin() + static_cast<std::ptrdiff_t>(k * c.stride));
            v.swap(out);
        });
        for (int32_t k = 0; k < n; ++k) slot_of[id_of[k]] = k;
    }

    // One field of every grain in grain-index order, as the public state and the hash see it.
    std::vector<double> in_grain_order(double GrainDyn::*field) const {
        std::vector<double> out;
        out.reserve(dyn.size());
        for (const int32_t k : slot_of) out.push_back(dyn[k].*field);
        return out;
    }
    std::vector<double> theta_in_grain_order() const {
        std::vector<double> out;
        out.reserve(theta.size());
        for (const int32_t k : slot_of) out.push_back(theta[k]);
        return out;
    }

private:
    template <class Self, class F>
    static void visit(Self& s, F& f) {
        using G = PileMemoryGroup;
        f(GrainColumn{"dyn (GrainDyn)", 1, G::Grain}, s.dyn);
        f(GrainColumn{"theta", 1, G::Grain}, s.theta);
        f(GrainColumn{"walls (WallSlot)", kWallsPerGrain, G::WallSlots}, s.walls);
        f(GrainColumn{"wall_touching", 1, G::Grain}, s.wall_touching);
        f(GrainColumn{"stay (StayBox)", 1, G::Grain}, s.stay);
        f(GrainColumn{"shape (GrainShape)", 1, G::Grain}, s.shape);
        f(GrainColumn{"radius", 1, G::Grain}, s.radius);
        f(GrainColumn{"id_of (slot -> grain)", 1, G::Grain}, s.id_of);
    }
};

}  // namespace arches::detail
