// Contact chronology: births and deaths reported in order, with their steps; a contact
// that breaks and re-forms is a new contact (new order number); the pile's and the
// observer's views of "contacts in formation order" agree.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "arches/chronology.h"
#include "pile_fixture.h"

using namespace arches;
using arches::testing::PileContext;

namespace {

// The pile's live contacts of grain i, as the other party, oldest first.
std::vector<int32_t> pile_order(const Pile& pile, int32_t i) {
    std::vector<int32_t> out;
    for (const ContactState& c : pile.contacts_in_formation_order(i)) out.push_back(c.i == i ? c.j : c.i);
    return out;
}

void expect_views_agree(const Pile& pile, const ContactChronology& chron) {
    for (int32_t i = 0; i < pile.grain_count(); ++i)
        ASSERT_EQ(pile_order(pile, i), chron.contacts_in_formation_order(i))
            << "grain " << i << " at step " << pile.step_count();
}

// Every End closes an open Begin of the same pair and order; steps never go back;
// Begin orders are 0, 1, 2, ... in log order.
void expect_well_formed(const std::vector<ContactEvent>& log) {
    std::map<uint64_t, std::pair<int32_t, int32_t>> open;
    uint64_t next_order = 0;
    int64_t last_step = 0;
    for (const ContactEvent& e : log) {
        EXPECT_GE(e.step, last_step);
        last_step = e.step;
        if (e.kind == ContactEvent::Kind::Begin) {
            EXPECT_EQ(e.order, next_order++);
            EXPECT_TRUE(open.emplace(e.order, std::make_pair(e.i, e.j)).second);
        } else {
            auto it = open.find(e.order);
            ASSERT_NE(it, open.end()) << "End of contact " << e.order << " that never began";
            EXPECT_EQ(it->second, std::make_pair(e.i, e.j));
            open.erase(it);
        }
    }
}

}  // namespace

// Gravity off. Grain 1 is pushed at grain 0 (at rest), 0 flies to the left wall,
// bounces back and meets 1 again: 0-1 forms, breaks, 0-wall forms and breaks, 0-1
// re-forms with a new order number.
TEST(Chronology, ScriptedCollisionsFormBreakAndReform) {
    PileDef def;
    def.gravity_z = 0.0;
    def.box_width = 8.0;
    PileContext ctx(def);
    ContactChronology chron(2);
    ctx.pile().set_contact_observer(&chron);
    const double dt = def.time_step;
    ctx.add(1.6, 5.0);
    // Gap 0.10005 d closed at 1 sqrt(gd): the centres come within d after the step k
    // with 0.10005 - k dt < 0, i.e. at step 1001 (the .5 keeps clear of rounding).
    ctx.add(1.6 + 1.0 + 0.10005, 5.0, -1.0);
    const int64_t total = ctx.steps_in(6.0);
    for (int64_t k = 0; k < total; ++k) {
        ctx.pile().step(1);
        if (k % 10 == 0) expect_views_agree(ctx.pile(), chron);
        // The pile reports the same birth step and order as the observer saw.
        for (const ContactState& c : ctx.pile().contacts_in_formation_order(0)) {
            bool seen = false;
            for (const ContactEvent& e : chron.log())
                if (e.kind == ContactEvent::Kind::Begin && e.order == c.formed_order) {
                    EXPECT_EQ(e.step, c.formed_step);
                    EXPECT_EQ(e.i, c.i);
                    EXPECT_EQ(e.j, c.j);
                    seen = true;
                }
            EXPECT_TRUE(seen) << "contact " << c.formed_order;
        }
    }
    const std::vector<ContactEvent>& log = chron.log();
    expect_well_formed(log);
    ASSERT_GE(log.size(), 6u);
    // 1. 0-1 begins at step 1001, first of all contacts.
    EXPECT_EQ(log[0].kind, ContactEvent::Kind::Begin);
    EXPECT_EQ(log[0].step, 1001);
    EXPECT_EQ(log[0].order, 0u);
    EXPECT_EQ(std::make_pair(log[0].i, log[0].j), std::make_pair(0, 1));
    // 2. ...and ends after the contact duration: 94.7 steps analytic, the engine's is
    // shorter by 0.25 dt (tests/scene/test_collisions.cpp), so 94 or 95 steps of overlap.
    EXPECT_EQ(log[1].kind, ContactEvent::Kind::End);
    EXPECT_EQ(log[1].order, 0u);
    const HeadOnCollision exact = analytic_head_on(def.contact_law, 0.5);
    EXPECT_NEAR(static_cast<double>(log[1].step - log[0].step), exact.duration / dt, 1.5);
    // 3. Grain 0 leaves at (1 + e)/2 ~ 0.53 and reaches the wall (1.1 d away) first;
    // the wall contact lasts ~113 steps.
    EXPECT_EQ(log[2].kind, ContactEvent::Kind::Begin);
    EXPECT_EQ(std::make_pair(log[2].i, log[2].j), std::make_pair(0, int32_t{kLeftWall}));
    EXPECT_EQ(log[2].order, 1u);
    const double v0 = 0.5 * (1.0 + exact.restitution);
    EXPECT_NEAR(static_cast<double>(log[2].step - log[1].step) * dt, 1.1 / v0, 0.05);
    EXPECT_EQ(log[3].kind, ContactEvent::Kind::End);
    EXPECT_EQ(log[3].order, 1u);
    EXPECT_NEAR(static_cast<double>(log[3].step - log[2].step),
                analytic_head_on(def.contact_law, 1.0).duration / dt, 1.5);
    // 4. 0 comes back and meets 1 again: the same pair, a new contact.
    EXPECT_EQ(log[4].kind, ContactEvent::Kind::Begin);
    EXPECT_EQ(std::make_pair(log[4].i, log[4].j), std::make_pair(0, 1));
    EXPECT_EQ(log[4].order, 2u);
    EXPECT_EQ(chron.births(), ctx.pile().stats().births_total);
    EXPECT_EQ(chron.deaths(), ctx.pile().stats().deaths_total);
}

// Many simultaneous contacts: a dilute deposit landing; the two views agree at every
// check and the pile lists each grain's contacts by increasing order and birth step.
TEST(Chronology, PileAndObserverAgreeDuringADeposit) {
    PileContext ctx;
    DepositionDef dep;
    dep.grain_count = 64;
    ctx.deposit(dep);
    ContactChronology chron(dep.grain_count);
    ctx.pile().set_contact_observer(&chron);
    int max_live = 0;
    for (int check = 0; check < 300; ++check) {
        ctx.pile().step(100);
        expect_views_agree(ctx.pile(), chron);
        for (int32_t i = 0; i < ctx.pile().grain_count(); ++i) {
            const std::vector<ContactState> cs = ctx.pile().contacts_in_formation_order(i);
            max_live = std::max<int>(max_live, static_cast<int>(cs.size()));
            for (size_t k = 1; k < cs.size(); ++k) {
                EXPECT_LT(cs[k - 1].formed_order, cs[k].formed_order);
                EXPECT_LE(cs[k - 1].formed_step, cs[k].formed_step);
            }
        }
    }
    expect_well_formed(chron.log());
    EXPECT_GE(max_live, 3);  // the check exercised ordering among several live contacts
    EXPECT_EQ(chron.births() - chron.deaths(), ctx.pile().stats().contacts);
}
