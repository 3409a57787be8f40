// The candidate pair list stays canonical while grains move: after every step it
// holds exactly the grain pairs whose Box2D fat boxes overlap, whether the step
// rewrote only the rows of the re-inserted grains (the usual case once a pile moves)
// or merged the whole list. The fat boxes are recomputed here from the public
// checkpoint (each grain's anchor, its tight box at the last insertion, grown by
// Box2D's b2_aabbExtension in float, as b2DynamicTree does), and the pairs counted
// by brute force. CandidateList::validate() holds after every update of a list that
// follows a tapped pile, and names the invariant a deliberately corrupted list breaks.
#include <gtest/gtest.h>

#include <box2d/b2_common.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "arches/box_motion.h"
#include "arches/pile.h"
#include "arches/pile_memory.h"
#include "candidate_list.h"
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

// A CandidateList of its own, kept as the engine keeps its list, while a small pile
// lands and is tapped: each step the grains whose tight boxes left their fat boxes
// are re-inserted into a broadphase of its own and the list updated, then the
// pair loop's births and deaths (centre distance below or above d) are moved
// between the index lists.
class FollowedList {
public:
    explicit FollowedList(const Pile& pile) : pile_(pile), n_(pile.grain_count()) {
        for (int32_t i = 0; i < n_; ++i) broadphase_.add(tight(i));
        list_.update(broadphase_, {}, n_);
    }

    void follow() {
        std::vector<detail::MovedGrain> moved;
        for (int32_t i = 0; i < n_; ++i) {
            const detail::FloatBox box = tight(i);
            if (detail::contains(broadphase_.fat(i), box)) continue;
            moved.push_back({i, broadphase_.fat(i)});
            broadphase_.move(i, box);
        }
        if (!moved.empty()) list_.update(broadphase_, moved, n_);
        std::vector<uint32_t> born, died;
        detail::Pair* const P = list_.pair_data();
        for (size_t t = 0; t < list_.gap_count(); ++t)
            if (touching(P[list_.gaps()[t]])) born.push_back(list_.gaps()[t]);
        for (size_t t = 0; t < list_.contact_count(); ++t)
            if (!touching(P[list_.contacts()[t]])) died.push_back(list_.contacts()[t]);
        for (const uint32_t k : born) P[k].touching = 1;
        for (const uint32_t k : died) P[k].touching = 0;
        list_.move_events(born, died);
        births_ += born.size();
    }

    const detail::CandidateList& list() const { return list_; }
    size_t births() const { return births_; }

private:
    detail::FloatBox tight(int32_t i) const {
        const GrainState g = pile_.grain(i);
        return detail::tight_box(g.x, g.z, 0.5 * pile_.def().grain_diameter);
    }
    bool touching(const detail::Pair& p) const {
        const GrainState a = pile_.grain(p.i), b = pile_.grain(p.j);
        const double dx = b.x - a.x, dz = b.z - a.z, d = pile_.def().grain_diameter;
        return dx * dx + dz * dz < d * d;
    }

    const Pile& pile_;
    int32_t n_;
    detail::Broadphase broadphase_;
    detail::CandidateList list_;
    size_t births_ = 0;
};

TEST(CandidateList, ValidateHoldsAfterEveryStepOfATap) {
    testing::PileContext ctx;
    Pile& pile = deposited(ctx, 64, 5);
    FollowedList followed(pile);
    // 6 time units of falling (the grains land), a Gamma = 5 tap and 4 time units of it.
    for (int k = 0; k < 100000; ++k) {
        pile.step(1);
        followed.follow();
        ASSERT_NO_THROW(followed.list().validate()) << "at step " << pile.step_count();
        if (k == 60000) pile.set_box_pulse(BoxPulse::tap(5.0, pile.time()));
    }
    EXPECT_EQ(followed.list().live(), static_cast<size_t>(pile.candidate_pair_count()));
    // The grains landed and touched, and rows got holes (the row-by-row path ran).
    EXPECT_GT(followed.births(), 64u);
    EXPECT_GT(followed.list().size(), followed.list().live());
}

// What validate() says about a list, "" if it does not throw.
std::string refusal(const detail::CandidateList& list) {
    try {
        list.validate();
    } catch (const std::logic_error& e) {
        return e.what();
    }
    return "";
}

TEST(CandidateList, ValidateNamesTheBrokenInvariant) {
    testing::PileContext ctx;
    Pile& pile = deposited(ctx, 64, 5);
    FollowedList followed(pile);
    for (int k = 0; k < 60000; ++k) {  // the grains land
        pile.step(1);
        followed.follow();
    }
    const detail::CandidateList& good = followed.list();
    ASSERT_EQ(refusal(good), "");
    ASSERT_GT(good.contact_count(), 0u);
    ASSERT_GT(good.gap_count(), 0u);
    // The first row with two pairs, and the first hole.
    size_t two = good.size(), hole = good.size();
    for (size_t k = 0; k + 1 < good.size(); ++k) {
        const detail::Pair &p = good.pairs()[k], &q = good.pairs()[k + 1];
        if (two == good.size() && p.i != p.j && q.i == p.i && q.j != q.i) two = k;
    }
    for (size_t k = 0; k < good.size(); ++k)
        if (hole == good.size() && good.pairs()[k].i == good.pairs()[k].j) hole = k;
    ASSERT_LT(two, good.size());
    ASSERT_LT(hole, good.size());

    // validate() of a copy of the list corrupted by `corrupt` names `invariant`.
    using Corruption = void (*)(detail::CandidateList&, size_t two, size_t hole);
    auto expect_refused = [&](Corruption corrupt, const std::string& invariant) {
        detail::CandidateList bad = good;
        corrupt(bad, two, hole);
        const std::string what = refusal(bad);
        EXPECT_EQ(what.rfind("candidate list invariant broken: ", 0), 0u) << what;
        EXPECT_NE(what.find(invariant), std::string::npos) << what;
    };
    expect_refused(
        [](detail::CandidateList& l, size_t two, size_t) { std::swap(l.pair_data()[two], l.pair_data()[two + 1]); },
        "not strictly ascending in j");
    expect_refused(
        [](detail::CandidateList& l, size_t two, size_t) { l.pair_data()[two].j = l.pair_data()[two].i - 1; },
        "a pair outside its row");
    expect_refused([](detail::CandidateList& l, size_t, size_t hole) { l.pair_data()[hole].touching = 1; },
                   "a touching hole");
    expect_refused([](detail::CandidateList& l, size_t, size_t) { l.pair_data()[l.gaps()[0]].touching = 1; },
                   "gap_index names an entry of the other list");
    expect_refused([](detail::CandidateList& l, size_t, size_t) { l.pair_data()[l.contacts()[0]].touching = 0; },
                   "contact_index names an entry of the other list");
}

}  // namespace
}  // namespace arches
