// Pile::memory_usage(): allocated bytes of every container of Pile::Impl.
//
// To account for a new container of Impl, add one line to list_containers()
// below (name, group, the vector); a new per-grain column is listed by
// GrainStore::for_each_column() (grain_store.h) and needs nothing here. The
// totals, the per-grain and per-pair figures and the test's layout check pick
// it up from there.
#include "arches/pile_memory.h"
#include "pile_impl.h"

namespace arches {

const char* to_string(PileMemoryGroup group) {
    switch (group) {
        case PileMemoryGroup::Object: return "object";
        case PileMemoryGroup::Grain: return "grain";
        case PileMemoryGroup::WallSlots: return "wall slots";
        case PileMemoryGroup::PairList: return "pair list";
        case PileMemoryGroup::Formation: return "formation";
        case PileMemoryGroup::Broadphase: return "broadphase";
        case PileMemoryGroup::Scratch: return "scratch";
    }
    return "?";
}

std::size_t PileMemory::bytes_of(PileMemoryGroup group) const {
    std::size_t sum = 0;
    for (const PileMemoryItem& item : items)
        if (item.group == group) sum += item.bytes;
    return sum;
}

namespace {

class MemorySink {
public:
    explicit MemorySink(PileMemory& out) : out_(out) {}

    template <typename T>
    void vector(std::string name, PileMemoryGroup group, const std::vector<T>& v) {
        add({std::move(name), group, sizeof(T), v.size(), v.capacity(), v.capacity() * sizeof(T), false});
    }
    /// A container we cannot read the capacity of: `elements` in use, `capacity` inferred.
    void estimated(const char* name, PileMemoryGroup group, std::size_t element_bytes, std::size_t elements,
                   std::size_t capacity) {
        add({name, group, element_bytes, elements, capacity, capacity * element_bytes, true});
    }
    void object(const char* name, std::size_t bytes) { add({name, PileMemoryGroup::Object, bytes, 1, 1, bytes, false}); }

private:
    void add(PileMemoryItem item) { out_.items.push_back(std::move(item)); }
    PileMemory& out_;
};

// Box2D 2.4.1's growable arrays (b2DynamicTree nodes, b2BroadPhase move and pair
// buffers) start at 16 elements and double when full, so a high-water mark of
// `count` elements has this capacity [elements].
std::size_t box2d_capacity(std::size_t count) {
    std::size_t capacity = 16;
    while (capacity < count) capacity *= 2;
    return capacity;
}

// The one list of the pile's containers.
template <typename Impl>
void list_containers(const Impl& s, MemorySink& sink) {
    using G = PileMemoryGroup;
    sink.object("sizeof(Pile::Impl)", sizeof(Impl));
    s.grains.for_each_column(
        [&](const detail::GrainColumn& c, const auto& v) { sink.vector(std::string("Impl::") + c.name, c.group, v); });
    sink.vector("Impl::slot_of (grain -> slot)", G::Grain, s.grains.slot_of);
    s.candidates.for_each_container(
        [&](const char* name, G group, const auto& v) { sink.vector(std::string("Impl::") + name, group, v); });
    s.force_loop.for_each_container(
        [&](const char* name, G group, const auto& v) { sink.vector(std::string("Impl::") + name, group, v); });
    sink.vector("Impl::near_wall", G::Scratch, s.near_wall);
    sink.vector("Impl::moved (MovedGrain)", G::Scratch, s.moved);
    // The broadphase wrapper's vectors are private: one proxy id and two float
    // boxes (fat, anchor) per grain, counted at their size (push_back growth
    // can add up to as much again). Box2D: 2N - 1 tree nodes for N proxies (a
    // re-insertion frees and re-allocates one node, so the count stays); every
    // proxy goes through the move buffer when it is created; the pair buffer's
    // high-water mark is taken as the candidate pair count (a re-sort rebuilds the
    // tree, after which one update reports every pair). The move buffer can reach
    // 2N after a re-sort (destroyed proxies leave null entries until the next
    // update), so its estimate may be low by one doubling (4N bytes).
    const std::size_t n = static_cast<std::size_t>(s.broadphase.size());
    const std::size_t pairs = s.live_pairs();
    sink.estimated("Broadphase::proxy_", G::Broadphase, sizeof(int32_t), n, n);
    sink.estimated("Broadphase::fat_", G::Broadphase, sizeof(detail::FloatBox), n, n);
    sink.estimated("Broadphase::anchor_", G::Broadphase, sizeof(detail::FloatBox), n, n);
    const std::size_t nodes = n > 0 ? 2 * n - 1 : 0;
    sink.estimated("b2DynamicTree nodes (b2TreeNode)", G::Broadphase, sizeof(b2TreeNode), nodes, box2d_capacity(nodes));
    sink.estimated("b2BroadPhase move buffer", G::Broadphase, sizeof(int32), n, box2d_capacity(n));
    sink.estimated("b2BroadPhase pair buffer (b2Pair)", G::Broadphase, sizeof(b2Pair), pairs, box2d_capacity(pairs));
}

}  // namespace

PileMemory Pile::memory_usage() const {
    const Impl& s = *impl_;
    PileMemory m;
    m.grains = s.n();
    m.candidate_pairs = static_cast<int32_t>(s.live_pairs());
    m.pair_list_holes = static_cast<int32_t>(s.candidates.size() - s.live_pairs());
    int32_t contacts = 0;
    for (const detail::Pair& p : s.candidates.pairs()) contacts += p.touching ? 1 : 0;
    for (uint8_t bits : s.grains.wall_touching) contacts += __builtin_popcount(bits);
    m.contacts = contacts;

    MemorySink sink(m);
    list_containers(s, sink);
    for (const PileMemoryItem& item : m.items) {
        m.total_bytes += item.bytes;
        if (item.estimated) m.estimated_bytes += item.bytes;
    }
    m.object_bytes = m.bytes_of(PileMemoryGroup::Object);
    m.grain_bytes = m.bytes_of(PileMemoryGroup::Grain);
    m.wall_slot_bytes = m.bytes_of(PileMemoryGroup::WallSlots);
    m.pair_list_bytes = m.bytes_of(PileMemoryGroup::PairList);
    m.formation_bytes = m.bytes_of(PileMemoryGroup::Formation);
    m.broadphase_bytes = m.bytes_of(PileMemoryGroup::Broadphase);
    m.scratch_bytes = m.bytes_of(PileMemoryGroup::Scratch);
    return m;
}

}  // namespace arches
