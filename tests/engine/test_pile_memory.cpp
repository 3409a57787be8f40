// Pile::memory_usage() (src/engine/include/arches/pile_memory.h): the byte counts follow
// from the engine's layout, grow linearly in N, and agree with what the heap
// actually holds for the pile.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>
#include <memory>

#include "arches/pile.h"
#include "arches/scene.h"
#include "pile_impl.h"

namespace arches {
namespace {

// The paper's box width for N grains: L = 12.39 d at N = 512, same aspect for other N.
std::unique_ptr<Pile> dilute_pile(int32_t n, int64_t steps) {
    PileDef def;
    def.box_width = 12.39 * std::sqrt(n / 512.0);
    auto pile = std::make_unique<Pile>(def);
    DepositionDef dep;
    dep.grain_count = n;
    deposit_dilute(*pile, dep);
    pile->step(steps);  // falling grains: collisions, contacts, broadphase re-insertions
    return pile;
}

// Layout of one grain, as grain_store.h documents it: the 64-byte dynamics line (x, z, vx, vz,
// omega, fx, fz, torque), theta, the wall bit mask, the stay box, the shape (radius, mass and
// their inverses), the radius again (the force loop's compact copy) and the two int32 maps
// between storage slot and grain index (PileDef::reorder_interval).
constexpr std::size_t kGrainLayoutBytes = 64 + sizeof(double) + sizeof(uint8_t) + sizeof(detail::StayBox) +
                                          sizeof(detail::GrainShape) + sizeof(double) + 2 * sizeof(int32_t);

const PileMemoryItem* find(const PileMemory& m, const std::string& name) {
    for (const PileMemoryItem& item : m.items)
        if (item.name == name) return &item;
    return nullptr;
}

// Bytes malloc currently hands out (heap arena + mmapped chunks).
std::size_t heap_in_use() {
    const struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
}

// N = 512 after 10 time units of falling (most grains landed, ~750 contacts), built once,
// with the heap bytes its construction left allocated.
struct LandedPile {
    std::unique_ptr<Pile> pile;
    std::size_t heap_bytes = 0;
};
const LandedPile& landed_pile() {
    static const LandedPile landed = [] {
        dilute_pile(512, 100).reset();  // first-use statics (law tables, ...) outside the measurement
        LandedPile l;
        const std::size_t before = heap_in_use();
        l.pile = dilute_pile(512, 100000);
        l.heap_bytes = heap_in_use() - before;
        return l;
    }();
    return landed;
}

TEST(PileMemory, ItemsFollowTheLayout) {
    const Pile* pile = landed_pile().pile.get();
    const PileMemory m = pile->memory_usage();
    const std::size_t n = 512;
    ASSERT_EQ(m.grains, 512);
    EXPECT_EQ(m.candidate_pairs, pile->candidate_pair_count());
    EXPECT_EQ(m.contacts, pile->stats().contacts);
    EXPECT_GT(m.contacts, 512);  // most grains have landed: more than one contact a grain

    std::size_t grain_element_bytes = 0, total = 0, estimated = 0;
    for (const PileMemoryItem& item : m.items) {
        EXPECT_GE(item.capacity, item.elements) << item.name;
        EXPECT_EQ(item.bytes, item.capacity * item.element_bytes) << item.name;
        total += item.bytes;
        if (item.estimated) estimated += item.bytes;
        if (item.group == PileMemoryGroup::Grain) {
            EXPECT_EQ(item.elements, n) << item.name;
            grain_element_bytes += item.element_bytes;
        }
    }
    // A per-grain array added to Impl and listed in pile_memory.cpp changes this sum: update
    // kGrainLayoutBytes with the new layout.
    EXPECT_EQ(grain_element_bytes, kGrainLayoutBytes);
    EXPECT_EQ(m.total_bytes, total);
    EXPECT_EQ(m.estimated_bytes, estimated);
    EXPECT_EQ(m.total_bytes, m.object_bytes + m.grain_bytes + m.wall_slot_bytes + m.pair_list_bytes +
                                 m.formation_bytes + m.broadphase_bytes + m.scratch_bytes);

    const PileMemoryItem* walls = find(m, "Impl::walls (WallSlot)");
    ASSERT_NE(walls, nullptr);
    EXPECT_EQ(walls->elements, 3 * n);  // floor, left and right wall per grain
    EXPECT_EQ(walls->element_bytes, 48u);  // 5 x 8-byte fields + the sliding byte, padded to 8
    const PileMemoryItem* pairs = find(m, "Impl::pairs (Pair)");
    ASSERT_NE(pairs, nullptr);
    // Every entry is a candidate or a hole (the rows' slack, pile_impl.h's row_start).
    EXPECT_EQ(pairs->elements, static_cast<std::size_t>(m.candidate_pairs) + static_cast<std::size_t>(m.pair_list_holes));
    EXPECT_EQ(pairs->element_bytes, 24u);  // the force loop's 24-byte stream (docs/performance.md)
    const PileMemoryItem* formation = find(m, "Impl::formation (PairFormation)");
    ASSERT_NE(formation, nullptr);
    EXPECT_EQ(formation->element_bytes, 32u);  // formation step and order, F_n and F_t of the last stored step

    // Bytes per grain: at least the layout of every per-grain container at its size (grain
    // line 113, wall slots 144, broadphase wrapper 36, 2 tree nodes) plus the pairs; at most
    // twice that plus the fixed object and scratch, since std::vector and Box2D at most double.
    const double pairs_per_grain = double(m.candidate_pairs) / n;
    const double per_grain_floor = kGrainLayoutBytes + 3 * sizeof(detail::WallSlot) + 36 + 2 * sizeof(b2TreeNode) + sizeof(int32_t) +
                                   pairs_per_grain * (sizeof(detail::Pair) + sizeof(detail::PairFormation));
    EXPECT_GE(m.bytes_per_grain(), per_grain_floor);
    EXPECT_LE(m.bytes_per_grain(), 2.0 * per_grain_floor + double(m.object_bytes + m.scratch_bytes) / n);
    // Per candidate pair: the 24 + 32 bytes of the pair list and its formation data, plus
    // scratch of at most the same again (and its 8-byte keys).
    EXPECT_GE(m.bytes_per_candidate_pair(), 56.0);
    EXPECT_LE(m.bytes_per_candidate_pair(), 4.0 * (56.0 + 8.0));
}

TEST(PileMemory, BytesPerGrainDoNotDependOnN) {
    // Same dilute start at the same density and 0.2 time units of falling: every per-grain
    // array is exactly proportional to N (512 and 2048 are both powers of two, so even the
    // doubling growth rounds alike), pairs per grain differ only by the walls' share
    // (perimeter / area, a few %), and the fixed object is < 1% of 512 grains' worth.
    const PileMemory small = dilute_pile(512, 2000)->memory_usage();
    const PileMemory large = dilute_pile(2048, 2000)->memory_usage();
    EXPECT_NEAR(large.bytes_per_grain() / small.bytes_per_grain(), 1.0, 0.10);
    EXPECT_NEAR(double(large.grain_bytes) / small.grain_bytes, 4.0, 1e-12);
    EXPECT_NEAR(double(large.wall_slot_bytes) / small.wall_slot_bytes, 4.0, 1e-12);
    EXPECT_GT(large.total_bytes, 3.6 * small.total_bytes);
    EXPECT_LT(large.total_bytes, 4.4 * small.total_bytes);
}

TEST(PileMemory, AgreesWithTheHeap) {
    const LandedPile& landed = landed_pile();
    const double held = double(landed.heap_bytes);
    const PileMemory m = landed.pile->memory_usage();
    const PileMemoryItem* pair_buffer = find(m, "b2BroadPhase pair buffer (b2Pair)");
    const PileMemoryItem* move_buffer = find(m, "b2BroadPhase move buffer");
    ASSERT_NE(pair_buffer, nullptr);
    ASSERT_NE(move_buffer, nullptr);
    // The pile owns Impl (heap, via unique_ptr) and every container in it, Box2D's buffers
    // included (b2Alloc = malloc), so the heap must hold what memory_usage() reports.
    // Upward: malloc's block headers and alignment (< 64 bytes per block, ~25 blocks), one
    // page of rounding, and the move buffer, which may have doubled once more than estimated
    // (2N entries after a re-sort). The other estimated Box2D parts cannot be too low here
    // (N = 512 = 2^9 makes the node and wrapper capacities exact, and a pair buffer update
    // reports each overlapping pair once, so its high-water mark is below the next power of
    // two of the ~1250 pairs of this, the densest state so far). A container missing from
    // list_containers() of more than ~8 kB (16 bytes a grain) fails here.
    // Downward: the pair buffer may have stopped one doubling below the estimate.
    EXPECT_LE(held, double(m.total_bytes) + 25 * 64.0 + 4096.0 + double(move_buffer->bytes));
    EXPECT_GE(held, double(m.total_bytes) - 0.5 * double(pair_buffer->bytes));
    EXPECT_GE(held, double(m.total_bytes - m.estimated_bytes));
}

}  // namespace
}  // namespace arches
