// The fast path (arches/box2d/grain_field.h): grains stepped in double beside the
// application's b2World. Physics with tolerances derived from the scheme, no
// timing: the head-on collision against the law's analytic values, a grain at
// rest on a polygon, momentum exchanged with a free body, a pile on a plank,
// chain and edge fixtures, the chronology, twin-run determinism.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "arches/box2d/emitter.h"
#include "arches/box2d/grain_field.h"
#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "arches/supports.h"
#include "arches/wall_loads.h"
#include "grain_field_helpers.h"

namespace {

using arches::box2d::GrainField;
using arches::box2d::GrainFieldDef;
using arches::box2d::test::field_def;
using arches::box2d::test::Steps;
using arches::box2d::test::chain_container;
using arches::box2d::test::static_box;
using arches::box2d::test::through_the_collision;

int32_t contacts_at(const GrainField& f, int32_t grain) {
    int32_t n = 0;
    for (const auto& c : f.body_contacts()) n += c.grain == grain ? 1 : 0;
    return n;
}
}  // namespace

// Gravity off, two grains meet head-on at 1 sqrt(gd). Velocity Verlet with the
// dashpot at the half-step velocity (the engine's scheme): the discrete flow's
// damping differs from the continuum's by O(omega_0 dt), so ln e moves by a
// relative O(omega_0 dt) and the duration by O((omega_0 dt)^2) plus the whole
// step that quantises the end of the contact.
TEST(GrainField, HeadOnRestitutionAndDurationMatchTheLaw) {
    for (const bool soft : {false, true}) {
        const arches::box2d::GranularDef law = soft ? arches::box2d::soft_preset() : arches::box2d::paper_preset();
        b2World world(b2Vec2(0.0f, 0.0f));
        GrainField f(&world, field_def(law));
        Steps steps;
        f.set_contact_observer(&steps);
        const double gap = 1.37e-3;
        f.add_grain({-0.5 - gap, 0.0, 0.5, 0.0});
        f.add_grain({0.5 + gap, 0.0, -0.5, 0.0});
        through_the_collision(f);
        const double e = (f.grain(1).vx - f.grain(0).vx) / 1.0;
        const double duration = static_cast<double>(steps.end - steps.begin) * law.time_step;
        const arches::HeadOnCollision a = arches::analytic_head_on(law.contact_law, 0.5);
        const double w0dt = std::sqrt(law.contact_law.normal_stiffness / 0.5) * law.time_step;
        std::printf("head-on %s: e = %.5f (analytic %.5f), t_c = %.5f (analytic %.5f), omega_0 dt = %.4f\n",
                    soft ? "soft" : "paper", e, a.restitution, duration, a.duration, w0dt);
        EXPECT_NEAR(std::log(e), std::log(a.restitution), w0dt * std::fabs(std::log(a.restitution)));
        EXPECT_NEAR(duration, a.duration, 2.0 * law.time_step + w0dt * w0dt * a.duration);
        // Momentum of the pair: exactly opposite forces.
        EXPECT_NEAR(f.grain(0).vx + f.grain(1).vx, 0.0, 1e-15);
    }
}

// A grain at rest on a static polygon (its skin b2_polygonRadius included): the
// contact carries the weight, and the overlap is m g / k_n.
TEST(GrainField, GrainRestsOnAStaticPolygonWithItsWeight) {
    b2World world(b2Vec2(0.0f, -1.0f));
    const arches::box2d::GranularDef law = arches::box2d::soft_preset();
    b2Body* ground = static_box(world, 0.0, -1.0, 5.0, 1.0);
    GrainField f(&world, field_def(law));
    const double skin = b2_polygonRadius;
    f.add_grain({0.3, 0.5 + skin + 0.01, 0.0, 0.0});
    f.step(20000);  // 20 time units: the contact's decay time is ~1/(zeta omega_0) = 0.03
    const std::vector<arches::box2d::BodyContact> c = f.body_contacts();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].fixture, ground->GetFixtureList());
    EXPECT_NEAR(c[0].normal_force, 1.0, 1e-9);
    EXPECT_NEAR(c[0].overlap, 1.0 / law.contact_law.normal_stiffness, 1e-12);
    EXPECT_NEAR(c[0].nx, 0.0, 1e-12);
    EXPECT_NEAR(c[0].nz, -1.0, 1e-12);
    EXPECT_NEAR(f.grain(0).z, 0.5 + skin - 1.0 / law.contact_law.normal_stiffness, 1e-9);
    // The static body's reaction is recorded (and not applied: it is static).
    double fx, fz, tq;
    f.body_reaction(ground, fx, fz, tq);
    EXPECT_NEAR(fz, -1.0, 1e-9);
    EXPECT_NEAR(fx, 0.0, 1e-9);
}

// The same grain with FixtureSurface::Drawn touches the polygon's drawn outline:
// it rests lower by exactly the skin, with the same force and overlap.
TEST(GrainField, GrainRestsOnThePolygonsDrawnOutlineWhenAsked) {
    b2World world(b2Vec2(0.0f, -1.0f));
    const arches::box2d::GranularDef law = arches::box2d::soft_preset();
    static_box(world, 0.0, -1.0, 5.0, 1.0);
    GrainFieldDef def = field_def(law);
    def.fixture_surface = arches::box2d::FixtureSurface::Drawn;
    GrainField f(&world, def);
    f.add_grain({0.3, 0.51, 0.0, 0.0});
    f.step(20000);
    const std::vector<arches::box2d::BodyContact> c = f.body_contacts();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].normal_force, 1.0, 1e-9);
    EXPECT_NEAR(c[0].overlap, 1.0 / law.contact_law.normal_stiffness, 1e-12);
    EXPECT_NEAR(f.grain(0).z, 0.5 - 1.0 / law.contact_law.normal_stiffness, 1e-9);  // no skin
}

// A grain hits a free dynamic disk off-centre, gravity off. The grain's impulse
// and the body's are the same F dt per evaluation (opposite), so the total
// momentum is conserved but for Box2D's float32 body state: each of the n_c
// coupling steps of the contact stores the body's velocity and the applied force
// in float (relative rounding 2^-24 each), so |dP| <= ~2 n_c 2^-24 |p|.
TEST(GrainField, MomentumIsConservedWithAFreeBody) {
    b2World world(b2Vec2(0.0f, 0.0f));
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(2.0f, 0.3f);
    b2Body* disk = world.CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = 1.0f;
    disk->CreateFixture(&circle, 1.0f);
    const double M = disk->GetMass();
    const arches::box2d::GranularDef law = arches::box2d::paper_preset();
    GrainField f(&world, field_def(law));
    Steps steps;
    f.set_contact_observer(&steps);
    f.add_grain({0.0, 0.0, 1.0, 0.0});
    through_the_collision(f);
    const double px = f.grain(0).vx + M * disk->GetLinearVelocity().x;
    const double pz = f.grain(0).vz + M * disk->GetLinearVelocity().y;
    const double n_c = static_cast<double>(steps.end - steps.begin + 1);
    const double tol = 2.0 * n_c * std::ldexp(1.0, -24) * 1.0;
    std::printf("momentum after the hit: (%.3e, %.3e) against (1, 0); tolerance %.1e over %g steps; body v = (%g, %g), w = %g\n",
                px - 1.0, pz, tol, n_c, disk->GetLinearVelocity().x, disk->GetLinearVelocity().y,
                disk->GetAngularVelocity());
    EXPECT_NEAR(px, 1.0, tol);
    EXPECT_NEAR(pz, 0.0, tol);
    EXPECT_GT(disk->GetLinearVelocity().x, 0.05);  // it was pushed
    EXPECT_GT(disk->GetLinearVelocity().y, 0.0);   // hit below its centre: pushed up too
    EXPECT_NE(disk->GetAngularVelocity(), 0.0f);   // and spun by the friction at the contact point
}

// A pile of grains on a dynamic plank lying on a static ground (Box2D's own
// contact between plank and ground). At rest, the grains' reaction on the plank
// is their weight, and the plank neither sinks nor tilts.
// K = 1 couples every step; K = 8 steps the world at 8 dt (omega_b T ~ 0.2 for this
// plank: sqrt(11 k_n / 20 m) 8 dt), and the reaction at rest is the same weight.
class PlankCoupling : public ::testing::TestWithParam<int32_t> {};
INSTANTIATE_TEST_SUITE_P(GrainField, PlankCoupling, ::testing::Values(1, 8));

TEST_P(PlankCoupling, PlankCarriesThePilesWeight) {
    b2World world(b2Vec2(0.0f, -1.0f));
    static_box(world, 0.0, -1.0, 20.0, 1.0);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(0.0f, 0.25f);
    b2Body* plank = world.CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(6.0f, 0.25f);
    plank->CreateFixture(&box, 2.0f);  // 12 x 0.5 x 2 = 12 m
    // Side walls on the plank (the same body), so that the pile stays on it.
    b2PolygonShape wall;
    wall.SetAsBox(0.25f, 2.0f, b2Vec2(-6.25f, 1.75f), 0.0f);
    plank->CreateFixture(&wall, 2.0f);
    wall.SetAsBox(0.25f, 2.0f, b2Vec2(6.25f, 1.75f), 0.0f);
    plank->CreateFixture(&wall, 2.0f);
    GrainFieldDef def = field_def(arches::box2d::soft_preset());
    def.substeps_per_body_step = GetParam();
    GrainField f(&world, def);
    int32_t n = 0;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 11; ++col, ++n)
            f.add_grain({-5.3 + col * 1.05 + (row % 2) * 0.5, 1.1 + row * 1.0, 0.0, 0.0});
    f.step(30000 / GetParam());  // 30 time units
    double fx, fz, tq;
    f.body_reaction(plank, fx, fz, tq);
    std::printf("plank: reaction (%.6f, %.6f) against the weight of %d grains; KE %.2e; plank at z = %.5f, angle %.2e\n",
                fx, fz, n, f.stats().kinetic_energy, plank->GetPosition().y, plank->GetAngle());
    // At rest the grains' momentum no longer changes: their reaction on the plank
    // is their weight, up to the residual kinetic energy's forces.
    EXPECT_LT(f.stats().kinetic_energy, 1e-6 * n);
    EXPECT_NEAR(fz, -n, 1e-3 * n);
    EXPECT_NEAR(fx, 0.0, 1e-3 * n);
    EXPECT_NEAR(plank->GetPosition().y, 0.25, 0.02);  // Box2D's slop: 0.005 + skins 0.02
    EXPECT_NEAR(plank->GetAngle(), 0.0, 1e-3);
    // Every grain is on the plank's fixtures or on a grain: the contact forces on
    // the plank add up to the reaction.
    double sum = 0.0;
    for (const auto& c : f.body_contacts()) sum += -(c.normal_force * -c.nz + c.tangential_force * c.nx);
    EXPECT_NEAR(sum, fz, 1e-3 * n);
}

// The body's angular velocity enters the contact's relative velocity: a grain
// resting on top of a kinematic disk spinning counter-clockwise is dragged by the
// surface, which moves at -w R along x there, and spun clockwise by the friction.
TEST(GrainField, SpinningBodyDragsAGrainByItsSurfaceVelocity) {
    b2World world(b2Vec2(0.0f, -1.0f));
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    bd.position.Set(0.0f, 0.0f);
    bd.angularVelocity = 0.5f;
    b2Body* disk = world.CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = 2.0f;
    disk->CreateFixture(&circle, 0.0f);
    const arches::box2d::GranularDef law = arches::box2d::soft_preset();
    GrainField f(&world, field_def(law));
    f.add_grain({0.0, 2.5 - 1.0 / law.contact_law.normal_stiffness, 0.0, 0.0});
    f.step(50);  // 0.05 time units: the grain is still near the top
    const std::vector<arches::box2d::BodyContact> c = f.body_contacts();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_LT(f.grain(0).vx, 0.0);
    EXPECT_LT(c[0].tangential_force, 0.0);  // along t = (-n_z, n_x) = (1, 0) at the top: pushed to -x
    EXPECT_LT(f.grain(0).omega, 0.0);
    EXPECT_NEAR(c[0].nz, -1.0, 1e-3);
}

// A chain container (one-sided children, the inside on their right), a roof
// chain whose vertex a grain rests on, and a two-sided edge touched from below.
TEST(GrainField, ChainAndEdgeFixtures) {
    b2World world(b2Vec2(0.0f, -1.0f));
    // U from the top right, down, along the floor to the left, up: the right of each edge is inside.
    b2Body* ground = chain_container(world, 6.0f, 6.0f);
    // A roof "^" at x = 20: the grain sits on its vertex (two child edges meet there).
    const b2Vec2 roof[3] = {{22.0f, 0.0f}, {20.0f, 1.0f}, {18.0f, 0.0f}};
    b2ChainShape roof_chain;
    roof_chain.CreateChain(roof, 3, b2Vec2(23.0f, -0.5f), b2Vec2(17.0f, -0.5f));
    ground->CreateFixture(&roof_chain, 0.0f);
    // A two-sided edge at z = 10 over x in [30, 34], and a one-sided one at x in [40, 44]
    // whose solid side is up (a -> b to the left): a grain thrown up into the first
    // bounces back; a grain overlapping the second from behind feels nothing. (A grain
    // that crosses a one-sided edge from behind would meet it at an overlap of R when
    // its centre crosses the line, as in Box2D: one-sided edges are for surfaces whose
    // back grains do not reach.)
    b2EdgeShape two_sided;
    two_sided.SetTwoSided(b2Vec2(30.0f, 10.0f), b2Vec2(34.0f, 10.0f));
    ground->CreateFixture(&two_sided, 0.0f);
    b2EdgeShape one_sided;
    one_sided.SetOneSided(b2Vec2(45.0f, 10.0f), b2Vec2(44.0f, 10.0f), b2Vec2(40.0f, 10.0f), b2Vec2(39.0f, 10.0f));
    ground->CreateFixture(&one_sided, 0.0f);

    const arches::box2d::GranularDef law = arches::box2d::soft_preset();
    GrainField f(&world, field_def(law));
    int32_t n = 0;
    for (int k = 0; k < 10; ++k, ++n) f.add_grain({0.6 + 0.5 * k, 1.0 + 1.2 * k, 0.0, 0.0});
    f.add_grain({5.5, 0.5, 0.0, 0.0});  // in the container's corner: one floor and one wall contact
    ++n;
    const int32_t on_vertex = f.add_grain({20.0, 1.5 + 1e-3, 0.0, 0.0});
    const int32_t below_two = f.add_grain({32.0, 9.0, 0.0, 2.0});  // rises into the two-sided edge
    const int32_t below_one = f.add_grain({42.0, 9.7, 0.0, 0.0});  // 0.2 into the one-sided edge, from behind
    f.step(1);
    EXPECT_EQ(contacts_at(f, below_one), 0);
    f.step(19999);
    int32_t in_container = 0;
    for (int32_t i = 0; i < n; ++i) {
        const arches::GrainState g = f.grain(i);
        in_container += (g.x > 0.49 && g.x < 5.51 && g.z > 0.49 && g.z < 6.0) ? 1 : 0;
    }
    EXPECT_EQ(in_container, n);
    // The container's contact forces carry the weight of its grains (at rest).
    std::map<int32_t, int32_t> contacts_of;
    double container_load = 0.0;
    for (const auto& c : f.body_contacts()) {
        ++contacts_of[c.grain];
        if (c.fixture == ground->GetFixtureList()->GetNext()->GetNext()->GetNext())  // the container (created first)
            container_load += c.normal_force * -c.nz + c.tangential_force * c.nx;
    }
    EXPECT_NEAR(container_load, n, 1e-3 * n);
    // The grain on the roof's vertex: one contact (the vertex is one edge's), with its weight.
    EXPECT_EQ(contacts_of[on_vertex], 1);
    for (const auto& c : f.body_contacts()) {
        if (c.grain == on_vertex) {
            EXPECT_NEAR(c.normal_force, 1.0, 1e-6);
        }
    }
    EXPECT_NEAR(f.grain(on_vertex).x, 20.0, 1e-9);
    // The two-sided edge stopped its grain (it fell back below); the one-sided one ignored its grain.
    EXPECT_LT(f.grain(below_two).z, 10.0);
    EXPECT_NEAR(f.grain(below_one).vz, -20.0, 1e-9);  // in free fall from the start: 20 time units
    EXPECT_EQ(contacts_of[below_one], 0);
}

// The chronology observer sees every birth and death; its live lists equal the
// snapshot's grain-grain contacts and body_contacts() by formation order.
namespace {
// The chronology's per-grain lists equal the snapshot's contacts (grain-grain, then
// grain-fixture with j the fixture's id: they are body_contacts()) sorted by
// formation, and births - deaths the live contacts.
void expect_chronology_matches(const GrainField& f, const arches::ContactChronology& chronology) {
    const arches::Configuration c = f.configuration();
    const std::vector<arches::box2d::BodyContact> b = f.body_contacts();
    size_t with_bodies = 0;
    for (const auto& k : c.contacts) with_bodies += arches::is_body_contact(k.j) ? 1 : 0;
    EXPECT_EQ(with_bodies, b.size());
    for (int32_t i = 0; i < f.grain_count(); ++i) {
        std::vector<std::pair<uint64_t, int32_t>> mine;
        for (const auto& k : c.contacts)
            if (k.i == i || k.j == i) mine.push_back({k.formed_order, k.i == i ? k.j : k.i});
        std::sort(mine.begin(), mine.end());
        const std::vector<int32_t> logged = chronology.contacts_in_formation_order(i);
        ASSERT_EQ(logged.size(), mine.size()) << "grain " << i;
        for (size_t k = 0; k < mine.size(); ++k) EXPECT_EQ(logged[k], mine[k].second) << "grain " << i;
    }
    EXPECT_EQ(chronology.births() - chronology.deaths(), static_cast<int64_t>(c.contacts.size()));
}
}  // namespace

TEST(GrainField, ChronologyMatchesTheContacts) {
    b2World world(b2Vec2(0.0f, -1.0f));
    chain_container(world, 6.0f, 12.0f);
    GrainField f(&world, field_def(arches::box2d::soft_preset()));
    arches::ContactChronology chronology(40);
    f.set_contact_observer(&chronology);
    for (int k = 0; k < 40; ++k) f.add_grain({0.6 + (k % 5) * 1.1, 1.0 + (k / 5) * 1.1, 0.01 * (k % 3), 0.0});
    f.step(10000);
    EXPECT_GT(f.configuration().contacts.size(), 30u);
    EXPECT_GT(f.body_contacts().size(), 3u);
    expect_chronology_matches(f, chronology);
}

// A pile held only by an application's static bodies (a chain U: three child
// edges, ids kFirstBodyContact, -17, -18) has no floor or wall contact, so its
// supports are all body loads: at rest they carry its weight N m g (to the
// residual acceleration of a settled pile: 1e-9 N m g after 40 time units, when
// its kinetic energy is 5e-21 m g d), and their sum is the grains' force on the
// ground body that body_reaction() reports.
TEST(GrainField, TheBodiesOfASettledPileCarryItsWeight) {
    b2World world(b2Vec2(0.0f, -1.0f));
    b2Body* ground = chain_container(world, 6.0f, 12.0f);
    GrainField f(&world, field_def(arches::box2d::soft_preset()));
    const int n = 40;
    for (int k = 0; k < n; ++k) f.add_grain({0.6 + (k % 5) * 1.1, 1.0 + (k / 5) * 1.1, 0.01 * (k % 3), 0.0});
    f.step(40000);
    ASSERT_LT(f.stats().kinetic_energy, 1e-12 * n);  // at rest (at 20 time units a last slip still moved it)
    const arches::WallLoads w = arches::measure_wall_loads(f.configuration());
    EXPECT_EQ(w.floor.contacts + w.left.contacts + w.right.contacts, 0);
    ASSERT_EQ(w.bodies.size(), 3u);  // the floor edge and both sides
    int32_t contacts = 0;
    for (const arches::BodyLoad& b : w.bodies) {
        EXPECT_LE(b.id, arches::kFirstBodyContact);
        EXPECT_GT(b.id, arches::kFirstBodyContact - 3);
        contacts += b.contacts;
    }
    EXPECT_EQ(contacts, static_cast<int32_t>(f.body_contacts().size()));
    EXPECT_NEAR(w.support_z(), n, 1e-6 * n);
    EXPECT_NEAR(w.support_x(), 0.0, 1e-6 * n);
    double fx = 0.0, fz = 0.0, torque = 0.0;
    f.body_reaction(ground, fx, fz, torque);
    double bx = 0.0, bz = 0.0;
    for (const arches::BodyLoad& b : w.bodies) {
        bx += b.fx;
        bz += b.fz;
    }
    EXPECT_NEAR(bx, fx, 1e-6 * n);
    EXPECT_NEAR(bz, fz, 1e-6 * n);
}

// Box2D hands a destroyed body's memory to the next body it creates, and the field
// knows fixtures by address. A grain at rest on a box: the box destroyed and
// replaced by an identical one must give a new contact (a new id, a new formation
// number, one death and one birth), whether the application calls forget_body
// before DestroyBody or the field notices the missing box in a step between.
TEST(GrainField, ADestroyedBodysContactsDoNotPassToItsSuccessor) {
    for (const bool forget : {true, false}) {
        b2World world(b2Vec2(0.0f, -1.0f));
        b2Body* box = static_box(world, 0.0, -1.0, 5.0, 1.0);
        GrainField f(&world, field_def(arches::box2d::soft_preset()));
        arches::ContactChronology chronology(1);
        f.set_contact_observer(&chronology);
        f.add_grain({0.0, 0.6, 0.0, 0.0});
        f.step(5000);
        ASSERT_EQ(f.body_contacts().size(), 1u);
        const arches::box2d::BodyContact before = f.body_contacts()[0];
        const int64_t births = chronology.births(), deaths = chronology.deaths();
        ASSERT_EQ(births - deaths, 1);
        if (forget) {
            f.forget_body(box);
            EXPECT_TRUE(f.body_contacts().empty());
            EXPECT_EQ(chronology.deaths(), deaths + 1);  // ended at once
        }
        world.DestroyBody(box);
        if (!forget) {
            f.step(1);  // no box: the field retires its fixture, the contact ends
            EXPECT_TRUE(f.body_contacts().empty());
        }
        static_box(world, 0.0, -1.0, 5.0, 1.0);
        f.step(1);
        ASSERT_EQ(f.body_contacts().size(), 1u) << (forget ? "forget_body" : "a step between");
        const arches::box2d::BodyContact after = f.body_contacts()[0];
        // (Box2D 2.4.1's block allocator gives the new box's fixture the old one's
        // address here, in both branches: the case this guards against.)
        EXPECT_NE(after.id, before.id);
        EXPECT_GT(after.formed_order, before.formed_order);
        EXPECT_EQ(after.formed_step, f.step_count() - 1);
        EXPECT_EQ(chronology.births(), births + 1);
        EXPECT_EQ(chronology.deaths(), deaths + 1);
    }
    b2World world(b2Vec2(0.0f, -1.0f));
    b2World other(b2Vec2(0.0f, -1.0f));
    GrainField f(&world, field_def(arches::box2d::soft_preset()));
    EXPECT_THROW(f.forget_body(nullptr), arches::InvalidParameter);
    EXPECT_THROW(f.forget_body(static_box(other, 0.0, 0.0, 1.0, 1.0)), arches::InvalidParameter);
}

// The emitter and the sink work on a field as on a pile: grains poured into a chain
// U, a part of them removed, the chronology still equal to the contacts; twin runs
// give the same grains.
TEST(GrainField, EmitterAndRemovalKeepTheChronology) {
    auto run = [](arches::ContactChronology* chronology, int32_t& emitted, int32_t& removed) {
        b2World world(b2Vec2(0.0f, -1.0f));
        chain_container(world, 8.0f, 30.0f);
        GrainField f(&world, field_def(arches::box2d::soft_preset()));
        if (chronology) f.set_contact_observer(chronology);
        arches::box2d::EmitterDef e;
        e.region = {1.5, 6.5, 10.0, 20.0};  // clear of the walls' bounding boxes
        e.rate = 20.0;
        e.vz = -3.0;  // out of the region quickly
        e.max_grains = 80;
        arches::box2d::Emitter pour(e);
        emitted = removed = 0;
        for (int frame = 0; frame < 600; ++frame) {
            f.advance(1.0 / 60.0);
            emitted += pour.update(f, 1.0 / 60.0);
            if (frame == 400) removed += arches::box2d::remove_grains_in(f, {0.0, 4.0, 0.0, 30.0});
        }
        EXPECT_EQ(pour.emitted() + pour.skipped(), 80);
        if (chronology) expect_chronology_matches(f, *chronology);
        uint64_t h = 1469598103934665603ull;
        for (int32_t i = 0; i < f.grain_count(); ++i) {
            for (const double v : {f.grain(i).x, f.grain(i).z}) {
                uint64_t bits;
                std::memcpy(&bits, &v, sizeof bits);
                h = (h ^ bits) * 1099511628211ull;
            }
        }
        EXPECT_EQ(f.grain_count(), emitted - removed);
        return h;
    };
    arches::ContactChronology chronology(200);
    int32_t emitted, removed, emitted2, removed2;
    const uint64_t h = run(&chronology, emitted, removed);
    EXPECT_GE(emitted, 40);  // the others skipped: the region is crowded at this rate
    EXPECT_GT(removed, 10);
    EXPECT_LT(removed, 70);
    EXPECT_EQ(run(nullptr, emitted2, removed2), h);
    EXPECT_EQ(removed2, removed);
}

namespace {
// A run with a dynamic box dropped on grains, a kinematic rotating paddle and a
// chain floor: the hash of the grains' and bodies' state after it; `lead`:
// GrainFieldDef::motion_lead_steps, and its re-insertions into `moves`.
uint64_t twin_run(double lead = 0.0, int64_t* moves = nullptr) {
    b2World world(b2Vec2(0.0f, -1.0f));
    chain_container(world, 12.0f, 12.0f);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(4.0f, 9.0f);
    b2Body* box = world.CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(1.0f, 0.5f);
    box->CreateFixture(&shape, 1.0f);
    bd.type = b2_kinematicBody;
    bd.position.Set(9.0f, 8.0f);
    bd.angularVelocity = 1.0f;
    b2Body* paddle = world.CreateBody(&bd);
    shape.SetAsBox(1.5f, 0.2f);
    paddle->CreateFixture(&shape, 0.0f);
    GrainFieldDef def = field_def(arches::box2d::soft_preset());
    def.motion_lead_steps = lead;
    GrainField f(&world, def);
    for (int k = 0; k < 60; ++k) f.add_grain({0.6 + (k % 10) * 1.05, 0.6 + (k / 10) * 1.05, 0.0, 0.0});
    for (int frame = 0; frame < 120; ++frame) f.advance(1.0 / 60.0);
    if (moves) *moves = f.broadphase_moves();
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](double v) {
        uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
    };
    for (int32_t i = 0; i < f.grain_count(); ++i) {
        const arches::GrainState g = f.grain(i);
        for (const double v : {g.x, g.z, g.theta, g.vx, g.vz, g.omega}) mix(v);
    }
    mix(box->GetPosition().x);
    mix(box->GetPosition().y);
    mix(box->GetAngle());
    mix(static_cast<double>(f.stats().births_total));
    return h;
}
}  // namespace

TEST(GrainField, TwinRunsAreBitIdentical) { EXPECT_EQ(twin_run(), twin_run()); }

// Motion-predictive fat boxes change the candidates, never a contact: the same bits,
// with fewer re-insertions (the 60 grains fall 0.05 d apart and flow under the box:
// they move one way for many steps). A bad lead is refused by name.
TEST(GrainField, MotionLeadKeepsTheBitsWithFewerReinsertions) {
    int64_t plain = 0, led = 0;
    EXPECT_EQ(twin_run(0.0, &plain), twin_run(60.0, &led));
    EXPECT_GT(plain, 0);
    EXPECT_LT(led, plain);
    b2World world(b2Vec2(0.0f, -1.0f));
    GrainFieldDef def = field_def(arches::box2d::soft_preset());
    def.motion_lead_steps = -1.0;
    try {
        GrainField f(&world, def);
        ADD_FAILURE() << "a negative lead was accepted";
    } catch (const arches::InvalidParameter& e) {
        EXPECT_NE(std::string(e.what()).find("grain_field.motion_lead_steps"), std::string::npos) << e.what();
    }
    def.motion_lead_steps = 10.0;
    def.motion_lead_cap = 0.0;
    EXPECT_THROW(GrainField(&world, def), arches::InvalidParameter);
}

// The game loop: whole coupling steps of K dt per frame, the world stepped with
// them, and a refused definition.
TEST(GrainField, AdvanceTakesWholeCouplingSteps) {
    b2World world(b2Vec2(0.0f, -1.0f));
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(50.0f, 50.0f);
    b2Body* falling = world.CreateBody(&bd);
    b2CircleShape c;
    c.m_radius = 0.5f;
    falling->CreateFixture(&c, 1.0f);
    GrainFieldDef def = field_def(arches::box2d::soft_preset());  // dt = 1e-3
    def.substeps_per_body_step = 4;
    GrainField f(&world, def);
    f.add_grain({0.0, 0.0, 0.0, 0.0});
    for (int k = 0; k < 60; ++k) f.advance(1.0 / 60.0);
    EXPECT_EQ(f.step_count(), 1000);  // 250 couplings of 4 steps
    EXPECT_NEAR(f.time(), 1.0, 1e-12);
    EXPECT_NEAR(f.grain(0).vz, -1.0, 1e-12);  // free fall for 1 time unit
    EXPECT_NEAR(falling->GetLinearVelocity().y, -1.0, 1e-5);  // the world stepped 1 time unit too
    def.substeps_per_body_step = 0;
    EXPECT_THROW(GrainField(&world, def), arches::InvalidParameter);
}

// A live switch of law: the time goes on, the contact lives through it, the grain
// settles to the new law's overlap; a law for other grains is refused.
TEST(GrainField, SetContactLawKeepsTimeAndContact) {
    b2World world(b2Vec2(0.0f, -1.0f));
    static_box(world, 0.0, -1.0, 5.0, 1.0);
    const arches::box2d::GranularDef paper = arches::box2d::paper_preset();
    GrainField f(&world, field_def(paper));
    f.add_grain({0.0, 0.5 + b2_polygonRadius - 1.0 / paper.contact_law.normal_stiffness, 0.0, 0.0});
    f.step(1000);  // 0.1 time units
    const arches::box2d::GranularDef soft = arches::box2d::soft_preset();
    f.set_contact_law(soft);
    EXPECT_EQ(f.def().granular.time_step, soft.time_step);
    EXPECT_NEAR(f.time(), 0.1, 1e-12);
    f.step(5000);
    EXPECT_NEAR(f.time(), 5.1, 1e-12);
    EXPECT_EQ(f.step_count(), 6000);
    EXPECT_EQ(f.stats().births_total, 1);
    ASSERT_EQ(f.body_contacts().size(), 1u);
    EXPECT_NEAR(f.body_contacts()[0].overlap, 1.0 / soft.contact_law.normal_stiffness, 1e-9);
    arches::box2d::GranularDef other = soft;
    other.grain_diameter = 2.0;
    EXPECT_THROW(f.set_contact_law(other), arches::InvalidParameter);
    EXPECT_EQ(f.def().granular.time_step, soft.time_step);
    EXPECT_NEAR(f.time(), 5.1, 1e-12);
}

// A b2World::Step made by the application, not the field, moves the bodies without
// the grains' reactions: the field's next step says so, once (an application that
// catches it may go on), even with no grain touching anything; the field's own
// steps never trip it.
TEST(GrainField, AWorldSteppedByTheApplicationIsReportedOnce) {
    b2World world(b2Vec2(0.0f, -1.0f));
    const arches::box2d::GranularDef law = arches::box2d::soft_preset();
    GrainField f(&world, field_def(law));
    f.add_grain({0.0, 5.0, 0.0, 0.0});  // in flight: no contact would notice
    f.step(100);
    f.advance(1.0 / 60.0);
    world.Step(1.0f / 60.0f, 8, 3);
    try {
        f.step(1);
        FAIL() << "a direct b2World::Step went unreported";
    } catch (const arches::InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "b2World::Step");
        EXPECT_NE(std::string(e.what()).find("GrainField::step() or advance() only"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(f.step(10));
    EXPECT_NO_THROW(f.advance(1.0 / 60.0));
}

// A grain resting in a V of two static boxes tilted by +-30 degrees touches only
// fixtures. In configuration() those contacts carry the fixtures' ids as j, so the
// support rule (arches/supports.h, geometric: two contact points on either side
// below the centre) finds it held by the two bodies; without them
// (fixture_contacts_in_configuration = false) it has no contact and is a rattler.
TEST(GrainField, AGrainHeldByBodiesIsSupportedInTheConfiguration) {
    for (const bool listed : {true, false}) {
        b2World world(b2Vec2(0.0f, -1.0f));
        const double a = M_PI / 6.0, hx = 3.0, hz = 0.5;
        // Each box's top face ends at (0, 0) and rises away from it at 30 degrees.
        static_box(world, -hx * std::cos(a) - hz * std::sin(a), hx * std::sin(a) - hz * std::cos(a), hx, hz, -a);
        static_box(world, hx * std::cos(a) + hz * std::sin(a), hx * std::sin(a) - hz * std::cos(a), hx, hz, a);
        GrainFieldDef def = field_def(arches::box2d::soft_preset());
        def.fixture_contacts_in_configuration = listed;
        GrainField f(&world, def);
        f.add_grain({0.0, 1.2, 0.0, 0.0});
        f.step(20000);
        ASSERT_EQ(f.body_contacts().size(), 2u);
        const arches::Configuration c = f.configuration();
        const arches::Supports s = arches::find_supports(c);
        if (listed) {
            ASSERT_EQ(c.contacts.size(), 2u);
            EXPECT_TRUE(s.grains[0].stable);
            EXPECT_EQ(s.grains[0].count, 2);
            EXPECT_TRUE(arches::is_body_contact(s.grains[0].other[0]));
            EXPECT_TRUE(arches::is_body_contact(s.grains[0].other[1]));
            EXPECT_NE(s.grains[0].other[0], s.grains[0].other[1]);
            // Their vertical forces carry the weight.
            double up = 0.0;
            for (const arches::ContactState& k : c.contacts) up += -k.normal_force * k.nz + k.tangential_force * k.nx;
            EXPECT_NEAR(up, 1.0, 1e-6);
            EXPECT_NEAR(arches::measure_wall_loads(c).support_z(), up, 1e-12);
        } else {
            EXPECT_TRUE(c.contacts.empty());
            EXPECT_FALSE(s.grains[0].stable);
            EXPECT_EQ(s.rattlers, 1);
        }
    }
}

// Grains of their own sizes (the kernel's polydisperse path: per-grain radius, 1/m,
// 1/I and weight m_i g): a small grain (d = 0.6, m = 0.36) at rest on a big one
// (d = 1.5, m = 2.25) on a static box, on one vertical line. At rest each contact's
// overlap is the weight above it over k_n (the dashpot idle), the big grain's centre
// sits R_big - delta_floor above the box's surface (its skin included), the small
// one's R_big + R_small - delta_pair above that, and configuration() reports the sizes.
TEST(GrainField, GrainsOfTheirOwnSizesRestAtTheirWeights) {
    b2World world(b2Vec2(0.0f, -1.0f));
    const arches::box2d::GranularDef law = arches::box2d::soft_preset();
    static_box(world, 0.0, -1.0, 5.0, 1.0);
    GrainField f(&world, field_def(law));
    const double skin = b2_polygonRadius, k = law.contact_law.normal_stiffness;
    const double Rb = 0.75, mb = 2.25, Rs = 0.3, ms = 0.36;
    f.add_grain({0.2, skin + Rb, 0.0, 0.0, 0.0, 0.0, 2.0 * Rb, mb});
    f.add_grain({0.2, skin + 2.0 * Rb + Rs + 0.01, 0.0, 0.0, 0.0, 0.0, 2.0 * Rs, ms});
    f.step(30000);  // 30 time units; the slowest decay time is ~1 / ((gamma_n / k_n) omega^2 / 2) ~ 2
    const double floor_overlap = (mb + ms) / k, pair_overlap = ms / k;
    EXPECT_NEAR(f.grain(0).z, skin + Rb - floor_overlap, 1e-9);
    EXPECT_NEAR(f.grain(1).z, f.grain(0).z + Rb + Rs - pair_overlap, 1e-9);
    const arches::Configuration c = f.configuration();
    ASSERT_EQ(c.diameters.size(), 2u);
    EXPECT_EQ(c.diameters[0], 2.0 * Rb);
    EXPECT_EQ(c.masses[1], ms);
    // The per-grain accessors give the same numbers without a configuration.
    EXPECT_EQ(f.grain_diameter(0), 2.0 * Rb);
    EXPECT_EQ(f.grain_mass(1), ms);
    EXPECT_THROW(f.grain_mass(2), arches::InvalidParameter);
    ASSERT_EQ(c.contacts.size(), 2u);  // the pair, then the box
    EXPECT_NEAR(c.contacts[0].normal_force, ms, 1e-9);
    EXPECT_NEAR(c.contacts[1].normal_force, mb + ms, 1e-9);
}

// A tap of the fast path: a kinematic container driven along BoxPulse::tap follows
// z0 + z(t) at every world step (to float positions), the grains leave its floor
// while it decelerates at Gamma g, and it is held at z0 after the pulse.
TEST(GrainField, AKinematicContainerFollowsItsTapAndThrowsThePileUp) {
    b2World world(b2Vec2(0.0f, -1.0f));
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    b2Body* box = world.CreateBody(&bd);
    b2PolygonShape part;
    part.SetAsBox(4.0f, 0.5f, b2Vec2(0.0f, -0.5f), 0.0f);  // floor, top at z = 0
    box->CreateFixture(&part, 0.0f);
    part.SetAsBox(0.5f, 4.0f, b2Vec2(-4.5f, 3.0f), 0.0f);
    box->CreateFixture(&part, 0.0f);
    part.SetAsBox(0.5f, 4.0f, b2Vec2(4.5f, 3.0f), 0.0f);
    box->CreateFixture(&part, 0.0f);
    GrainField f(&world, field_def(arches::box2d::soft_preset()));
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 7; ++col) f.add_grain({-3.2 + col * 1.05 + (row % 2) * 0.5, 0.6 + row * 1.0, 0.0, 0.0});
    f.step(20000);  // 20 time units: at rest
    const int32_t n = f.grain_count();
    auto mean_z = [&] {
        double z = 0.0;
        for (int32_t i = 0; i < n; ++i) z += f.grain(i).z;
        return z / n;
    };
    const double z0 = box->GetPosition().y, rest = mean_z() - z0;
    const arches::BoxPulse tap = arches::BoxPulse::tap(3.0, f.time() + 0.05);  // Gamma = 3, nu = pi/2
    f.set_body_pulse(box, tap);
    double worst = 0.0, lift = 0.0;
    while (f.time() < tap.end_time() + 5.0) {
        f.step();
        worst = std::max(worst, std::abs(box->GetPosition().y - (z0 + tap.at(f.time()).z)));
        lift = std::max(lift, mean_z() - box->GetPosition().y - rest);
    }
    // The body's height is a float: 2^-24 of the amplitude 3 / pi^2 ~ 0.30 d, summed over a few steps.
    EXPECT_LT(worst, 1e-5);
    EXPECT_NEAR(box->GetPosition().y, z0, 1e-6);
    // Thrown: the pile leaves the floor when the floor decelerates at g (phase
    // sin(phi) = 1 / Gamma) with its speed A w cos(phi), then flies freely while the
    // floor goes on along z(t). The largest gap of that free flight, for w = 2 pi nu
    // = pi^2 and A = Gamma / w^2 = 0.031 d:
    const double w = tap.angular_frequency, A = tap.amplitude, phi = std::asin(1.0 / 3.0);
    double gap = 0.0;
    for (double s = 1e-5; phi + w * s < M_PI; s += 1e-5)  // while the floor still moves
        gap = std::max(gap, A * std::sin(phi) + A * w * std::cos(phi) * s - 0.5 * s * s - A * std::sin(phi + w * s));
    for (double s = (M_PI - phi) / w;; s += 1e-5) {  // then above the floor at rest
        const double z = A * std::sin(phi) + A * w * std::cos(phi) * s - 0.5 * s * s;
        if (z < gap) break;
        gap = z;
    }
    // The pile's centre rises by that gap (0.0513 d) relative to the floor, to 10 %:
    // soft contacts release the pile over part of a contact time rather
    // than at one instant.
    EXPECT_NEAR(lift, gap, 0.1 * gap) << "free-flight gap " << gap;
    f.clear_body_pulse(box);

    b2BodyDef dyn;
    dyn.type = b2_dynamicBody;
    b2Body* ball = world.CreateBody(&dyn);
    try {
        f.set_body_pulse(ball, tap);
        FAIL() << "a dynamic body was accepted";
    } catch (const arches::InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "set_body_pulse body");
        EXPECT_EQ(e.value(), "dynamic");
    }
}

// A settled pile saved by configuration() and loaded into a second field whose world
// is built the same way: every contact comes back with its spring, forces and
// formation order (the box's three edges have the same ids), the loads are births
// in formation order, and the loaded pile goes on as the saved one does. They
// differ only through the first half kick's force, rebuilt from the saved F_n, F_t
// and normals (ContactState's divided normal, not the pair loop's reciprocal one):
// a rounding of 1e-16 relative, which a pile at rest does not amplify beyond 1e-9 d
// in 2000 steps.
TEST(GrainField, ASavedPileLoadsWithItsSpringsAndGoesOnAsTheSavedOne) {
    b2World world_a(b2Vec2(0.0f, -1.0f)), world_b(b2Vec2(0.0f, -1.0f));
    chain_container(world_a, 8.0f, 20.0f);
    chain_container(world_b, 8.0f, 20.0f);
    GrainField a(&world_a, field_def(arches::box2d::game_preset()));
    GrainField b(&world_b, field_def(arches::box2d::game_preset()));
    for (int k = 0; k < 60; ++k) a.add_grain({0.6 + (k % 6) * 1.1 + 0.05 * ((k / 6) % 2), 0.6 + (k / 6) * 1.1});
    a.step(6000);
    const arches::Configuration saved = a.configuration();
    ASSERT_GT(saved.contacts.size(), 100u);
    struct Births : arches::ContactObserver {
        std::vector<uint64_t> orders;
        void on_contact_event(const arches::ContactEvent& e) override {
            if (e.kind == arches::ContactEvent::Kind::Begin) orders.push_back(e.order);
        }
    } births;
    b.set_contact_observer(&births);
    b.add_configuration(saved);
    EXPECT_EQ(b.step_count(), a.step_count());
    EXPECT_EQ(b.time(), a.time());
    ASSERT_EQ(births.orders.size(), saved.contacts.size());
    EXPECT_TRUE(std::is_sorted(births.orders.begin(), births.orders.end()));
    const arches::Configuration loaded = b.configuration();
    ASSERT_EQ(loaded.contacts.size(), saved.contacts.size());
    for (size_t k = 0; k < saved.contacts.size(); ++k) {
        EXPECT_EQ(loaded.contacts[k].i, saved.contacts[k].i);
        EXPECT_EQ(loaded.contacts[k].j, saved.contacts[k].j);
        EXPECT_EQ(loaded.contacts[k].zeta, saved.contacts[k].zeta);
        EXPECT_EQ(loaded.contacts[k].formed_order, saved.contacts[k].formed_order);
        EXPECT_EQ(loaded.contacts[k].normal_force, saved.contacts[k].normal_force);
    }
    const int64_t births_a = a.stats().births_total;
    a.step(2000);
    b.step(2000);
    double worst = 0.0;
    for (int32_t i = 0; i < a.grain_count(); ++i)
        worst = std::max(worst, std::hypot(a.grain(i).x - b.grain(i).x, a.grain(i).z - b.grain(i).z));
    EXPECT_LT(worst, 1e-9);
    EXPECT_EQ(b.stats().births_total - static_cast<int64_t>(saved.contacts.size()), a.stats().births_total - births_a);

    GrainField c(&world_b, field_def(arches::box2d::game_preset()));  // the same world: its ids differ
    EXPECT_THROW(b.add_configuration(saved), arches::InvalidParameter);  // not empty
    arches::Configuration bad = saved;
    bad.contacts[0].j = 1000;
    EXPECT_THROW(c.add_configuration(bad), arches::InvalidParameter);
    EXPECT_EQ(c.grain_count(), 0);  // refused before any change
}

// A run's frame names the paper's walls (kFloor, kLeftWall, kRightWall), not fixtures:
// loaded into a world whose container stands where the box's walls stood, each wall
// contact goes on with its spring as the contact with the fixture child along its
// normal. The frame is made from a settled field's configuration, its fixture ids
// renamed to the walls they are, so the loaded field must follow the saved one as
// closely as with fixture ids (the rounding of the rebuilt first kick). With the
// walls' springs dropped instead (contacts of an id no fixture has), the grains at the
// walls slip until their springs rebuild: the piles part by a good part of the
// springs' elongation (more than a tenth of the largest |zeta|).
TEST(GrainField, ARunsWallContactsGoOnAgainstTheFixturesInTheirPlace) {
    b2World world_a(b2Vec2(0.0f, -1.0f)), world_b(b2Vec2(0.0f, -1.0f)), world_c(b2Vec2(0.0f, -1.0f));
    for (b2World* w : {&world_a, &world_b, &world_c}) chain_container(*w, 8.0f, 20.0f);
    GrainField a(&world_a, field_def(arches::box2d::game_preset()));
    GrainField b(&world_b, field_def(arches::box2d::game_preset()));
    GrainField c(&world_c, field_def(arches::box2d::game_preset()));
    for (int k = 0; k < 60; ++k) a.add_grain({0.6 + (k % 6) * 1.1 + 0.05 * ((k / 6) % 2), 0.6 + (k / 6) * 1.1});
    a.step(6000);
    arches::Configuration frame = a.configuration(), dropped;
    size_t walls = 0, with_spring = 0;
    double max_spring = 0.0;  // the largest |zeta| of a wall contact [length]
    for (arches::ContactState& k : frame.contacts) {
        if (!arches::is_body_contact(k.j)) continue;
        k.j = k.nz < -0.5 ? arches::kFloor : (k.nx < 0.0 ? arches::kLeftWall : arches::kRightWall);
        ++walls;
        if (k.zeta != 0.0) ++with_spring;
        max_spring = std::max(max_spring, std::abs(k.zeta));
    }
    ASSERT_GT(walls, 10u);
    ASSERT_GT(with_spring, 5u);  // walls that carry friction: what a fresh start would lose
    dropped = frame;
    for (arches::ContactState& k : dropped.contacts)
        if (arches::is_wall(k.j)) k.j = arches::kFirstBodyContact - 999;  // no fixture has it
    b.add_configuration(frame);
    c.add_configuration(dropped);
    const std::vector<arches::box2d::BodyContact> restored = b.body_contacts();
    ASSERT_EQ(restored.size(), walls);
    EXPECT_TRUE(c.body_contacts().empty());
    for (const arches::box2d::BodyContact& r : restored) {
        const auto same = std::find_if(frame.contacts.begin(), frame.contacts.end(), [&](const arches::ContactState& k) {
            return arches::is_wall(k.j) && k.i == r.grain && k.formed_order == r.formed_order;
        });
        ASSERT_NE(same, frame.contacts.end());
        EXPECT_EQ(r.zeta, same->zeta);
        EXPECT_EQ(r.tangential_force, same->tangential_force);
        EXPECT_GT(r.nx * same->nx + r.nz * same->nz, 0.999999);
    }
    a.step(2000);
    b.step(2000);
    c.step(2000);
    double worst_b = 0.0, worst_c = 0.0;
    for (int32_t i = 0; i < a.grain_count(); ++i) {
        worst_b = std::max(worst_b, std::hypot(a.grain(i).x - b.grain(i).x, a.grain(i).z - b.grain(i).z));
        worst_c = std::max(worst_c, std::hypot(a.grain(i).x - c.grain(i).x, a.grain(i).z - c.grain(i).z));
    }
    EXPECT_LT(worst_b, 1e-9);
    EXPECT_GT(worst_c, 0.1 * max_spring);
    std::printf("wall contacts %zu (%zu with a spring, largest |zeta| %.3g d): saved field vs loaded %.3g d, vs "
                "loaded without the walls' springs %.3g d\n",
                walls, with_spring, max_spring, worst_b, worst_c);
}
