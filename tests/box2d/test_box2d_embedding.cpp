// Fidelity of the b2World embedding (float32 positions, Box2D's symplectic
// Euler) against the analytic collision and the double-precision engine, and the
// behaviour the embedding promises: chronology events, histories carried over
// from a saved configuration, an application body resting on the pile.
// The numbers printed here are the ones quoted in docs/embedding.md.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "arches/arch_finder.h"
#include "arches/box2d/granular_pile.h"
#include "arches/errors.h"
#include "arches/packing_fraction.h"
#include "arches/pile.h"
#include "arches/scene.h"
#include "arches/supports.h"

namespace {

using arches::box2d::GranularDef;
using arches::box2d::GranularPile;

// The chronology's per-grain lists equal the snapshot's contacts sorted by formation.
void expect_chronology_matches(const arches::ContactChronology& chronology, const arches::Configuration& c) {
    for (int32_t i = 0; i < static_cast<int32_t>(c.grains.size()); ++i) {
        std::vector<std::pair<uint64_t, int32_t>> mine;
        for (const auto& k : c.contacts)
            if (k.i == i || k.j == i) mine.push_back({k.formed_order, k.i == i ? k.j : k.i});
        std::sort(mine.begin(), mine.end());
        const std::vector<int32_t> logged = chronology.contacts_in_formation_order(i);
        ASSERT_EQ(logged.size(), mine.size()) << "grain " << i;
        for (size_t k = 0; k < mine.size(); ++k) EXPECT_EQ(logged[k], mine[k].second) << "grain " << i;
    }
}

// Initial surface gap [d]: not a multiple of v0 dt, so that the first overlap
// is not decided by rounding (the phase of the first step inside the contact
// changes the discrete restitution by ~1%).
constexpr double kHeadOnGap = 1.37e-3;

// Steps until the pile has touched and every contact has ended again.
void step_through_the_collision(GranularPile& pile) {
    bool touched = false;
    for (int k = 0; k < 100000; ++k) {
        pile.step();
        const int32_t contacts = pile.stats().contacts;
        if (contacts > 0) touched = true;
        if (touched && contacts == 0) break;
    }
}

// Head-on collision through the embedding, gravity off: returns the restitution.
double embedded_head_on(bool wall, double dt, double centre = 5.0, double v0 = 1.0) {
    b2World world(b2Vec2(0.0f, 0.0f));
    GranularDef def;
    def.time_step = dt;
    GranularPile pile(&world, def);
    if (wall) {
        pile.add_box({});
        pile.add_grain({6.0, 0.5 + kHeadOnGap, 0.0, -v0});
    } else {
        pile.add_grain({centre - 0.5 - 0.5 * kHeadOnGap, centre, 0.5 * v0, 0.0});
        pile.add_grain({centre + 0.5 + 0.5 * kHeadOnGap, centre, -0.5 * v0, 0.0});
    }
    step_through_the_collision(pile);
    if (wall) return pile.grain_body(0)->GetLinearVelocity().y / v0;
    return (pile.grain_body(1)->GetLinearVelocity().x - pile.grain_body(0)->GetLinearVelocity().x) / v0;
}

// The same collision integrated, in double, with the scheme Box2D applies to a
// body pushed by a PreSolve force: v += F(x_n, v_n)/m dt, then x += v dt.
double symplectic_euler_head_on(double effective_mass, double dt, double v0 = 1.0) {
    const arches::ContactLawDef law;
    double gap = kHeadOnGap, v = -v0;  // gap > 0 apart; v = d gap / dt
    bool touched = false;
    for (int k = 0; k < 1000000; ++k) {
        const double overlap = -gap;
        if (overlap > 0.0) touched = true;
        if (touched && overlap <= 0.0) break;
        const double f = overlap > 0.0 ? law.normal_stiffness * overlap - law.normal_damping * v : 0.0;
        v += f / effective_mass * dt;
        gap += v * dt;
    }
    return v / v0;
}

TEST(Box2dEmbedding, HeadOnRestitutionMatchesAnalytic) {
    const arches::ContactLawDef law;
    for (double dt : {1e-4, 5e-5}) {
        const double e_pair = arches::analytic_head_on(law, 0.5).restitution;  // 0.058
        const double e_wall = arches::analytic_head_on(law, 1.0).restitution;  // 0.18
        const double b_pair = embedded_head_on(false, dt), b_wall = embedded_head_on(true, dt);
        const double b_origin = embedded_head_on(false, dt, 0.0);
        const double s_pair = symplectic_euler_head_on(0.5, dt), s_wall = symplectic_euler_head_on(1.0, dt);
        std::printf("dt %.0e restitution grain-grain: analytic %.5f, symplectic Euler %.5f, b2World %.5f\n", dt,
                    e_pair, s_pair, b_pair);
        std::printf("dt %.0e restitution grain-grain at the origin: b2World %.5f\n", dt, b_origin);
        std::printf("dt %.0e restitution grain-wall:  analytic %.5f, symplectic Euler %.5f, b2World %.5f\n", dt,
                    e_wall, s_wall, b_wall);
        // The embedding is exactly Box2D's scheme driven by the law. Near the
        // origin float32 positions (spacing 6e-8 d) keep it within 2e-3 of the
        // double-precision recurrence (measured 4e-4 and 7e-4); at x = 5 d the
        // spacing is 4.8e-7 d, ~1% of the motion in one step (v dt / 2 = 5e-5 d),
        // which moves the discrete restitution by ~1% (measured 0.7%).
        EXPECT_NEAR(b_origin, s_pair, 2e-3 * s_pair);
        EXPECT_NEAR(b_pair, s_pair, 0.02 * s_pair);
        EXPECT_NEAR(b_wall, s_wall, 2e-3 * s_wall);
        // The scheme's own error: the dashpot sees v_n, half a step behind the
        // positions, which adds damping of relative size O(omega dt), with
        // omega dt = 0.045 (pair) at dt = 1e-4; the damping ratio 0.67 makes e
        // sensitive to it. Measured: pair -10.7% at dt = 1e-4, -3.3% at 5e-5;
        // wall -0.9% and -0.7% (its omega is sqrt(2) smaller).
        EXPECT_NEAR(b_pair, e_pair, 0.12 * (dt / 1e-4) * e_pair);
        EXPECT_NEAR(b_wall, e_wall, 0.03 * e_wall);
        EXPECT_LT(b_pair, e_pair);  // the half-step lag only ever adds dissipation
    }
}

// Unequal disks through the embedding, near the origin (float spacing 6e-8 d): d = 1
// and 1.4, masses by area (1 and 1.96), zero total momentum. The embedding is Box2D's
// scheme driven by the law, so it follows the double-precision recurrence for their
// m_eff = 0.662 within the 2e-3 of the equal pair at the origin (measured 0.10063
// against 0.10061); the equal pair's m_eff = 0.5 gives 0.052, far outside it.
TEST(Box2dEmbedding, UnequalDisksCollideAsTheirEffectiveMass) {
    const double dt = 1e-4, v0 = 1.0, ma = 1.0, mb = 1.96, m_eff = ma * mb / (ma + mb);
    b2World world(b2Vec2(0.0f, 0.0f));
    GranularDef def;
    def.time_step = dt;
    GranularPile pile(&world, def);
    pile.add_grain({-0.5 - 0.5 * kHeadOnGap, 0.0, v0 * mb / (ma + mb), 0.0, 0.0, 0.0, 1.0, ma});
    pile.add_grain({0.7 + 0.5 * kHeadOnGap, 0.0, -v0 * ma / (ma + mb), 0.0, 0.0, 0.0, 1.4, mb});
    step_through_the_collision(pile);
    const double e = (pile.grain_body(1)->GetLinearVelocity().x - pile.grain_body(0)->GetLinearVelocity().x) / v0;
    const double expected = symplectic_euler_head_on(m_eff, dt);
    std::printf("unequal disks: restitution b2World %.5f, symplectic Euler %.5f (equal disks %.5f)\n", e, expected,
                symplectic_euler_head_on(0.5, dt));
    EXPECT_NEAR(e, expected, 2e-3 * expected);
    const arches::Configuration c = pile.configuration();
    ASSERT_EQ(c.diameters.size(), 2u);
    EXPECT_EQ(c.diameters[1], 1.4);
    EXPECT_EQ(c.masses[1], mb);
}

// The force applied in PreSolve acts in the same Step: a grain pressed into the
// floor by xi0 gains k_n xi0 dt / m in its first step (no one-step lag).
TEST(Box2dEmbedding, PreSolveForceActsInTheSameStep) {
    b2World world(b2Vec2(0.0f, 0.0f));
    GranularPile pile(&world, GranularDef{});
    pile.add_box({});
    const double xi0 = 1e-3;
    pile.add_grain({6.0, 0.5 - xi0});
    pile.step();
    const double expected = GranularDef{}.contact_law.normal_stiffness * xi0 * GranularDef{}.time_step;  // 0.01
    // float32 position 0.499 has spacing 3e-8: xi0 is known to 1e-4 relative.
    EXPECT_NEAR(pile.grain_body(0)->GetLinearVelocity().y, expected, 1e-3 * expected);
    EXPECT_FALSE(world.GetContinuousPhysics());
}

TEST(Box2dEmbedding, RejectsAWorldThatWouldCorruptContacts) {
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, GranularDef{});
    pile.add_box({});
    pile.add_grain({6.0, 3.0});
    world.SetContinuousPhysics(true);
    EXPECT_THROW(pile.step(), arches::InvalidParameter);
    world.SetContinuousPhysics(false);
    b2ContactListener other;
    world.SetContactListener(&other);
    EXPECT_THROW(pile.step(), arches::InvalidParameter);
    world.SetContactListener(nullptr);
    GranularDef bad;
    bad.time_step = -1.0;
    EXPECT_THROW(GranularPile(&world, bad), arches::InvalidParameter);
}

// ---- a small pile deposited both ways from the same dilute start ----

constexpr int32_t kGrains = 100;
constexpr double kSettleTime = 20.0;  // [sqrt(d/g)]: the double engine is at rest by then (checked below)

struct PileResult {
    double phi = 0.0;
    int32_t contacts = 0;
    int32_t rattlers = 0;               // grains with no stable pair of supports
    double ke_per_grain_held = 0.0;     // KE / N over grains with >= 2 contacts [mgd]
};

PileResult measure(const arches::Configuration& c) {
    PileResult r;
    r.phi = arches::measure_packing_fraction(c).phi;
    r.contacts = static_cast<int32_t>(c.contacts.size());
    r.rattlers = arches::find_supports(c).rattlers;
    // A grain rolling on the floor keeps its kinetic energy for ever (nothing
    // damps rolling, notes section 2.3): rest is judged on held grains only.
    std::vector<int32_t> count(c.grains.size(), 0);
    for (const auto& k : c.contacts) {
        ++count[static_cast<size_t>(k.i)];
        if (k.j >= 0) ++count[static_cast<size_t>(k.j)];
    }
    for (size_t i = 0; i < c.grains.size(); ++i) {
        if (count[i] < 2) continue;
        const auto& g = c.grains[i];
        r.ke_per_grain_held += 0.5 * (g.vx * g.vx + g.vz * g.vz) + 0.5 * c.grain_diameter * c.grain_diameter / 8.0 * g.omega * g.omega;
    }
    r.ke_per_grain_held /= static_cast<double>(c.grains.size());
    return r;
}

// Largest displacement between two snapshots over grains with >= 2 contacts
// (a rattler rolling on the floor keeps rolling: nothing damps rolling).
double max_held_displacement(const arches::Configuration& before, const arches::Configuration& after) {
    std::vector<int32_t> count(after.grains.size(), 0);
    for (const auto& k : after.contacts) {
        ++count[static_cast<size_t>(k.i)];
        if (k.j >= 0) ++count[static_cast<size_t>(k.j)];
    }
    double out = 0.0;
    for (size_t i = 0; i < after.grains.size(); ++i)
        if (count[i] >= 2)
            out = std::max(out, std::hypot(after.grains[i].x - before.grains[i].x, after.grains[i].z - before.grains[i].z));
    return out;
}

arches::Configuration dilute_start(uint64_t seed) {
    arches::Pile start(arches::PileDef{});
    arches::DepositionDef dep;
    dep.grain_count = kGrains;
    dep.seed = seed;
    arches::deposit_dilute(start, dep);
    return start.configuration();
}

PileResult settle_double(const arches::Configuration& start) {
    arches::Pile pile(arches::PileDef{});
    for (const auto& g : start.grains) pile.add_grain({g.x, g.z, g.vx, g.vz, g.omega, g.theta});
    pile.step(static_cast<int64_t>(kSettleTime / pile.def().time_step));
    return measure(pile.configuration());
}

class EmbeddedPile : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        world_ = std::make_unique<b2World>(b2Vec2(0.0f, -1.0f));
        pile_ = std::make_unique<GranularPile>(world_.get(), GranularDef{});
        chronology_ = std::make_unique<arches::ContactChronology>(kGrains);
        pile_->set_contact_observer(chronology_.get());
        pile_->add_box({});
        pile_->add_configuration(dilute_start(1));
        pile_->step(static_cast<int64_t>(kSettleTime / pile_->def().time_step));
    }
    static void TearDownTestSuite() {
        pile_.reset();
        chronology_.reset();
        world_.reset();
    }
    static std::unique_ptr<b2World> world_;
    static std::unique_ptr<GranularPile> pile_;
    static std::unique_ptr<arches::ContactChronology> chronology_;
};
std::unique_ptr<b2World> EmbeddedPile::world_;
std::unique_ptr<GranularPile> EmbeddedPile::pile_;
std::unique_ptr<arches::ContactChronology> EmbeddedPile::chronology_;

TEST_F(EmbeddedPile, PackingAndContactsMatchTheDoubleEngine) {
    const PileResult b2 = measure(pile_->configuration());
    const PileResult same = settle_double(dilute_start(1));
    const PileResult other2 = settle_double(dilute_start(2)), other3 = settle_double(dilute_start(3));
    const arches::box2d::GranularStats st = pile_->stats();
    std::printf("N=%d after t=%g: b2World phi %.4f contacts %d rattlers %d KE/N held %.2e (all %.2e), max overlap %.2e\n",
                kGrains, kSettleTime, b2.phi, b2.contacts, b2.rattlers, b2.ke_per_grain_held,
                st.kinetic_energy / kGrains, st.max_overlap);
    std::printf("  double engine, same start: phi %.4f contacts %d rattlers %d KE/N held %.2e\n", same.phi,
                same.contacts, same.rattlers, same.ke_per_grain_held);
    std::printf("  double engine, seeds 2, 3: phi %.4f %.4f contacts %d %d rattlers %d %d\n", other2.phi, other3.phi,
                other2.contacts, other3.contacts, other2.rattlers, other3.rattlers);
    // float32 rounding makes the b2World run a different realization of the
    // same deposition (the trajectories part within a few collisions), so the
    // tolerances are the seed-to-seed spread of the double engine at N = 100:
    // phi 0.78-0.81 (spread 0.025), contacts 170-181 (6%), rattlers 3-8.
    EXPECT_NEAR(b2.phi, same.phi, 0.03);
    EXPECT_NEAR(b2.contacts, same.contacts, 0.08 * same.contacts);
    EXPECT_NEAR(b2.rattlers, same.rattlers, 8);
    // At rest, judged on positions: Box2D's x += v dt in float32 drops any
    // increment below half a float spacing (ulp(8 d) / 2 = 4.8e-7 d), so grains
    // with |v| < ~5e-3 sqrt(gd) are frozen in place while the dashpot holds
    // their velocity at (spring imbalance) / gamma: the KE of this path has a
    // floor of ~1e-6 mgd per grain that is not motion (docs/embedding.md).
    const arches::Configuration before = pile_->configuration();
    pile_->step(static_cast<int64_t>(1.0 / pile_->def().time_step));
    const arches::Configuration after = pile_->configuration();
    const double max_move = max_held_displacement(before, after);
    std::printf("  b2World: largest displacement over one time unit %.2e d\n", max_move);
    // Held grains are frozen to a few float spacings (1e-6 d).
    EXPECT_LT(max_move, 1e-4);
    // Overlaps of a static pile are of order the weight above / k_n ~ 1e-4 d.
    EXPECT_LT(st.max_overlap, 2e-3);
}

TEST_F(EmbeddedPile, ChronologyFollowsTheRegistry) {
    const arches::Configuration c = pile_->configuration();
    const arches::box2d::GranularStats st = pile_->stats();
    EXPECT_EQ(chronology_->births(), st.births_total);
    EXPECT_EQ(chronology_->deaths(), st.deaths_total);
    EXPECT_EQ(chronology_->births() - chronology_->deaths(), static_cast<int64_t>(c.contacts.size()));
    EXPECT_GT(chronology_->births(), static_cast<int64_t>(c.contacts.size()));  // contacts did break on the way
    expect_chronology_matches(*chronology_, c);
    // The analysis runs on the demo's snapshot (rattler counts are compared
    // with the double engine in PackingAndContactsMatchTheDoubleEngine).
    const arches::Supports s = arches::find_supports(c);
    const arches::ArchStructure a = arches::find_arches(c, s);
    std::printf("supports: %d rattlers of %d; %zu arches, %d grains in arches\n", s.rattlers, kGrains,
                a.arches.size(), a.grains_in_arches);
    ASSERT_EQ(s.grains.size(), static_cast<size_t>(kGrains));
    EXPECT_GT(a.grains_in_arches, 0);  // a deposited pile of 100 grains has arches (measured 60 grains in 24)
}

// Carrying a settled double-engine pile into a b2World keeps its contacts, their
// formation order and its rest.
TEST(Box2dEmbedding, SavedConfigurationKeepsHistoryAndRest) {
    arches::Pile ref(arches::PileDef{});
    arches::DepositionDef dep;
    dep.grain_count = 60;
    arches::deposit_dilute(ref, dep);
    ref.step(150000);  // fall and settle first: the rest test ignores grains without contacts
    ASSERT_TRUE(arches::run_until_rest(ref).at_rest);
    const arches::Configuration saved = ref.configuration();

    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, GranularDef{});
    arches::ContactChronology chronology(60);
    pile.set_contact_observer(&chronology);
    pile.add_box({saved.box_width});
    pile.add_configuration(saved);
    pile.step(2000);  // 0.2 time units
    const arches::Configuration now = pile.configuration();
    int32_t kept = 0;
    for (const auto& c : now.contacts)
        for (const auto& o : saved.contacts)
            if (o.i == c.i && o.j == c.j && o.formed_order == c.formed_order) ++kept;
    std::printf("loaded pile: %zu contacts saved, %zu now, %d kept with their formation order\n",
                saved.contacts.size(), now.contacts.size(), kept);
    // float32 rounding of positions (~1e-6 d against overlaps of ~1e-5 d) may
    // open the lightest contacts at the top; the bulk of the network survives.
    EXPECT_GT(kept, static_cast<int32_t>(0.9 * saved.contacts.size()));
    // Still at rest: no grain slid or settled after the transfer (positions
    // within a float-rounded hair of the saved ones; see the KE floor above).
    const double max_move = max_held_displacement(saved, now);
    std::printf("loaded pile: largest displacement after 0.2 time units %.2e d\n", max_move);
    EXPECT_LT(max_move, 1e-4);
    // The chronology saw the adopted births first and in their old order.
    expect_chronology_matches(chronology, now);
}

// An application's dynamic box (Box2D's own solver) dropped on the pile comes to rest on it.
TEST_F(EmbeddedPile, DroppedBoxComesToRestOnThePile) {
    double top = 0.0;
    for (int32_t i = 0; i < kGrains; ++i) top = std::max<double>(top, pile_->grain_body(i)->GetPosition().y + 0.5);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(6.2f, static_cast<float>(top + 2.0));
    b2Body* box = world_->CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(1.5f, 0.5f);  // 3 d x 1 d
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 1.0f;  // mass 3 m: about three grains
    fd.friction = 0.5f;
    box->CreateFixture(&fd);
    pile_->step(static_cast<int64_t>(6.0 / pile_->def().time_step));
    const double bottom = box->GetPosition().y - 0.5;
    std::printf("box: top of pile %.3f, box bottom %.3f, box speed %.2e\n", top, bottom,
                box->GetLinearVelocity().Length());
    // At rest (free fall from 2 d would be at 2 sqrt(gd)), on the pile: its bottom
    // within a grain of the old top (the top layer may yield a little), not sunk.
    EXPECT_LT(box->GetLinearVelocity().Length(), 1e-2);
    EXPECT_GT(bottom, top - 1.0);
    EXPECT_LT(bottom, top + 0.1);
    world_->DestroyBody(box);
}

}  // namespace

namespace {

// An application's kinematic paddle (a plunger, Box2D's own solver against the
// grains) pushed 1.5 d into the pile: the grains give way through their
// law-driven contacts, without a blow-up.
TEST_F(EmbeddedPile, KinematicPaddlePushesThePile) {
    double top = 0.0;
    for (int32_t i = 0; i < kGrains; ++i) top = std::max<double>(top, pile_->grain_body(i)->GetPosition().y + 0.5);
    const arches::Configuration before = pile_->configuration();
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    bd.position.Set(3.0f, static_cast<float>(top + 0.6));
    b2Body* paddle = world_->CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(0.25f, 0.5f);
    paddle->CreateFixture(&shape, 1.0f);
    paddle->SetLinearVelocity(b2Vec2(0.0f, -0.5f));
    pile_->step(static_cast<int64_t>(3.2 / pile_->def().time_step));  // 1.6 d down: 1.5 d below the old top
    paddle->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    const arches::Configuration after = pile_->configuration();
    double moved = 0.0;
    for (size_t i = 0; i < after.grains.size(); ++i)
        moved = std::max(moved, std::hypot(after.grains[i].x - before.grains[i].x, after.grains[i].z - before.grains[i].z));
    std::printf("paddle: bottom %.3f d (pile top %.3f d), largest grain displacement %.3f d, max overlap %.2e d\n",
                paddle->GetPosition().y - 0.5, top, moved, pile_->stats().max_overlap);
    // The paddle went 1.5 d below the old top: grains under it had to move (measured 0.37 d).
    EXPECT_GT(moved, 0.3);
    // The pile's contacts stay ordinary: overlaps of a few weights / k_n, far from blow-up (0.1 d).
    EXPECT_LT(pile_->stats().max_overlap, 0.01);
    world_->DestroyBody(paddle);
}

}  // namespace

namespace {

// Same inputs, same bits: the registry's hash map is only ever iterated sorted,
// and Box2D's contact order is a pure function of the world's history.
TEST(Box2dEmbedding, TwinRunsAreBitIdentical) {
    auto run = []() {
        b2World world(b2Vec2(0.0f, -1.0f));
        GranularPile pile(&world, GranularDef{});
        arches::ContactChronology chronology(40);
        pile.set_contact_observer(&chronology);
        pile.add_box({});
        for (int k = 0; k < 40; ++k) pile.add_grain({0.8 + 1.1 * (k % 10), 0.7 + 1.2 * (k / 10), 0.01 * (k % 7), 0.0});
        pile.step(20000);
        return std::make_pair(pile.configuration(), chronology.log());
    };
    const auto a = run(), b = run();
    ASSERT_EQ(a.first.contacts.size(), b.first.contacts.size());
    ASSERT_EQ(a.second.size(), b.second.size());
    for (size_t i = 0; i < a.first.grains.size(); ++i) {
        EXPECT_EQ(a.first.grains[i].x, b.first.grains[i].x);
        EXPECT_EQ(a.first.grains[i].z, b.first.grains[i].z);
        EXPECT_EQ(a.first.grains[i].omega, b.first.grains[i].omega);
    }
    for (size_t k = 0; k < a.first.contacts.size(); ++k) {
        EXPECT_EQ(a.first.contacts[k].zeta, b.first.contacts[k].zeta);
        EXPECT_EQ(a.first.contacts[k].formed_order, b.first.contacts[k].formed_order);
    }
    for (size_t k = 0; k < a.second.size(); ++k) {
        EXPECT_EQ(a.second[k].step, b.second[k].step);
        EXPECT_EQ(a.second[k].order, b.second[k].order);
    }
    EXPECT_GT(a.first.contacts.size(), 40u);  // the grains did settle into contact
}

}  // namespace
