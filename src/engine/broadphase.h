// Candidate-pair finder built on Box2D's b2BroadPhase (a b2DynamicTree of fat
// AABBs). Internal to the engine: Box2D types stay out of the public headers.
//
// Each grain has a proxy whose fat AABB is its tight AABB (rounded outwards to
// float) grown by b2_aabbExtension = 0.1 d. A grain is re-inserted only when its
// tight AABB leaves its fat AABB, so a settled pile costs the tree nothing. The
// candidate set is canonical: exactly the pairs whose fat AABBs overlap, kept
// sorted by (i, j). It therefore does not depend on the tree's internal shape,
// which is what lets a restored pile continue bit for bit.
#pragma once

#include <box2d/b2_broad_phase.h>

#include <cstdint>
#include <vector>

namespace arches::detail {

struct FloatBox {
    float lo_x, lo_z, hi_x, hi_z;
};

/// Tight AABB of a disk rounded outwards to float, so it always contains the
/// double-precision disk.
FloatBox tight_box(double x, double z, double radius);

inline bool contains(const FloatBox& outer, const FloatBox& inner) {
    return outer.lo_x <= inner.lo_x && outer.lo_z <= inner.lo_z && inner.hi_x <= outer.hi_x &&
           inner.hi_z <= outer.hi_z;
}
/// Without branches (bitwise, not short-circuit): the pair-list merge asks this of
/// every candidate, and its outcome is data-dependent.
inline bool overlaps(const FloatBox& a, const FloatBox& b) {
    return !((b.lo_x > a.hi_x) | (b.lo_z > a.hi_z) | (a.lo_x > b.hi_x) | (a.lo_z > b.hi_z));
}

class Broadphase {
public:
    Broadphase() = default;
    Broadphase(const Broadphase&) = delete;
    Broadphase& operator=(const Broadphase&) = delete;

    /// Adds grain `index` (indices must be added in order 0, 1, 2, ...). With a
    /// nonzero `lead` [tree units] its fat box is the one move(i, anchor, lead) gives,
    /// to the bit (a rebuilt tree reproduces a moved grain's box).
    void add(const FloatBox& anchor, float lead_x = 0.0f, float lead_z = 0.0f);
    /// Re-inserts grain i with a new anchor (tight box). `lead` [tree units]: the fat
    /// box reaches this much further on the side the grain moves towards (Box2D's
    /// motion prediction, b2DynamicTree::MoveProxy's displacement divided by
    /// b2_aabbMultiplier); zero (Pile) gives anchor +- b2_aabbExtension.
    void move(int32_t i, const FloatBox& anchor, float lead_x = 0.0f, float lead_z = 0.0f);
    /// Removes every proxy (the next add() is index 0 again); the move count stays.
    void clear();
    /// Collects the new pairs of every proxy added or moved since the last call,
    /// sorted by (i, j) without duplicates, into `out`. For a moved proxy these are
    /// all the pairs its new fat box overlaps, old partners included.
    void new_pairs(std::vector<uint64_t>& out);
    /// Appends every grain whose fat box overlaps `box` to `out` (tree order).
    void query(const FloatBox& box, std::vector<int32_t>& out);

    const FloatBox& fat(int32_t i) const { return fat_[i]; }
    const FloatBox& anchor(int32_t i) const { return anchor_[i]; }
    /// The lead [tree units] of grain i's last add() or move(): with its anchor, what
    /// add() needs to give a rebuilt tree the same fat box.
    float lead_x(int32_t i) const { return lead_[i].x; }
    float lead_z(int32_t i) const { return lead_[i].z; }
    int32_t size() const { return static_cast<int32_t>(fat_.size()); }
    int64_t moves() const { return moves_; }

    /// b2BroadPhase callbacks (new_pairs and query).
    void AddPair(void* user_a, void* user_b);
    bool QueryCallback(int32_t proxy_id);

private:
    b2BroadPhase tree_;
    std::vector<int32_t> proxy_;
    std::vector<FloatBox> fat_;
    std::vector<FloatBox> anchor_;
    struct Lead {
        float x, z;
    };
    std::vector<Lead> lead_;
    std::vector<uint64_t>* sink_ = nullptr;
    std::vector<int32_t>* query_sink_ = nullptr;
    int64_t moves_ = 0;
};

inline uint64_t pair_key(int32_t i, int32_t j) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(i)) << 32) | static_cast<uint32_t>(j);
}
inline int32_t key_i(uint64_t k) { return static_cast<int32_t>(k >> 32); }
inline int32_t key_j(uint64_t k) { return static_cast<int32_t>(k & 0xffffffffu); }

}  // namespace arches::detail
