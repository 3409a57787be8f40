// Supports from the contact chronology on hand-made configurations with known answers.
#include <gtest/gtest.h>

#include "arches/arch_finder.h"
#include "arches/errors.h"
#include "arches/pile.h"
#include "arches/scene.h"
#include "arches/supports.h"
#include "hand_made_configuration.h"

namespace arches {
namespace {

using test::HandMadeConfiguration;
using test::polar;

TEST(StablePair, CentreAboveTheSegmentBetweenTheContacts) {
    // Centre at the origin, contact points on a circle of radius 0.5.
    EXPECT_TRUE(is_stable_pair(0, 0, -0.4, -0.3, 0.4, -0.3));
    // One point above the centre is allowed if the segment still passes below:
    // crossing at x = 0 is -0.3 + 0.5 * 0.4 / 0.85 = -0.065 < 0.
    EXPECT_TRUE(is_stable_pair(0, 0, -0.4, -0.3, 0.45, 0.2));
    // Crossing at -0.2 + 0.6 * 0.45 / 0.75 = +0.16: above the centre.
    EXPECT_FALSE(is_stable_pair(0, 0, -0.45, -0.2, 0.3, 0.4));
    // Both points on the same side of the vertical.
    EXPECT_FALSE(is_stable_pair(0, 0, 0.1, -0.49, 0.4, -0.3));
    // A point directly below (the floor's) pairs only with a partner strictly below the centre.
    EXPECT_TRUE(is_stable_pair(0, 0, 0.0, -0.5, 0.4, -0.3));
    EXPECT_FALSE(is_stable_pair(0, 0, 0.0, -0.5, 0.5, 0.0));
    EXPECT_FALSE(is_stable_pair(0, 0, 0.0, -0.5, 0.3, 0.4));
}

TEST(StablePair, TheNearTieMarginNeedsTheCentreThatFarInsideAndAbove) {
    // The centre 1e-4 inside the right end of the pair's extent: stable by 1e-4.
    EXPECT_TRUE(is_stable_pair(0, 0, -0.4, -0.3, 1e-4, -0.3));
    EXPECT_TRUE(is_stable_pair(0, 0, -0.4, -0.3, 1e-4, -0.3, 1e-9, 0.5e-4));
    EXPECT_FALSE(is_stable_pair(0, 0, -0.4, -0.3, 1e-4, -0.3, 1e-9, 2e-4));
    // The segment 1e-4 below the centre (crossing at x = 0 is -1e-4).
    EXPECT_TRUE(is_stable_pair(0, 0, -0.4, -1e-4, 0.4, -1e-4, 1e-9, 0.5e-4));
    EXPECT_FALSE(is_stable_pair(0, 0, -0.4, -1e-4, 0.4, -1e-4, 1e-9, 2e-4));
    // A contact directly below (the floor's) still holds a grain with any margin;
    // its partner must lie the margin below the centre.
    EXPECT_TRUE(is_stable_pair(0, 0, 0.0, -0.5, 0.4, -1e-4, 1e-9, 0.5e-4));
    EXPECT_FALSE(is_stable_pair(0, 0, 0.0, -0.5, 0.4, -1e-4, 1e-9, 2e-4));
    // Margin 0 is the literal rule, bit for bit.
    for (double bx : {-0.3, 1e-12, 0.2})
        EXPECT_EQ(is_stable_pair(0, 0, -0.4, -0.3, bx, 0.1), is_stable_pair(0, 0, -0.4, -0.3, bx, 0.1, 1e-9, 0.0));
}

// Paper Fig. 1d: grain 4 touches 3, 5, 6, 7; pairs 3-5, 5-6 and 6-7 make it
// stable, 3-5 formed first. Directions of the contacts seen from grain 4 (deg):
// 3 at 190, 5 at 330, 6 at 250, 7 at 30. Stable pairs are those whose arc
// through 270 deg is < 180 deg: 3-5 (140), 5-6 (80), 6-7 (140); 3-7 spans 200.
HandMadeConfiguration fig1d(const uint64_t order[4]) {
    HandMadeConfiguration h(10.0);
    const double cx = 5.0, cz = 5.0;
    h.grain(cx, cz);  // grain 0 plays the paper's grain 4
    const double angles[4] = {190, 330, 250, 30};
    for (int k = 0; k < 4; ++k) {
        const auto [x, z] = polar(cx, cz, 1.0, angles[k]);
        h.grain(x, z);
        h.contact(0, k + 1, order[k]);
    }
    return h;
}

TEST(Supports, Fig1dChronologyDecides) {
    const uint64_t paper_order[4] = {10, 11, 12, 13};  // 3, 5, 6, 7
    HandMadeConfiguration h = fig1d(paper_order);
    Supports s = find_supports(h.get());
    const GrainSupport& g4 = s.grains[0];
    ASSERT_TRUE(g4.stable);
    EXPECT_EQ(g4.count, 2);
    EXPECT_EQ(g4.stable_pairs, 3);  // 3-5, 5-6, 6-7
    EXPECT_EQ(g4.other[0], 1);      // grain "3"
    EXPECT_EQ(g4.other[1], 2);      // grain "5"
    // The history-free rule (lowest pair: sin 330 + sin 250 = -1.44 < -0.67) picks 5-6.
    EXPECT_TRUE(g4.differs_from_history_free);
    EXPECT_EQ(g4.history_free_contact[0], 1);  // contacts with "5" and "6"
    EXPECT_EQ(g4.history_free_contact[1], 2);
    EXPECT_TRUE(s.supports(0, 2, SupportRule::HistoryFree));
    EXPECT_FALSE(s.supports(0, 2));
    EXPECT_EQ(s.ambiguous, 1);
    // The other four grains have one contact each: rattlers.
    EXPECT_EQ(s.rattlers, 4);

    // The same snapshot with the opposite history: 7 and 6 formed first -> 6-7.
    const uint64_t reversed[4] = {13, 12, 11, 10};
    s = find_supports(fig1d(reversed).get());
    EXPECT_EQ(s.grains[0].other[0], 4);  // "7", the earliest contact
    EXPECT_EQ(s.grains[0].other[1], 3);  // "6"
}

TEST(Supports, RattlerHasNoStablePair) {
    HandMadeConfiguration h(10.0);
    const int a = h.grain(5.0, 5.0);
    const int b = h.grain(6.0, 5.0);   // level neighbour on the right
    const int c = h.grain(5.0, 6.0);   // on top
    h.contact(a, b, 0);
    h.contact(a, c, 1);
    const Supports s = find_supports(h.get());
    EXPECT_FALSE(s.grains[a].stable);  // both contacts at or above its centre, on one side
    EXPECT_EQ(s.grains[a].count, 0);
    EXPECT_FALSE(s.grains[b].stable);  // a single level contact
    EXPECT_EQ(s.grains[c].count, 1);   // balanced on top of a: a's contact is directly below it
    EXPECT_EQ(s.rattlers, 2);
}

TEST(Supports, WallSupportedGrainAndFloorGrain) {
    // Grain A leans on the left wall (contact point level with its centre) and
    // rests on B, which sits on the floor below it to the right at -45 deg.
    HandMadeConfiguration h(5.0);
    const auto [bx, bz] = polar(0.5, 0.5 + std::sqrt(0.5), 1.0, -45.0);
    const int b = h.grain(bx, bz);
    const int a = h.grain(0.5, 0.5 + std::sqrt(0.5));
    ASSERT_NEAR(bz, 0.5, 1e-12);
    h.contact(b, kFloor, 0);
    h.contact(a, b, 1);
    h.contact(a, kLeftWall, 2);
    const Supports s = find_supports(h.get());
    ASSERT_TRUE(s.grains[a].stable);
    EXPECT_EQ(s.grains[a].count, 2);
    EXPECT_EQ(s.grains[a].other[0], b);          // formed first
    EXPECT_EQ(s.grains[a].other[1], kLeftWall);
    // B: floor directly below; A's contact is above B's centre, so B is held by the floor alone.
    ASSERT_TRUE(s.grains[b].stable);
    EXPECT_EQ(s.grains[b].count, 1);
    EXPECT_EQ(s.grains[b].other[0], kFloor);
    EXPECT_EQ(s.single_supported, 1);
    EXPECT_EQ(s.rattlers, 0);
    // A supports nothing, B does not hold A mutually: no MSC, no arch.
    const ArchStructure arches = find_arches(h.get(), s);
    EXPECT_EQ(arches.msc_count, 0);
    EXPECT_TRUE(arches.arches.empty());
}

TEST(Supports, VerticalStackIsHeldFromBelow) {
    // A column of three grains in a box one grain wide: each rests on the one
    // below; the one on top never counts as a support (it is directly above).
    HandMadeConfiguration h(1.2);
    for (int k = 0; k < 3; ++k) h.grain(0.6, 0.5 + k);
    h.contact(0, kFloor, 0);
    h.contact(0, 1, 1);
    h.contact(1, 2, 2);
    const Supports s = find_supports(h.get());
    EXPECT_EQ(s.grains[0].other[0], kFloor);
    EXPECT_EQ(s.grains[1].count, 1);
    EXPECT_EQ(s.grains[1].other[0], 0);
    EXPECT_EQ(s.grains[2].other[0], 1);
    EXPECT_EQ(find_arches(h.get(), s).msc_count, 0);
}

TEST(Supports, AMarginMovesAGrainFromANearlyTiedPairToTheNextOne) {
    // Grain 0 touches 1 (left, low), 2 (just right of the vertical, low) and 3
    // (right, low), formed in that order: 1-2 is stable by a hair (the contact
    // point with 2 lies 2.5e-5 d right of the centre), 1-3 robustly.
    HandMadeConfiguration h(10.0);
    h.grain(5.0, 5.0);
    const double angles[3] = {225, 270 + 0.0029, 315};  // 2: contact point x = 5 + 0.5 sin(0.0029 deg ...)
    for (int k = 0; k < 3; ++k) {
        const auto [x, z] = polar(5.0, 5.0, 1.0, angles[k]);
        h.grain(x, z);
        h.contact(0, k + 1, static_cast<uint64_t>(k + 1));
    }
    const double offset = h.get().contacts[1].px - 5.0;
    ASSERT_GT(offset, 1e-5);
    ASSERT_LT(offset, 1e-4);
    SupportDef literal, margin;
    margin.margin = 1e-4;
    const GrainSupport a = find_supports(h.get(), literal).grains[0];
    const GrainSupport b = find_supports(h.get(), margin).grains[0];
    ASSERT_TRUE(a.stable && b.stable);
    EXPECT_EQ(a.other[0], 1);
    EXPECT_EQ(a.other[1], 2);  // the literal rule: the first pair that is stable at all
    EXPECT_EQ(b.other[0], 1);
    EXPECT_EQ(b.other[1], 3);  // with the margin: the first pair that is stable by 1e-4 d
}

TEST(Supports, RejectsDuplicateFormationOrder) {
    HandMadeConfiguration h(10.0);
    h.grain(5, 5);
    h.grain(6, 5);
    h.grain(5, 4);
    h.contact(0, 1, 7);
    h.contact(0, 2, 7);
    EXPECT_THROW(find_supports(h.get()), InvalidParameter);
}

}  // namespace
}  // namespace arches
