// Sleeping grains on the fast path (GrainFieldDef::sleep, docs/embedding.md
// "Sleeping"): a settled pile falls asleep, stops and keeps carrying its weight; a
// grain dropped on it, a grain removed from under it and a floor moved under it wake
// what they touch; while nothing sleeps the run keeps the bits of one without
// sleeping; twin runs through sleep and wake keep every bit; bad definitions are
// refused by name.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <memory>
#include <vector>

#include "arches/box2d/grain_field.h"
#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "arches/wall_loads.h"
#include "grain_field_helpers.h"

namespace {

using arches::box2d::GrainField;
using arches::box2d::GrainFieldDef;
using arches::box2d::GrainSleepDef;
using arches::box2d::test::chain_container;
using arches::box2d::test::field_def;

GrainSleepDef sleep_on(double speed = GrainSleepDef{}.speed) {
    GrainSleepDef s;
    s.enabled = true;
    s.speed = speed;
    s.wake_speed = 2.0 * speed;
    return s;
}

// n grains of the game preset (reduced units: d = m = g = 1) dropped from a loose
// grid into a chain U `width` wide.
struct Pile {
    b2World world{b2Vec2(0.0f, -1.0f)};
    b2Body* ground;
    std::unique_ptr<GrainField> field;
    int32_t n;

    Pile(int32_t grains, float width, const GrainSleepDef& sleep) : n(grains) {
        ground = chain_container(world, width, 60.0f);
        GrainFieldDef def = field_def(arches::box2d::game_preset());
        def.sleep = sleep;
        field = std::make_unique<GrainField>(&world, def);
        const int32_t columns = static_cast<int32_t>(width / 1.1f) - 1;
        for (int32_t k = 0; k < n; ++k)
            field->add_grain({0.7 + (k % columns) * 1.1 + 0.05 * ((k / columns) % 2), 0.7 + (k / columns) * 1.1});
    }
    // Steps until every grain sleeps (at most max_steps); returns the steps taken.
    int64_t until_asleep(int64_t max_steps) {
        int64_t s = 0;
        for (; s < max_steps && field->asleep_count() < field->grain_count(); s += 100) field->step(100);
        return s;
    }
    std::vector<double> positions() const {
        std::vector<double> p;
        for (int32_t i = 0; i < field->grain_count(); ++i) {
            p.push_back(field->grain(i).x);
            p.push_back(field->grain(i).z);
            p.push_back(field->grain(i).theta);
        }
        return p;
    }
};

// The frozen pile's support against its weight. A grain falls asleep at rest to
// within its oscillations: its speed stayed below v_s for a time much longer than
// a contact period, so its displacement from balance is at most v_s / omega and its
// net force at most m omega v_s, with omega the stiffest mode of the pile: the
// triangular lattice's sqrt(3) omega' of one pair (presets.h), omega' = sqrt(2)
// omega_0 with omega_0 = 2 pi f of the preset (m_eff = m / 2). The floor and walls
// then carry N m g to within N m sqrt(6) omega_0 v_s.
TEST(GrainSleep, ASettledPileFallsAsleepStopsAndKeepsCarryingItsWeight) {
    const double v_s = 1.0e-4;
    Pile pile(200, 20.0f, sleep_on(v_s));
    const int64_t steps = pile.until_asleep(60000);
    ASSERT_EQ(pile.field->asleep_count(), 200) << "after " << steps << " steps";
    const std::vector<double> before = pile.positions();
    pile.field->step(2000);
    EXPECT_EQ(pile.positions(), before);  // not integrated: the same bits
    EXPECT_EQ(pile.field->asleep_count(), 200);
    EXPECT_EQ(pile.field->stats().kinetic_energy, 0.0);
    const arches::WallLoads w = arches::measure_wall_loads(pile.field->configuration());
    const double omega0 = 2.0 * M_PI * arches::box2d::summarize(arches::box2d::game_preset()).frequency;
    const double bound = 200 * std::sqrt(6.0) * omega0 * v_s;
    EXPECT_NEAR(w.support_z(), 200.0, bound);
    EXPECT_NEAR(w.support_x(), 0.0, bound);
}

// While no grain sleeps, the run with sleeping on walks the pairs through the
// sleeping path's lists (GrainKernel's mask) and must keep every bit of the run
// without it: a pile collapsing for less than the sleep time.
TEST(GrainSleep, WhileNothingSleepsTheBitsAreThoseOfARunWithoutSleeping) {
    Pile off(200, 20.0f, GrainSleepDef{}), on(200, 20.0f, sleep_on());
    const double t_sleep = GrainSleepDef{}.time;  // [sqrt(d/g)]
    const int64_t steps = static_cast<int64_t>(0.9 * t_sleep / arches::box2d::game_preset().time_step);
    off.field->step(steps);
    on.field->step(steps);
    ASSERT_EQ(on.field->asleep_count(), 0);
    EXPECT_EQ(on.positions(), off.positions());
    EXPECT_EQ(on.field->stats().births_total, off.field->stats().births_total);
}

// A grain dropped from 4 d onto a sleeping pile near its left wall lands at about
// sqrt(8 g d) = 2.8 sqrt(gd), far above the wake speed: the grains it hits wake and
// pass the shock on while it is faster than the wake speed; with the default speeds
// the far side (x > 15 d) sleeps on. (With 1e-4 sqrt(gd) the whole pile wakes: the
// wave is weaker than that only after it has crossed it.) Then everything sleeps again.
TEST(GrainSleep, AGrainDroppedOnASleepingPileWakesWhatItHitsAndTheFarSideSleepsOn) {
    Pile pile(200, 20.0f, sleep_on());
    ASSERT_EQ((pile.until_asleep(60000), pile.field->asleep_count()), 200);
    double top = 0.0;
    for (int32_t i = 0; i < 200; ++i) top = std::max(top, pile.field->grain(i).z);
    const int64_t wakes = pile.field->wakes_total();
    pile.field->add_grain({2.0, top + 4.0});
    pile.field->step(static_cast<int64_t>(4.0 / arches::box2d::game_preset().time_step));  // 4 sqrt(d/g)
    EXPECT_GT(pile.field->wakes_total(), wakes);
    int32_t far_awake = 0;
    for (int32_t i = 0; i < 200; ++i)
        if (pile.field->grain(i).x > 15.0 && !pile.field->grain_asleep(i)) ++far_awake;
    EXPECT_EQ(far_awake, 0);
    ASSERT_EQ((pile.until_asleep(60000), pile.field->asleep_count()), 201);
    EXPECT_GT(pile.field->grain(200).z, top - 1.0);  // it rests on the pile, not in it
}

// A column of 10 grains asleep in a channel 1.05 d wide: its bottom grain removed,
// the grain above wakes at once (its contact ended), falls, and its contact with
// the next one ends in turn; the whole column comes down one diameter and sleeps.
TEST(GrainSleep, ARemovedGrainWakesTheGrainsItHeldAndTheColumnAboveComesDown) {
    b2World world(b2Vec2(0.0f, -1.0f));
    chain_container(world, 1.05f, 30.0f);
    GrainFieldDef def = field_def(arches::box2d::game_preset());
    def.sleep = sleep_on(1.0e-3);
    GrainField f(&world, def);
    for (int k = 0; k < 10; ++k) f.add_grain({0.525, 0.5 + 1.02 * k});
    for (int s = 0; s < 60000 && f.asleep_count() < 10; s += 100) f.step(100);
    ASSERT_EQ(f.asleep_count(), 10);
    const double top = f.grain(9).z;
    f.remove_grain(0);  // grain 9 takes index 0
    EXPECT_EQ(f.asleep_count(), 8);  // the removed one, and grain 1 that it held
    EXPECT_FALSE(f.grain_asleep(1));
    for (int s = 0; s < 60000 && f.asleep_count() < 9; s += 100) f.step(100);
    ASSERT_EQ(f.asleep_count(), 9);
    // One diameter down, to within the column's compression (9 contacts of at
    // most 10 m g each at the game preset's 40 layers per 5 % of d).
    EXPECT_NEAR(f.grain(0).z, top - 1.0, 9 * 10.0 / 40.0 * 0.05);
}

// The container raised by SetTransform under a sleeping pile (a static body has no
// velocity): the grains on its floor see their overlaps change by 0.01 d in one step,
// more than wake_speed dt, and wake.
TEST(GrainSleep, AFloorMovedUnderASleepingPileWakesTheGrainsOnIt) {
    Pile pile(200, 20.0f, sleep_on(1.0e-3));
    ASSERT_EQ((pile.until_asleep(60000), pile.field->asleep_count()), 200);
    pile.ground->SetTransform(b2Vec2(0.0f, 0.01f), 0.0f);
    pile.field->step(1);
    int32_t awake_on_floor = 0;
    for (int32_t i = 0; i < 200; ++i)
        if (pile.field->grain(i).z < 0.6 && !pile.field->grain_asleep(i)) ++awake_on_floor;
    EXPECT_GE(awake_on_floor, 15);  // the bottom layer: 20 d wide
}

// A dynamic box resting on the pile when it falls asleep: the sleeping grains keep
// their contacts with it, so it is carried at rest and its reaction is its weight.
TEST(GrainSleep, ABoxOnASleepingPileIsCarriedAtRest) {
    Pile pile(200, 20.0f, sleep_on(1.0e-3));
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(10.0f, 14.0f);
    b2Body* box = pile.world.CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(2.0f, 0.5f);
    box->CreateFixture(&shape, 1.0f);  // 4 d^2 of density 1: a weight of 4 m g
    ASSERT_EQ((pile.until_asleep(80000), pile.field->asleep_count()), 200);
    const b2Vec2 p0 = box->GetPosition();
    pile.field->step(2000);
    EXPECT_EQ(pile.field->asleep_count(), 200);
    EXPECT_NEAR(box->GetPosition().y, p0.y, 1.0e-3);
    double fx = 0.0, fz = 0.0, tq = 0.0;
    pile.field->body_reaction(box, fx, fz, tq);
    EXPECT_NEAR(fz, box->GetMass() * 1.0, 1.0e-2 * box->GetMass());
}

// A piston lowered into a sleeping pile slower than wake_speed: nothing moves fast
// enough for the speed rules, but each contact's normal force is watched from the
// step its grain fell asleep, and a grain wakes once one has changed by more than
// wake_force m g. So no sleeping grain's piston contact ever differs from its value
// at sleep by more than wake_force m g plus one step's growth k_n v dt (measured
// 0.249 of 0.257; without the rule the same push leaves one 3.4 m g off, and a
// faster one drove the overlaps into the max_overlap guard).
TEST(GrainSleep, ASlowPistonWakesTheGrainsItPressesByTheirForces) {
    Pile pile(200, 20.0f, sleep_on(1.0e-3));
    ASSERT_EQ((pile.until_asleep(60000), pile.field->asleep_count()), 200);
    double top = 0.0;
    for (int32_t i = 0; i < pile.n; ++i) top = std::max(top, pile.field->grain(i).z + 0.5);
    const double v = 5.0e-4;  // [sqrt(gd)], half the sleep speed: below every speed rule
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    bd.allowSleep = false;
    bd.position.Set(10.0f, static_cast<float>(top + 1.0 + 0.05));
    bd.linearVelocity.Set(0.0f, static_cast<float>(-v));
    b2Body* piston = pile.world.CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(3.0f, 1.0f);
    piston->CreateFixture(&shape, 1.0f);
    const arches::box2d::GranularDef law = arches::box2d::game_preset();
    const double wake_force = GrainSleepDef{}.wake_force, dt = law.time_step;
    const double step_growth = law.contact_law.normal_stiffness * v * dt;  // m = g = 1
    std::vector<double> at_sleep(static_cast<size_t>(pile.n), -1.0);  // F_n when first seen asleep
    double worst = 0.0, pressed = 0.0;
    const int64_t steps = static_cast<int64_t>(std::lround(200.0 / dt));  // 0.05 d of approach, 0.05 d of push
    for (int64_t s = 0; s < steps; ++s) {
        ASSERT_NO_THROW(pile.field->step(1)) << "at t = " << s * dt;
        for (const arches::box2d::BodyContact& c : pile.field->body_contacts()) {
            if (c.fixture->GetBody() != piston) continue;
            pressed = std::max(pressed, c.normal_force);
            double& f0 = at_sleep[static_cast<size_t>(c.grain)];
            if (!pile.field->grain_asleep(c.grain)) {
                f0 = -1.0;
                continue;
            }
            if (f0 < 0.0) f0 = c.normal_force;
            worst = std::max(worst, std::abs(c.normal_force - f0));
        }
    }
    EXPECT_GT(pressed, 2.0 * wake_force);  // the piston did press beyond the rule's threshold
    EXPECT_LE(worst, wake_force + 2.0 * step_growth);
    EXPECT_GT(pile.field->wakes_total(), 0);
}

// Determinism with sleeping: twin fields through settling, falling asleep, a grain
// dropped on them and waking again give the same bits and the same counts.
TEST(GrainSleep, TwinRunsThroughSleepAndWakeKeepEveryBit) {
    Pile a(200, 20.0f, sleep_on(1.0e-3)), b(200, 20.0f, sleep_on(1.0e-3));
    for (Pile* p : {&a, &b}) {
        p->until_asleep(60000);
        p->field->add_grain({3.0, 20.0});
        p->field->step(3000);
    }
    EXPECT_GT(a.field->wakes_total(), 0);
    EXPECT_EQ(a.positions(), b.positions());
    EXPECT_EQ(a.field->sleeps_total(), b.field->sleeps_total());
    EXPECT_EQ(a.field->wakes_total(), b.field->wakes_total());
    EXPECT_EQ(a.field->asleep_count(), b.field->asleep_count());
    EXPECT_EQ(a.field->stats().births_total, b.field->stats().births_total);
}

TEST(GrainSleep, BadDefinitionsAreRefusedByName) {
    auto refused = [](GrainSleepDef s, const char* name, float gravity = -1.0f) {
        b2World world(b2Vec2(0.0f, gravity));
        GrainFieldDef def = field_def(arches::box2d::game_preset());
        def.sleep = s;
        try {
            GrainField f(&world, def);
        } catch (const arches::InvalidParameter& e) {
            return std::string(e.what()).find(name) != std::string::npos;
        }
        return false;
    };
    GrainSleepDef s = sleep_on();
    s.wake_speed = 0.5 * s.speed;
    EXPECT_TRUE(refused(s, "grain_field.sleep.wake_speed"));
    s = sleep_on();
    s.time = 0.0;
    EXPECT_TRUE(refused(s, "grain_field.sleep.time"));
    s = sleep_on();
    s.speed = -1.0;
    EXPECT_TRUE(refused(s, "grain_field.sleep.speed"));
    s = sleep_on();
    s.wake_force = 0.0;
    EXPECT_TRUE(refused(s, "grain_field.sleep.wake_force"));
    EXPECT_TRUE(refused(sleep_on(), "grain_field.sleep.enabled", 0.0f));  // no gravity
}

}  // namespace
