// Grains of their own diameter and mass (GrainInit::diameter, GrainInit::mass): the
// contact of unequal disks against the analytic collision of their effective mass,
// a settled bidisperse pile in force balance, exact save/restore and twin runs, and
// the time-step check with the lightest grains.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "pile_fixture.h"

using namespace arches;
using arches::testing::PileContext;

namespace {

constexpr int kEntryPhases = 32;  // as tests/scene/test_collisions.cpp

struct Disk {
    double diameter, mass;
};

// The paper's law, gravity off, two disks approaching along x with zero total
// momentum at relative speed v0 = 1, first touch `phase` of a step after step 5;
// or, with `wall`, disk a falling onto the floor at speed 1.
struct Collision {
    double duration = 0.0, restitution = 0.0;
};
Collision collide(const PileDef& base, Disk a, Disk b, bool wall, double phase) {
    PileDef def = base;
    def.gravity_x = 0.0;
    def.gravity_z = 0.0;
    def.box_width = 10.0;
    Pile pile(def);
    const double Ra = 0.5 * a.diameter, Rb = 0.5 * b.diameter, v0 = 1.0;
    const double start_gap = (5.0 + phase) * v0 * def.time_step;
    auto gap = [&]() {
        if (wall) return pile.grain(0).z - Ra - pile.configuration().box_z;
        return pile.grain(1).x - pile.grain(0).x - (Ra + Rb);
    };
    auto approach = [&]() { return wall ? -pile.grain(0).vz : pile.grain(0).vx - pile.grain(1).vx; };
    GrainInit ga;
    ga.diameter = a.diameter;
    ga.mass = a.mass;
    if (wall) {
        ga.x = 5.0;
        ga.z = Ra + start_gap;
        ga.vz = -v0;
        pile.add_grain(ga);
    } else {
        GrainInit gb;
        gb.diameter = b.diameter;
        gb.mass = b.mass;
        ga.x = 5.0 - Ra - 0.5 * start_gap;
        gb.x = 5.0 + Rb + 0.5 * start_gap;
        ga.z = gb.z = 5.0;
        ga.vx = v0 * b.mass / (a.mass + b.mass);
        gb.vx = -v0 * a.mass / (a.mass + b.mass);
        pile.add_grain(ga);
        pile.add_grain(gb);
    }
    double g_prev = gap(), t_prev = pile.time(), t_begin = NAN;
    for (int k = 0; k < 100000; ++k) {
        pile.step(1);
        const double g = gap(), t = pile.time();
        if (std::isnan(t_begin) && g < 0.0) t_begin = t_prev + (t - t_prev) * g_prev / (g_prev - g);
        if (!std::isnan(t_begin) && g >= 0.0) {
            const double t_end = t_prev + (t - t_prev) * g_prev / (g_prev - g);
            return {t_end - t_begin, -approach() / v0};
        }
        g_prev = g;
        t_prev = t;
    }
    ADD_FAILURE() << "the collision did not end";
    return {};
}

Collision phase_averaged(const PileDef& def, Disk a, Disk b, bool wall) {
    Collision c;
    for (int k = 0; k < kEntryPhases; ++k) {
        const Collision m = collide(def, a, b, wall, (k + 0.5) / kEntryPhases);
        c.duration += m.duration / kEntryPhases;
        c.restitution += m.restitution / kEntryPhases;
    }
    return c;
}

// The tolerance of Collisions.PaperParametersMatchTheAnalyticCollision: the half-step
// dashpot errs by 2 beta^2 dt t_c in ln e (beta = gamma_n / (2 m_eff)), the duration
// by less than a step.
void expect_analytic(const PileDef& def, const Collision& measured, double m_eff) {
    const HeadOnCollision exact = analytic_head_on(def.contact_law, m_eff);
    const double beta = def.contact_law.normal_damping / (2.0 * m_eff);
    EXPECT_LT(std::fabs(std::log(measured.restitution / exact.restitution)),
              2.0 * beta * beta * def.time_step * exact.duration);
    EXPECT_LT(std::fabs(measured.duration - exact.duration), def.time_step);
}

DepositionDef bidisperse_deposition(int32_t n, uint64_t seed) {
    DepositionDef dep;
    dep.grain_count = n;
    dep.seed = seed;
    dep.sizes.kind = SizeDistributionKind::Bidisperse;
    dep.sizes.ratio = 1.4;
    dep.sizes.fraction = 0.5;
    return dep;
}

}  // namespace

// d = 1 and 1.4, masses by area (1 and 1.96): m_eff = 1.96 / 2.96 = 0.662. Its damped
// contact lasts 9.95e-3 against 9.47e-3 for equal unit disks (m_eff = 0.5): ~5 steps
// apart, outside the one-step tolerance, so the pair must be resolved with its own masses.
TEST(Polydisperse, UnequalDisksCollideAsTheirEffectiveMass) {
    const PileDef def;
    const Disk small{1.0, 1.0}, large{1.4, 1.96};
    expect_analytic(def, phase_averaged(def, small, large, false), small.mass * large.mass / (small.mass + large.mass));
}

// A small disk (d = 0.7, m = 0.49) on the floor: the wall is of infinite mass, m_eff = m;
// the overlap is the disk's own radius minus its height.
TEST(Polydisperse, SmallDiskHitsTheFloorAsItsOwnMass) {
    const PileDef def;
    const Disk small{0.7, 0.49};
    expect_analytic(def, phase_averaged(def, small, small, true), small.mass);
}

// A bidisperse pile of 1000 grains (50:50, ratio 1.4, masses by area) settled to
// 1e-7 mg: the box carries sum m_i g to 1e-6 relative (the reasoning of
// SettledPile.CarriesItsWeightAndBalancesEveryHeldGrain: the sum of net forces is below
// N 1e-7 mg = 1e-7 relative of a weight ~1000 mg), and every grain's torque rebuilt with its
// own lever arm R_i from the snapshot's contacts is the engine's.
TEST(Polydisperse, SettledBidispersePileCarriesItsWeight) {
    PileDef def;
    def.box_width = 12.39 * std::sqrt(1000.0 / 512.0);  // the paper's aspect ratio
    PileContext ctx(def);
    ctx.deposit(bidisperse_deposition(1000, 3));
    RestCriterion rest;
    rest.max_net_force = 1e-7;
    const RestResult r = ctx.settle(rest);
    ASSERT_TRUE(r.at_rest) << "not at rest after t = " << r.elapsed;
    const Configuration c = ctx.pile().configuration();
    ASSERT_EQ(c.diameters.size(), 1000u);
    ASSERT_EQ(c.masses.size(), 1000u);
    const double weight = std::accumulate(c.masses.begin(), c.masses.end(), 0.0);  // |g| = 1
    const arches::testing::WallForceSum w = arches::testing::sum_wall_forces(c);
    EXPECT_NEAR(w.vertical(), weight, 1e-6 * weight);
    EXPECT_NEAR(w.floor_x + w.left_x + w.right_x, 0.0, 1e-6 * weight);

    std::vector<double> torque(c.grains.size(), 0.0);
    for (const ContactState& k : c.contacts) {
        torque[k.i] += radius_of(c, k.i) * k.tangential_force;
        if (!is_wall(k.j)) torque[k.j] += radius_of(c, k.j) * k.tangential_force;
    }
    for (int32_t i = 0; i < ctx.pile().grain_count(); ++i) {
        double fx, fz, tq;
        ctx.pile().net_force(i, fx, fz, tq);
        // Contact forces are <= ~40 mg: summed in another order they differ by ~1e-14 mgd.
        EXPECT_NEAR(torque[i], tq, 1e-11) << "grain " << i;
    }
}

// Save, continue, restore into a new pile, continue the same: the same bits; two
// piles built alike are alike; the sizes are part of the state hash.
TEST(Polydisperse, SaveRestoreIsExactAndTwinRunsAreIdentical) {
    const PileDef def;
    PileContext a(def), b(def);
    a.deposit(bidisperse_deposition(300, 5));
    b.deposit(bidisperse_deposition(300, 5));
    a.pile().step(5000);
    b.pile().step(5000);
    EXPECT_EQ(a.pile().state_hash(), b.pile().state_hash());
    const PileState saved = a.pile().save_state();
    ASSERT_EQ(saved.diameters.size(), 300u);
    a.pile().step(3000);
    Pile restored(def);
    restored.restore_state(saved);
    restored.step(3000);
    EXPECT_EQ(restored.state_hash(), a.pile().state_hash());
    EXPECT_EQ(restored.configuration().diameters, a.pile().configuration().diameters);
    EXPECT_EQ(restored.configuration().masses, a.pile().configuration().masses);

    // The same positions and velocities with every grain of size d hash differently.
    PileState same_sized = saved;
    same_sized.diameters.clear();
    same_sized.masses.clear();
    Pile mono(def);
    mono.restore_state(same_sized);
    Pile poly(def);
    poly.restore_state(saved);
    EXPECT_NE(mono.state_hash(), poly.state_hash());
    EXPECT_TRUE(mono.configuration().diameters.empty());
    EXPECT_TRUE(mono.save_state().diameters.empty());
}

// A monodisperse deposition through the sized path is the same pile as before: no
// sizes in its snapshot or state (what keeps every pinned hash).
TEST(Polydisperse, MonodisperseDepositionCarriesNoSizes) {
    PileContext ctx;
    ctx.deposit({});
    EXPECT_TRUE(ctx.pile().configuration().diameters.empty());
    EXPECT_TRUE(ctx.pile().save_state().masses.empty());
}

// The lightest grain sets the time step: with k_n = 1e5 and dt = 1e-4 two grains of
// m = 0.005 (m_eff = 0.0025) touch for pi sqrt(m_eff / k_n) ~ 5e-4, 5 steps < 10; and
// the dashpot gamma_n dt = 0.03 > m_eff. Either refuses the grain.
TEST(Polydisperse, TooLightAGrainIsRefused) {
    Pile pile(PileDef{});
    GrainInit g;
    g.x = 5.0;
    g.z = 5.0;
    g.mass = 0.005;
    EXPECT_THROW(pile.add_grain(g), InvalidParameter);
    EXPECT_EQ(pile.grain_count(), 0);
    g.mass = 0.5;  // m_eff = 0.25: 157 steps, gamma dt = 0.03 < 0.25
    EXPECT_NO_THROW(pile.add_grain(g));
    GrainInit bad = g;
    bad.x = 7.0;
    bad.diameter = -1.0;
    EXPECT_THROW(pile.add_grain(bad), InvalidParameter);
}
