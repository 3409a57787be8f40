// The paper's N = 512 pile, deposited and settled: the box carries its weight and
// every grain that is held (>= 2 contacts) is in force and torque balance.
//
// How far equilibrium gets (measured, seed 1, docs/model.md): run_until_rest's default
// criterion (max net force 1e-3 mg held for one time unit) fires at t = 25.1; from
// there the largest net force decays by ~2.6x per time unit (the slowest damped mode of
// the packing) through 1e-6 mg at t ~ 31 and 1e-7 mg at t ~ 33, down to a floor of
// 2-9e-10 mg from t ~ 39 on: the rounding of positions (ulp ~2e-15 d at 10 d) times
// k_n = 1e5 mg/d. So we settle to 1e-7 mg, which takes ~7 s of CPU in Release.
//
// Identities checked (they hold for any state, so they test the bookkeeping and the
// sign conventions of configuration.h, not the physics):
//   net force on i = gravity + sum over its contacts of (-F_n n + F_t t), torque R F_t,
//   and sum over walls of the vertical force = N m g + sum_i (net f_z,i).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pile_fixture.h"

using namespace arches;
using arches::testing::PileContext;

namespace {

struct SettledPile {
    PileContext ctx;
    RestResult rest;
    SettledPile() {
        ctx.deposit({});  // N = 512, seed 1, default box L = 12.39
        RestCriterion c;
        c.max_net_force = 1e-7;  // see the top of the file
        rest = ctx.settle(c);
    }
};

void expect_rest(const SettledPile& p) {
    EXPECT_TRUE(p.rest.at_rest) << "not at rest after t = " << p.rest.elapsed;
    EXPECT_EQ(p.rest.stats.grains, 512);
    EXPECT_EQ(p.rest.stats.sliding_contacts, 0);
    // Measured t = 34.8 for seed 1; a settle far slower than the ~9 time units past the
    // coarse criterion would mean the damping of the packing changed.
    EXPECT_LT(p.rest.elapsed, 60.0);
}

void expect_walls_carry_the_weight(const SettledPile& p) {
    const Configuration c = p.ctx.pile().configuration();
    const arches::testing::WallForceSum w = arches::testing::sum_wall_forces(c);
    const double weight = p.ctx.weight();  // N m g = 512 mg
    // Sum of walls = N m g + sum of net forces; with every held grain below 1e-7 mg the
    // sum of net forces is below 512 * 1e-7 = 5e-5 mg, i.e. 1e-7 relative, so 1e-6
    // relative leaves room only for the rattlers (measured: 1.4e-8 relative).
    EXPECT_NEAR(w.vertical(), weight, 1e-6 * weight);
    // The side walls: friction carries some weight but their normal pushes cancel
    // (left pushes +x, right -x) to the same accuracy; the floor's friction too.
    EXPECT_GT(w.left_x, 0.0);
    EXPECT_LT(w.right_x, 0.0);
    EXPECT_NEAR(w.floor_x + w.left_x + w.right_x, 0.0, 1e-6 * weight);
    // The floor carries most of the weight: side-wall friction takes a Janssen-like
    // share, at most mu times the side pushes (measured: 52.8 of 512 mg on the walls).
    const double mu = p.ctx.def().contact_law.friction;
    EXPECT_LE(std::fabs(w.left_z) + std::fabs(w.right_z), mu * (w.left_x - w.right_x) + 1e-9);
}

void expect_held_grains_balanced(const SettledPile& p) {
    const Pile& pile = p.ctx.pile();
    const Configuration c = pile.configuration();
    const int32_t N = pile.grain_count();
    const double R = 0.5 * pile.def().grain_diameter;
    // Net force and torque rebuilt from the snapshot's contacts.
    std::vector<double> fx(N, pile.def().gravity_x), fz(N, pile.def().gravity_z), tq(N, 0.0);
    std::vector<int> contacts(N, 0);
    for (const ContactState& k : c.contacts) {
        double x, z;
        arches::testing::contact_force_on_i(k, x, z);
        fx[k.i] += x;
        fz[k.i] += z;
        tq[k.i] += R * k.tangential_force;  // the model's lever arm is R (docs/model.md)
        ++contacts[k.i];
        if (!is_wall(k.j)) {
            fx[k.j] -= x;
            fz[k.j] -= z;
            tq[k.j] += R * k.tangential_force;  // same sense on both: t flips, so does the arm
            ++contacts[k.j];
        }
    }
    int held = 0;
    for (int32_t i = 0; i < N; ++i) {
        double ex, ez, et;
        pile.net_force(i, ex, ez, et);
        // Same sums in another order: contact forces are <= ~20 mg, so rounding differs
        // by ~1e-14 mg; 1e-11 is loose.
        EXPECT_NEAR(fx[i], ex, 1e-11) << "grain " << i;
        EXPECT_NEAR(fz[i], ez, 1e-11) << "grain " << i;
        EXPECT_NEAR(tq[i], et, 1e-11) << "grain " << i;
        EXPECT_EQ(contacts[i], pile.contact_count(i)) << "grain " << i;
        if (contacts[i] < 2) continue;  // rattler
        ++held;
        EXPECT_LT(std::hypot(ex, ez), 1e-6) << "grain " << i;
        EXPECT_LT(std::fabs(et), 1e-6) << "grain " << i;
    }
    EXPECT_EQ(held, N - p.rest.stats.rattlers);
    EXPECT_GT(held, N - 10);  // a handful of rattlers at most (measured: 1)
}

}  // namespace

// One test, one settle: ctest runs every TEST in its own process, so separate tests
// would each pay the ~7 s settle.
TEST(SettledPile, CarriesItsWeightAndBalancesEveryHeldGrain) {
    const SettledPile p;
    expect_rest(p);
    if (!p.rest.at_rest) return;
    expect_walls_carry_the_weight(p);
    expect_held_grains_balanced(p);
}
