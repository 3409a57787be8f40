// Heap and object memory held by one Pile, broken down by what it stores
// (issue 6: "bytes per grain and per contact"). Returned by Pile::memory_usage();
// computed on request from the containers' capacities, never changes the pile.
//
// Every byte count is allocated memory (capacity() x sizeof(element)), not the
// part in use, since that is what the process holds. The Box2D tree and its
// buffers live behind the broadphase wrapper, so their bytes are estimated from
// the proxy count and Box2D 2.4.1's growth rule (capacity 16, doubled when full)
// and flagged `estimated`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace arches {

/// What a block of memory stores.
enum class PileMemoryGroup {
    Object,      ///< the Pile's own object (definition, counters, container headers)
    Grain,       ///< per-grain state: dynamics line, angle, wall bit mask, stay box
    WallSlots,   ///< per-grain history of the floor and side-wall contacts (3 slots a grain)
    PairList,    ///< candidate grain-grain pairs as the force loop streams them
    Formation,   ///< formation step and order of each candidate pair (parallel to the pair list)
    Broadphase,  ///< the broadphase wrapper's per-grain boxes and Box2D's tree and buffers
    Scratch,     ///< buffers reused by every pair-list update or step (keep their high-water capacity)
};

const char* to_string(PileMemoryGroup group);

/// One container of the pile.
struct PileMemoryItem {
    std::string name;               ///< e.g. "Impl::pairs"
    PileMemoryGroup group = PileMemoryGroup::Object;
    std::size_t element_bytes = 0;  ///< sizeof one element [bytes]
    std::size_t elements = 0;       ///< size() [elements]
    std::size_t capacity = 0;       ///< capacity() [elements]
    std::size_t bytes = 0;          ///< allocated: capacity x element_bytes [bytes]
    bool estimated = false;         ///< true when the capacity is inferred, not read
};

struct PileMemory {
    int32_t grains = 0;
    int32_t candidate_pairs = 0;    ///< grain-grain pairs whose fat boxes overlap
    int32_t contacts = 0;           ///< touching contacts, grain-grain + grain-wall
    /// Spare entries of the pair list: the slack its rows get once grains start moving, so
    /// that a step rewrites only the rows of the moved grains in place.
    int32_t pair_list_holes = 0;

    // Allocated bytes per group [bytes]; total is their sum.
    std::size_t object_bytes = 0;
    std::size_t grain_bytes = 0;
    std::size_t wall_slot_bytes = 0;
    std::size_t pair_list_bytes = 0;
    std::size_t formation_bytes = 0;
    std::size_t broadphase_bytes = 0;   ///< includes estimated Box2D parts
    std::size_t scratch_bytes = 0;
    std::size_t total_bytes = 0;
    std::size_t estimated_bytes = 0;    ///< part of total_bytes that is estimated, not read

    std::vector<PileMemoryItem> items;  ///< every container, in declaration order

    std::size_t bytes_of(PileMemoryGroup group) const;

    /// Everything the pile holds, per grain [bytes / grain].
    double bytes_per_grain() const { return grains > 0 ? double(total_bytes) / grains : 0.0; }
    /// Pair list + formation + scratch, per candidate pair [bytes / pair].
    double bytes_per_candidate_pair() const {
        return candidate_pairs > 0 ? double(pair_list_bytes + formation_bytes + scratch_bytes) / candidate_pairs : 0.0;
    }
    /// Everything the pile holds, per touching contact [bytes / contact].
    double bytes_per_contact() const { return contacts > 0 ? double(total_bytes) / contacts : 0.0; }
};

}  // namespace arches
