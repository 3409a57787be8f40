// Wall loads: signs and values on hand-made contacts, and the vertical force
// balance of a small pile, falling and settled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "arches/errors.h"
#include "arches/stress.h"
#include "arches/wall_loads.h"
#include "hand_made_configuration.h"
#include "pile_fixture.h"

using namespace arches;
using arches::test::HandMadeConfiguration;

namespace {

// Round-off only: each value is a sum of a few products of O(1) numbers.
constexpr double kRoundOff = 1e-12;

// support_x/z of `w` equal force_on_i summed over the support (wall and body)
// contacts of `c`: the configuration's own convention.
void expect_supports_are_the_summed_forces(const WallLoads& w, const Configuration& c) {
    double fx = 0.0, fz = 0.0;
    for (const ContactState& k : c.contacts) {
        if (!is_wall(k.j)) continue;
        double x, z;
        force_on_i(k, x, z);
        fx += x;
        fz += z;
    }
    EXPECT_NEAR(w.support_x(), fx, kRoundOff);
    EXPECT_NEAR(w.support_z(), fz, kRoundOff);
}

}  // namespace

TEST(WallLoads, SignsOnEachWall) {
    // Box 6 d wide, floor at 0. Grains 0, 1 on the floor, 2 on the left wall, 3 on
    // the right wall, 0-1 in contact (a grain-grain contact: not a wall load).
    HandMadeConfiguration h(6.0, 0.0);
    h.grain(2.0, 0.4995);
    h.grain(2.999, 0.4995);
    h.grain(0.499, 3.0);
    h.grain(5.4995, 3.0);
    // Floor, n = (0,-1), t = (1,0): force on the grain (F_t, F_n), on the floor (-F_t, -F_n).
    h.contact(0, kFloor, 0, 2.0, 0.3);
    h.contact(1, kFloor, 1, 1.25, -0.05);
    h.contact(0, 1, 2, 7.0, 1.0);
    // Left wall, n = (-1,0), t = (0,-1): on the grain (F_n, -F_t), on the wall (-F_n, F_t).
    h.contact(2, kLeftWall, 3, 1.5, 0.4);
    // Right wall, n = (1,0), t = (0,1): on the grain (-F_n, F_t), on the wall (F_n, -F_t).
    h.contact(3, kRightWall, 4, 1.0, 0.2);
    const WallLoads w = measure_wall_loads(h.get());
    EXPECT_EQ(w.floor.contacts, 2);
    EXPECT_EQ(w.left.contacts, 1);
    EXPECT_EQ(w.right.contacts, 1);
    EXPECT_NEAR(w.floor.normal, 3.25, kRoundOff);  // pushed down by 2 + 1.25
    EXPECT_NEAR(w.floor.shear, -0.25, kRoundOff);  // -(0.3 - 0.05): floor friction on the grains is +x
    EXPECT_NEAR(w.left.normal, 1.5, kRoundOff);    // pushed outward (-x)
    EXPECT_NEAR(w.left.shear, 0.4, kRoundOff);     // friction on the grain is -z: the wall is dragged up
    EXPECT_NEAR(w.right.normal, 1.0, kRoundOff);   // pushed outward (+x)
    EXPECT_NEAR(w.right.shear, -0.2, kRoundOff);   // friction on the grain is +z: the wall is dragged down
    // The walls' force on the grains: z: 3.25 - 0.4 + 0.2, x: 1.5 - 1.0 + 0.25.
    EXPECT_NEAR(w.support_z(), 3.05, kRoundOff);
    EXPECT_NEAR(w.support_x(), 0.75, kRoundOff);
    // The same as summing force_on_i over the wall contacts (the configuration's convention).
    expect_supports_are_the_summed_forces(w, h.get());
}

TEST(WallLoads, GrainWedgedBetweenWallsHangsOnTheirFriction) {
    // One grain of weight 1 mg in a box exactly 1 d wide, above the floor, pressed
    // by both walls with F_n = 2 mg and held by friction 0.5 mg from each: on the
    // left wall t = (0,-1), so F_t = -0.5 pushes it up; on the right t = (0,1), F_t = +0.5.
    HandMadeConfiguration h(1.0, 0.0);
    h.grain(0.5, 3.0);
    h.contact(0, kLeftWall, 0, 2.0, -0.5);
    h.contact(0, kRightWall, 1, 2.0, 0.5);
    const WallLoads w = measure_wall_loads(h.get());
    EXPECT_EQ(w.floor.contacts, 0);
    EXPECT_EQ(w.floor.normal, 0.0);
    EXPECT_NEAR(w.left.shear, -0.5, kRoundOff);   // both walls dragged down by the grain
    EXPECT_NEAR(w.right.shear, -0.5, kRoundOff);
    EXPECT_NEAR(w.left.normal, 2.0, kRoundOff);
    EXPECT_NEAR(w.right.normal, 2.0, kRoundOff);
    EXPECT_NEAR(w.support_z(), 1.0, kRoundOff);   // the walls carry its weight m g
    EXPECT_NEAR(w.support_x(), 0.0, kRoundOff);   // and the side pushes cancel
}

TEST(WallLoads, UnknownWallIdIsRefused) {
    HandMadeConfiguration h(4.0, 0.0);
    h.grain(1.0, 0.5);
    h.contact(0, kFloor, 0, 1.0, 0.0).j = -4;  // between kRightWall and kFirstBodyContact: unused
    try {
        measure_wall_loads(h.get());
        FAIL() << "j = -4 was accepted";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "configuration.contacts[0].j");
        EXPECT_NE(std::string(e.what()).find("-4"), std::string::npos) << e.what();
    }
    EXPECT_EQ(measure_wall_loads(Configuration{}).floor.contacts, 0);
}

// Grains resting on an application's bodies (ids <= kFirstBodyContact, the b2World
// embedding's fixtures) on slopes: a slope rising at angle a to the right has n =
// (sin a, -cos a) from the grain into the body and t = (cos a, sin a), so a grain of
// weight 1 mg at rest on it has F_n = cos a, F_t = sin a, and pushes the body with
// (0, -1) mg whatever a.
TEST(WallLoads, BodiesCarryTheirGrainsAsForcesInTheWorldsAxes) {
    HandMadeConfiguration h(0.0, 0.0);
    for (int g = 0; g < 3; ++g) h.grain(3.0 * g, 5.0);
    auto on_slope = [&](int32_t grain, int32_t body, double a, double weight) {
        ContactState& c = h.contact(grain, kFloor, static_cast<uint64_t>(grain), weight * std::cos(a),
                                    weight * std::sin(a));
        c.j = body;
        c.nx = std::sin(a);
        c.nz = -std::cos(a);
    };
    on_slope(0, kFirstBodyContact, M_PI / 6.0, 1.0);
    on_slope(1, kFirstBodyContact, 0.0, 1.0);
    on_slope(2, kFirstBodyContact - 2, -0.35, 0.5);  // half its weight here, the rest on the floor
    h.contact(2, kFloor, 3, 0.5, 0.0);
    const WallLoads w = measure_wall_loads(h.get());
    ASSERT_EQ(w.bodies.size(), 2u);
    EXPECT_EQ(w.bodies[0].id, kFirstBodyContact);  // ordered from kFirstBodyContact down
    EXPECT_EQ(w.bodies[0].contacts, 2);
    EXPECT_NEAR(w.bodies[0].fx, 0.0, kRoundOff);
    EXPECT_NEAR(w.bodies[0].fz, -2.0, kRoundOff);
    EXPECT_EQ(w.bodies[1].id, kFirstBodyContact - 2);
    EXPECT_EQ(w.bodies[1].contacts, 1);
    EXPECT_NEAR(w.bodies[1].fx, 0.0, kRoundOff);
    EXPECT_NEAR(w.bodies[1].fz, -0.5, kRoundOff);
    EXPECT_EQ(w.floor.contacts, 1);
    EXPECT_NEAR(w.floor.normal, 0.5, kRoundOff);
    // Bodies and floor together carry the three weights, and push no net sideways force.
    EXPECT_NEAR(w.support_z(), 3.0, kRoundOff);
    EXPECT_NEAR(w.support_x(), 0.0, kRoundOff);
    // A body with no contact has a zero load under its own id.
    EXPECT_EQ(w.body(kFirstBodyContact - 1).id, kFirstBodyContact - 1);
    EXPECT_EQ(w.body(kFirstBodyContact - 1).contacts, 0);
    EXPECT_EQ(w.body(kFirstBodyContact - 2).contacts, 1);
    // The same as summing force_on_i over every support contact.
    expect_supports_are_the_summed_forces(w, h.get());
}

using arches::testing::PileContext;

namespace {

struct Residual {
    double z = 0.0, x = 0.0;            ///< support - N m g [mg]
    double net_z = 0.0, net_x = 0.0;    ///< sum of Pile::net_force [mg]
    double tolerance = 0.0;             ///< rounding bound [mg]
    WallLoads loads;
};

// support_z - N m g and support_x - N m g_x against the sum of the grains' net
// forces (gravity included), i.e. sum_i m a_i. Both sides are sums of the same
// contact forces, grouped differently (the grain-grain forces cancel only between
// grains), so they differ by rounding: at most half an ulp of a partial sum, at
// most the largest |force| F_max, per addition, and there are ~2 N_c + N
// additions; four times that bound is the tolerance.
Residual residual(const PileContext& ctx) {
    const Pile& pile = ctx.pile();
    const Configuration c = pile.configuration();
    Residual r;
    r.loads = measure_wall_loads(c);
    const double n = pile.grain_count(), m = pile.def().grain_mass;
    r.z = r.loads.support_z() + n * m * pile.def().gravity_z;
    r.x = r.loads.support_x() + n * m * pile.def().gravity_x;
    double f_max = m * std::hypot(pile.def().gravity_x, pile.def().gravity_z);
    for (int32_t i = 0; i < pile.grain_count(); ++i) {
        double fx, fz, t;
        pile.net_force(i, fx, fz, t);
        r.net_x += fx;
        r.net_z += fz;
    }
    for (const ContactState& k : c.contacts)
        f_max = std::max(f_max, std::fabs(k.normal_force) + std::fabs(k.tangential_force));
    r.tolerance = 4.0 * (2.0 * c.contacts.size() + n) * f_max * DBL_EPSILON;
    return r;
}

}  // namespace

TEST(WallLoads, PileBalancesItsWeightFallingAndSettled) {
    PileContext ctx;  // paper defaults, L = 12.39 d
    DepositionDef dep;
    dep.grain_count = 150;
    dep.seed = 5;
    ctx.deposit(dep);

    // Falling onto the floor: the walls carry part of the weight, the rest is
    // sum_i m a_i; the bookkeeping must hold whatever the state.
    ctx.run_for(3.0);
    const Residual falling = residual(ctx);
    EXPECT_GT(falling.loads.floor.contacts, 0);
    EXPECT_GT(std::fabs(falling.z), 1.0) << "the pile should still be accelerating";
    EXPECT_NEAR(falling.z, falling.net_z, falling.tolerance);
    EXPECT_NEAR(falling.x, falling.net_x, falling.tolerance);

    // Settled until every held grain is below 1e-7 mg (as tests/engine/test_settled_pile.cpp):
    // then sum_i m a_i is below 150 * 1e-7 = 1.5e-5 mg, 1e-7 of the weight, plus
    // whatever the rattlers (< 2 contacts, not in the criterion) carry.
    RestCriterion criterion;
    criterion.max_net_force = 1e-7;
    const RestResult rest = ctx.settle(criterion);
    ASSERT_TRUE(rest.at_rest) << "not at rest after t = " << rest.elapsed;
    const Residual settled = residual(ctx);
    const double weight = ctx.weight();
    EXPECT_NEAR(settled.loads.support_z(), weight, 1e-6 * weight);
    EXPECT_NEAR(settled.loads.support_x(), 0.0, 1e-6 * weight);
    EXPECT_NEAR(settled.z, settled.net_z, settled.tolerance);
    EXPECT_NEAR(settled.x, settled.net_x, settled.tolerance);
    // Wall friction holds grains up (Janssen): the side walls are dragged down on
    // balance, so the floor carries less than the weight, and the walls' share is at
    // most mu times their normal loads (|F_t| <= mu F_n at every contact).
    const WallLoads& w = settled.loads;
    EXPECT_LT(w.floor.normal, weight);
    EXPECT_LE(std::fabs(w.left.shear) + std::fabs(w.right.shear),
              ctx.def().contact_law.friction * (w.left.normal + w.right.normal) + 1e-9);
    // The same loads as the fixture's independent sum of the walls' force on the grains.
    const arches::testing::WallForceSum f = arches::testing::sum_wall_forces(ctx.pile().configuration());
    EXPECT_NEAR(w.floor.normal, f.floor_z, kRoundOff * weight);
    EXPECT_NEAR(w.floor.shear, -f.floor_x, kRoundOff * weight);
    EXPECT_NEAR(w.left.normal, f.left_x, kRoundOff * weight);
    EXPECT_NEAR(w.left.shear, -f.left_z, kRoundOff * weight);
    EXPECT_NEAR(w.right.normal, -f.right_x, kRoundOff * weight);
    EXPECT_NEAR(w.right.shear, -f.right_z, kRoundOff * weight);
}
