// The candidate pair list stays canonical while grains move: after every step it
// holds exactly the grain pairs whose Box2D fat boxes overlap, whether the step
// rewrote only the rows of the re-inserted grains (the usual case once a pile moves)
// or merged the whole list. The fat boxes are recomputed here from the public
// checkpoint (each grain's anchor, its tight box at the last insertion, grown by
// Box2D's b2_aabbExtension in float, as b2DynamicTree does), and the pairs counted
// by brute force.
#include <gtest/gtest.h>

#include <box2d/b2_common.h>

#include "arches/box_motion.h"
#include "arches/pile.h"
#include "arches/pile_memory.h"
#include "pile_fixture.h"

namespace arches {
namespace {

int32_t fat_overlap_pairs(const PileState& s) {
    const float r = b2_aabbExtension;
    const size_t n = s.anchors.size();
    int32_t count = 0;
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b) {
            const PileState::AnchorBox& p = s.anchors[a];
            const PileState::AnchorBox& q = s.anchors[b];
            // b2TestOverlap on the fat boxes (anchor +- r, float arithmetic).
            const bool apart = (q.lo_x - r) - (p.hi_x + r) > 0.0f || (q.lo_z - r) - (p.hi_z + r) > 0.0f ||
                               (p.lo_x - r) - (q.hi_x + r) > 0.0f || (p.lo_z - r) - (q.hi_z + r) > 0.0f;
            count += apart ? 0 : 1;
        }
    return count;
}

// The pile of a fresh dilute deposition of `grains` grains drawn with `seed`.
Pile& deposited(testing::PileContext& ctx, int32_t grains, uint64_t seed) {
    DepositionDef dep;
    dep.grain_count = grains;
    dep.seed = seed;
    ctx.deposit(dep);
    return ctx.pile();
}

TEST(CandidateList, IsTheSetOfFatBoxOverlapsWhileAPileFallsAndIsTapped) {
    testing::PileContext ctx;
    Pile& pile = deposited(ctx, 300, 3);
    int checks = 0, with_holes = 0;
    auto check = [&] {
        const PileState s = pile.save_state();
        ASSERT_EQ(pile.candidate_pair_count(), fat_overlap_pairs(s)) << "at step " << pile.step_count();
        ASSERT_EQ(pile.validate_candidate_list(), "") << "at step " << pile.step_count();
        const PileMemory m = pile.memory_usage();
        with_holes += m.pair_list_holes > 0 ? 1 : 0;
        ++checks;
    };
    // Falling: grains leave their fat boxes on most steps.
    for (int k = 0; k < 40; ++k) {
        pile.step(250);
        check();
    }
    // A Gamma = 5 tap: the pile lifts off, flies and lands.
    pile.set_box_pulse(BoxPulse::tap(5.0, pile.time()));
    for (int k = 0; k < 40; ++k) {
        pile.step(500);
        check();
    }
    EXPECT_EQ(checks, 80);
    // The rows got their slack (a full merge after a row outgrew its span), so the steps in
    // between took the row-by-row path that this test is about.
    EXPECT_GT(with_holes, 60);
}

// The layout invariants (rows, leading holes, the gap and contact index lists) hold
// after every single step while a small pile lands and is tapped, each step one
// update of the list and one pair loop with its births and deaths.
TEST(CandidateList, LayoutInvariantsHoldAfterEveryStep) {
    testing::PileContext ctx;
    Pile& pile = deposited(ctx, 64, 5);
    for (int k = 0; k < 3000; ++k) {
        pile.step(1);
        ASSERT_EQ(pile.validate_candidate_list(), "") << "at step " << pile.step_count();
        if (k == 1000) pile.set_box_pulse(BoxPulse::tap(5.0, pile.time()));
    }
}

}  // namespace
}  // namespace arches
