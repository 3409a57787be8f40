// The equilibrium detector and the per-point tapping runner on small piles.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/equilibrium.h"
#include "arches/errors.h"
#include "arches/tapping.h"
#include "hand_made_configuration.h"

using namespace arches;

namespace {

// Settles `pile` with `det`; returns the outcome and leaves the pile there.
SettleOutcome settle(Pile& pile, EquilibriumDetector& det) {
    pile.set_contact_observer(&det);
    det.begin(pile.step_count(), pile.step_count());
    SettleOutcome o = SettleOutcome::Settling;
    while (o == SettleOutcome::Settling) {
        pile.step(det.steps_per_check());
        o = det.evaluate(pile);
    }
    pile.set_contact_observer(nullptr);
    return o;
}

// The window in steps at dt = 1e-4.
int64_t window_steps(const EquilibriumDef& eq) { return std::llround(eq.window / 1e-4); }

// A small system: 64 grains in a box 6 d wide (about 11 layers).
PointDef small_point(double gamma, int discard, int record) {
    PointDef def;
    def.pile.box_width = 6.0;
    def.deposition.grain_count = 64;
    def.deposition.seed = 7;
    def.gamma = gamma;
    def.taps_discard = discard;
    def.taps_record = record;
    return def;
}

}  // namespace

TEST(Equilibrium, GrainsAtRestWithoutContactsAreRattlersNotEquilibrium) {
    // Ten grains floating without gravity: no force, no speed, no contact. Every
    // grain is a rattler, so with the default 10% bound the pile never counts as
    // static (a pile in free flight after a strong tap looks exactly like this).
    PileDef def;
    def.gravity_z = 0.0;
    Pile pile(def);
    for (int k = 0; k < 10; ++k) pile.add_grain({1.0 + k, 5.0});
    EquilibriumDef eq;
    eq.max_settle_time = 2.0;
    EquilibriumDetector det(eq, def.time_step);
    EXPECT_EQ(settle(pile, det), SettleOutcome::Capped);
    EXPECT_EQ(det.last_check().rattlers, 10);
    EXPECT_EQ(pile.step_count(), 20000);  // the cap: 2.0 / 1e-4 steps
    // Allowing every grain to be a rattler, it is static after exactly one window
    // plus the first check (the stretch starts at the first quiet check).
    eq.max_rattler_fraction = 1.0;
    Pile pile2(def);
    for (int k = 0; k < 10; ++k) pile2.add_grain({1.0 + k, 5.0});
    EquilibriumDetector det2(eq, def.time_step);
    EXPECT_EQ(settle(pile2, det2), SettleOutcome::Equilibrium);
    EXPECT_EQ(pile2.step_count(), 100 + window_steps(eq));
}

TEST(Equilibrium, ARollingRattlerDoesNotHoldTheDecisionBack) {
    // One disk rolling without slip on the floor at 0.01 sqrt(gd): nothing damps
    // rolling, so it never stops (notes 2.3). As a rattler (1 contact) it is
    // excluded and the pile is static after one window; counted as load-bearing
    // (min_contacts = 1) its speed 0.01 > max_speed keeps it settling to the cap.
    PileDef def;
    EquilibriumDef eq;
    eq.require_at_rest = true;  // the speed condition is what a counted rolling disk fails
    eq.max_rattler_fraction = 1.0;
    eq.max_settle_time = 5.0;
    auto rolling_pile = [&] {
        auto pile = std::make_unique<Pile>(def);
        // Touching the floor; omega = -v/R: the contact point does not slip.
        pile->add_grain({2.0, 0.5, 0.01, 0.0, -0.01 / 0.5, 0.0});
        return pile;
    };
    auto p1 = rolling_pile();
    EquilibriumDetector det1(eq, def.time_step);
    EXPECT_EQ(settle(*p1, det1), SettleOutcome::Equilibrium);
    EXPECT_GT(p1->grain(0).vx, 0.009);  // still rolling
    eq.min_contacts = 1;
    auto p2 = rolling_pile();
    EquilibriumDetector det2(eq, def.time_step);
    EXPECT_EQ(settle(*p2, det2), SettleOutcome::Capped);
    EXPECT_NEAR(det2.last_check().max_speed, 0.01, 1e-3);  // rolling costs no energy
}

TEST(Equilibrium, DepositedPileSatisfiesEveryThresholdAtTheEnd) {
    PointDef def = small_point(3.0, 0, 1);
    Pile pile(def.pile);
    deposit_dilute(pile, def.deposition);
    EquilibriumDetector det(def.equilibrium, def.pile.time_step);
    ASSERT_EQ(settle(pile, det), SettleOutcome::Equilibrium);
    const EquilibriumCheck& c = det.last_check();
    EXPECT_LT(c.max_net_force, def.equilibrium.max_net_force);
    // Not a condition by default (require_at_rest = false), but a deposited pile comes to rest.
    EXPECT_LT(c.max_speed, 1e-3);
    EXPECT_EQ(c.sliding_contacts, 0);
    EXPECT_EQ(c.contact_changes, 0);
    // Independent check of the force balance through the public API.
    const auto rattler = EquilibriumDetector::rattlers(pile.configuration(), 2);
    for (int32_t i = 0; i < pile.grain_count(); ++i) {
        if (rattler[i]) continue;
        double fx, fz, t;
        pile.net_force(i, fx, fz, t);
        EXPECT_LT(std::hypot(fx, fz), 1e-3) << "grain " << i;
    }
    EXPECT_THROW(EquilibriumDetector(EquilibriumDef{0.0}, 1e-4), InvalidParameter);
}

TEST(Tapping, RunnerProducesSettledTapsAndResumesBitForBit) {
    const PointDef def = small_point(3.0, 1, 2);
    PointRunner a(def);
    a.start_fresh();
    std::vector<TapRecord> rec_a;
    while (!a.done())
        if (a.advance(1 << 30)) rec_a.push_back(a.last_record());
    ASSERT_EQ(rec_a.size(), 4u);  // deposition + 1 discarded + 2 recorded
    const int64_t pulse_steps = static_cast<int64_t>(std::ceil(1.0 / M_PI / 1e-4));
    for (const TapRecord& r : rec_a) {
        EXPECT_FALSE(r.capped) << "tap " << r.tap;
        // Random 2D disk packings with walls: 0.70 < phi < 0.91 (hexagonal 0.907).
        EXPECT_GT(r.phi, 0.70);
        EXPECT_LT(r.phi, 0.91);
        EXPECT_EQ(r.recorded, r.tap > 1);
        if (r.tap > 0) {
            EXPECT_GT(r.settle_steps, pulse_steps + window_steps(def.equilibrium));  // pulse + one window
        }
    }
    // A Gamma = 3 tap lifts the pile: contacts break and re-form.
    EXPECT_GT(rec_a[1].births, 10);

    // Interrupt a second runner mid-settle of tap 2, move its state into a third
    // runner (what a checkpoint does) and finish: the records must be bit-identical.
    PointRunner b(def);
    b.start_fresh();
    while (b.position().tap < 2) b.advance(1 << 30);
    b.advance(30000);  // mid-settle
    ASSERT_FALSE(b.done());
    PointRunner c(def);
    c.resume(b.pile().save_state(), b.position());
    std::vector<TapRecord> rec_c;
    while (!c.done())
        if (c.advance(1 << 30)) rec_c.push_back(c.last_record());
    ASSERT_EQ(rec_c.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(rec_c[k].tap, rec_a[k + 2].tap);
        EXPECT_EQ(rec_c[k].settle_steps, rec_a[k + 2].settle_steps);
        EXPECT_EQ(rec_c[k].phi, rec_a[k + 2].phi);  // exact: same bits
        EXPECT_EQ(rec_c[k].births, rec_a[k + 2].births);
    }
    EXPECT_EQ(c.pile().state_hash(), a.pile().state_hash());
}

TEST(Equilibrium, OnlyContactsAboveTheBearingForceMakeAGrainLoadBearing) {
    // Two grains side by side on the floor, touching each other lightly (1e-4 mg).
    // Counting every touching contact each has two (floor and neighbour); counting
    // only contacts above 0.01 mg each has one, the floor, and is a rattler.
    test::HandMadeConfiguration pair(6.0);
    const int32_t a = pair.grain(2.0, 0.5), b = pair.grain(3.0, 0.5);
    pair.contact(a, kFloor, 0, 1.0);
    pair.contact(b, kFloor, 1, 1.0);
    pair.contact(a, b, 2, 1e-4);
    const auto any = EquilibriumDetector::rattlers(pair.get(), 2);
    EXPECT_FALSE(any[a] || any[b]);
    const auto light = EquilibriumDetector::rattlers(pair.get(), 2, 0.01);
    EXPECT_TRUE(light[a] && light[b]);
    // A third grain resting on both (its weight over 2 cos 30 deg = 0.577 mg on each
    // contact) makes all three load-bearing again: each now has two bearing contacts.
    test::HandMadeConfiguration h(6.0);
    const int32_t p = h.grain(2.0, 0.5), q = h.grain(3.0, 0.5), c = h.grain(2.5, 0.5 + std::sqrt(0.75));
    const double fn = 1.0 / (2.0 * std::cos(M_PI / 6.0));
    h.contact(p, kFloor, 0, 1.5);
    h.contact(q, kFloor, 1, 1.5);
    h.contact(p, q, 2, 1e-4);
    h.contact(c, p, 3, fn);
    h.contact(c, q, 4, fn);
    const auto bearing = EquilibriumDetector::rattlers(h.get(), 2, 0.01);
    EXPECT_FALSE(bearing[p] || bearing[q] || bearing[c]);
    // Above the top grain's contact forces, it is a rattler.
    EXPECT_TRUE(EquilibriumDetector::rattlers(h.get(), 2, 0.6)[c]);
}

TEST(Equilibrium, AGrainRollingOnALightContactDoesNotHoldTheDecisionBack) {
    // A disk rolls without slip up the left wall, pressed onto it by a sideways
    // gravity of 1e-3 g: one contact, F_n = 1e-3 mg, and nothing damps the rolling,
    // so it keeps 0.01 sqrt(gd) for ever (the grain under an arch that rolls on
    // contacts carrying almost no force, notes 2.3). Counted as load-bearing
    // (min_contacts = 1, any touching contact bears) it holds the decision to the
    // cap; with min_bearing_force = 0.01 mg its contact bears nothing, it is a
    // rattler and the pile is static after one window.
    PileDef def;
    def.gravity_x = -1e-3;
    def.gravity_z = 0.0;
    EquilibriumDef eq;
    eq.require_at_rest = true;
    eq.min_contacts = 1;
    eq.max_rattler_fraction = 1.0;
    eq.max_settle_time = 5.0;
    auto rolling_pile = [&] {
        auto pile = std::make_unique<Pile>(def);
        // Contact point on the left, (-R, 0): no slip when vz - omega R = 0.
        pile->add_grain({0.5, 3.0, 0.0, 0.01, 0.01 / 0.5, 0.0});
        pile->step(2000);  // lands on the wall (0.2 time units)
        return pile;
    };
    eq.min_bearing_force = 0.0;
    auto p1 = rolling_pile();
    EquilibriumDetector det1(eq, def.time_step);
    EXPECT_EQ(settle(*p1, det1), SettleOutcome::Capped);
    EXPECT_EQ(det1.last_check().rattlers, 0);
    EXPECT_NEAR(det1.last_check().max_speed, 0.01, 1e-4);
    ASSERT_EQ(p1->configuration().contacts.size(), 1u);
    EXPECT_NEAR(p1->configuration().contacts[0].normal_force, 1e-3, 1e-5);

    eq.min_bearing_force = 0.01;
    auto p2 = rolling_pile();
    EquilibriumDetector det2(eq, def.time_step);
    EXPECT_EQ(settle(*p2, det2), SettleOutcome::Equilibrium);
    EXPECT_EQ(det2.last_check().rattlers, 1);
    EXPECT_EQ(p2->step_count(), 2000 + 100 + window_steps(eq));  // one check, then one window
    EXPECT_NEAR(p2->grain(0).vz, 0.01, 1e-4);         // still rolling
}

TEST(Equilibrium, KineticEnergyConditionHoldsTheRollingRattlerBack) {
    // The disk rolling on the floor at v = 0.01 (a rattler) carries
    // KE = m v^2 / 2 + I omega^2 / 2 = (1/2 + 1/4) m v^2 = 7.5e-5 mgd: a bound of
    // 1e-6 mgd per grain never holds, a bound of 1e-4 holds after one window.
    PileDef def;
    EquilibriumDef eq;
    eq.max_rattler_fraction = 1.0;
    eq.max_settle_time = 3.0;
    auto rolling_pile = [&] {
        auto pile = std::make_unique<Pile>(def);
        pile->add_grain({2.0, 0.5, 0.01, 0.0, -0.01 / 0.5, 0.0});
        return pile;
    };
    eq.max_kinetic_energy = 1e-6;
    auto p1 = rolling_pile();
    EquilibriumDetector det1(eq, def.time_step);
    EXPECT_EQ(settle(*p1, det1), SettleOutcome::Capped);
    EXPECT_NEAR(det1.last_check().kinetic_energy, 7.5e-5, 2e-6);
    eq.max_kinetic_energy = 1e-4;
    auto p2 = rolling_pile();
    EquilibriumDetector det2(eq, def.time_step);
    EXPECT_EQ(settle(*p2, det2), SettleOutcome::Equilibrium);
    EXPECT_EQ(p2->step_count(), 100 + window_steps(eq));
}

TEST(Equilibrium, APileInFlightAfterAStrongTapIsNotStatic) {
    // Gamma = 15.39 throws the pile: when the box is back at rest (end of the
    // pulse) the grains have left the floor, nearly all are rattlers and the
    // default criterion does not accept; it accepts only once the pile has landed.
    const PointDef def = small_point(15.39, 0, 1);
    PointRunner r(def);
    r.start_fresh();
    while (r.position().tap < 1) r.advance(1 << 30);
    const int64_t pulse_steps = static_cast<int64_t>(std::ceil(1.0 / (2.0 * def.frequency) / 1e-4));
    EquilibriumDetector det(def.equilibrium, def.pile.time_step);
    Pile flight(def.pile);
    flight.restore_state(r.pile().save_state());
    flight.set_contact_observer(&det);
    det.begin(flight.step_count(), flight.step_count());
    flight.step(pulse_steps);
    EXPECT_EQ(det.evaluate(flight), SettleOutcome::Settling);
    EXPECT_FALSE(det.last_check().quiet);
    EXPECT_GT(det.last_check().rattlers, 0.5 * def.deposition.grain_count);
    flight.set_contact_observer(nullptr);
    while (!r.done()) r.advance(1 << 30);
    const TapRecord& rec = r.last_record();
    EXPECT_FALSE(rec.capped);
    // The landed pile: few rattlers, every grain back in the box's column.
    EXPECT_LE(rec.rattlers, 0.1 * def.deposition.grain_count);
    EXPECT_GT(rec.settle_steps, pulse_steps + window_steps(def.equilibrium));
    EXPECT_LT(rec.column_height, 20.0);
}

TEST(Tapping, ResumeMidSettleIsBitExactWithEveryRule) {
    // Bearing contacts, the kinetic-energy bound and a short window together:
    // a runner interrupted in the middle of a settle and continued from its
    // Position and PileState gives the same records and the same pile.
    PointDef def = small_point(4.93, 0, 2);
    def.equilibrium.min_bearing_force = 0.01;
    def.equilibrium.max_kinetic_energy = 1e-6;
    def.equilibrium.window = 0.2;
    PointRunner a(def);
    a.start_fresh();
    std::vector<TapRecord> rec_a;
    while (!a.done())
        if (a.advance(1 << 30)) rec_a.push_back(a.last_record());
    ASSERT_EQ(rec_a.size(), 3u);
    PointRunner b(def);
    b.start_fresh();
    while (b.position().tap < 1) b.advance(1 << 30);
    b.advance(rec_a[1].settle_steps / 2);  // mid-settle of tap 1
    ASSERT_EQ(b.position().tap, 1);
    PointRunner c(def);
    c.resume(b.pile().save_state(), b.position());
    std::vector<TapRecord> rec_c;
    while (!c.done())
        if (c.advance(1 << 30)) rec_c.push_back(c.last_record());
    ASSERT_EQ(rec_c.size(), 2u);
    for (size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(rec_c[k].settle_steps, rec_a[k + 1].settle_steps);
        EXPECT_EQ(rec_c[k].phi, rec_a[k + 1].phi);
        EXPECT_EQ(rec_c[k].rattlers, rec_a[k + 1].rattlers);
    }
    EXPECT_EQ(c.pile().state_hash(), a.pile().state_hash());
}

TEST(Equilibrium, NewThresholdsAreValidated) {
    EquilibriumDef e;
    e.min_bearing_force = -1e-3;
    EXPECT_THROW(validate(e), InvalidParameter);
    e = EquilibriumDef{};
    e.max_kinetic_energy = -1.0;
    EXPECT_THROW(validate(e), InvalidParameter);
    e.max_kinetic_energy = std::nan("");
    EXPECT_THROW(validate(e), InvalidParameter);
}

TEST(Equilibrium, AClusterRollingWithoutSlidingDoesNotHoldTheDefaultBack) {
    // What held the capped taps back (docs/equilibrium.md): a grain resting on two
    // floor grains a small gap apart, the three moving as one, the floor grains
    // rolling on the floor (omega = -v/R) and the top one counter-rotating (+v/R),
    // so no contact point slips and nothing dissipates. Every grain has two
    // contacts that carry its weight, so no bearing threshold calls them rattlers;
    // forces balance and no contact slides or changes. With require_at_rest (the
    // pre-study default) the speed keeps the settle going to the cap; the default
    // accepts after one window, the cluster still rolling.
    PileDef def;
    Pile pile(def);
    const double r = 0.5, gap = 0.05, dx = 0.5 * (1.0 + gap);
    pile.add_grain({3.0, r});
    pile.add_grain({4.0 + gap, r});
    pile.add_grain({3.0 + dx, r + std::sqrt(1.0 - dx * dx)});
    EquilibriumDef rest;
    rest.require_at_rest = true;
    rest.max_rattler_fraction = 0.0;
    EquilibriumDetector at_rest(rest, def.time_step);
    ASSERT_EQ(settle(pile, at_rest), SettleOutcome::Equilibrium);  // a static three-grain arch
    PileState s = pile.save_state();
    const double v = 0.01;
    for (size_t k = 0; k < 3; ++k) {
        s.vx[k] = v;
        s.vz[k] = 0.0;
        s.omega[k] = (k == 2 ? 1.0 : -1.0) * v / r;
    }
    auto rolling = [&] {
        auto p = std::make_unique<Pile>(def);
        p->restore_state(s);
        return p;
    };
    rest.max_settle_time = 3.0;
    auto p1 = rolling();
    EquilibriumDetector d1(rest, def.time_step);
    EXPECT_EQ(settle(*p1, d1), SettleOutcome::Capped);
    EXPECT_NEAR(d1.last_check().max_speed, v, 1e-4);  // nothing damps the rolling
    EXPECT_EQ(d1.last_check().rattlers, 0);
    EXPECT_EQ(d1.last_check().sliding_contacts, 0);
    EXPECT_LT(d1.last_check().max_net_force, 1e-3);
    const EquilibriumDef def_eq;
    ASSERT_FALSE(def_eq.require_at_rest);
    auto p2 = rolling();
    EquilibriumDetector d2(def_eq, def.time_step);
    EXPECT_EQ(settle(*p2, d2), SettleOutcome::Equilibrium);
    EXPECT_EQ(p2->step_count() - s.step, 100 + window_steps(def_eq));
    EXPECT_NEAR(p2->grain(2).vx, v, 1e-4);  // still rolling
}
