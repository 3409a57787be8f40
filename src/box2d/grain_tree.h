// The fast path's neighbour search: a b2BroadPhase of the field's grains and the
// sorted list of candidate grain pairs with their contact histories.
//
// The tree works in its own length unit, so Box2D's fixed fat-AABB margin
// b2_aabbExtension (0.1 of the tree's unit) is the field's fat margin (0.1 d by
// default) whether the world is in grain diameters or in metres. A grain is re-inserted
// only when its centre leaves its stay box (its fat box shrunk by its radius),
// so a resting grain costs the tree nothing. The candidate list is canonical:
// every pair whose fat boxes overlap, or that touches, sorted by (i, j), so it
// does not depend on the tree's shape.
#pragma once

#include <box2d/b2_broad_phase.h>

#include <cstdint>
#include <deque>
#include <vector>

namespace arches::box2d::detail {

/// A grain's dynamic state, one 64-byte line: the pair loop reads and writes
/// both grains of a pair, so what it touches sits together (as the engine's GrainDyn).
struct alignas(64) FieldGrain {
    double x, z;    // centre [length]
    double vx, vz;  // [velocity]
    double fx, fz;  // force of the current evaluation [force]
    double om, tq;  // angular velocity [1/time], torque [force length]
};

/// A candidate pair as the pair loop streams it (24 bytes): the spring and the flags.
struct FieldPair {
    int32_t i = 0, j = 0;  // i < j
    double zeta = 0.0;     // tangential spring [length]
    uint8_t touching = 0, sliding = 0;
};
/// What nothing in the step reads back, parallel to the pairs.
struct PairRecord {
    double fn = 0.0, ft = 0.0;  // forces of the last evaluation [force]
    int64_t formed_step = 0;
    uint64_t formed_order = 0;
};

class GrainTree {
public:
    /// unit: the tree's length unit [length]; b2_aabbExtension of it is the fat margin.
    explicit GrainTree(double unit) : scale_(1.0 / unit) {}
    GrainTree(const GrainTree&) = delete;
    GrainTree& operator=(const GrainTree&) = delete;

    /// Adds the next grain (index size()).
    void add(double x, double z, double radius);
    int32_t size() const { return static_cast<int32_t>(proxy_.size()); }
    /// Removes grain i; the last grain takes index i (the caller renames its pairs).
    void remove_swap(int32_t i);

    /// Re-inserts every grain whose centre left its stay box (or is NaN: it is
    /// re-inserted, and the caller's overlap checks catch it).
    void move(const FieldGrain* grains, const double* radius);

    /// The pairs after the moves: new fat-box overlaps merged in (zeta = 0, not
    /// touching) and, when there are new ones, the pairs of grains moved since the
    /// last merge whose fat boxes no longer overlap and that do not touch dropped
    /// (until then they stay: a stale pair costs the pair loop one distance test).
    void update_pairs(std::vector<FieldPair>& pairs, std::vector<PairRecord>& records);

    /// The grains whose fat boxes overlap the box [length], ascending.
    void query(double lo_x, double lo_z, double hi_x, double hi_z, std::vector<int32_t>& out);

    // b2BroadPhase callbacks.
    void AddPair(void* a, void* b);
    bool QueryCallback(int32_t proxy);

private:
    struct Box {
        float lo_x, lo_z, hi_x, hi_z;  // tree units
    };
    struct Stay {
        double lo_x, lo_z, hi_x, hi_z;  // [length]
    };
    Box tight(double x, double z, double radius) const;
    void set_stay(int32_t i, double radius);

    double scale_;  // 1/d [1/length]
    b2BroadPhase tree_;
    std::vector<int32_t> proxy_;
    std::deque<int32_t> index_of_;  // what each proxy's user data points at: its grain
    std::vector<int32_t*> slot_;    // grain -> its entry of index_of_
    std::vector<Box> fat_;
    std::vector<Stay> stay_;
    std::vector<uint8_t> moved_;  // re-inserted since the last merge
    bool reported_ = false;       // proxies moved since the last UpdatePairs
    std::vector<uint64_t> new_pairs_;
    std::vector<FieldPair> merged_;
    std::vector<PairRecord> merged_records_;
    std::vector<int32_t>* query_out_ = nullptr;
};

}  // namespace arches::box2d::detail
