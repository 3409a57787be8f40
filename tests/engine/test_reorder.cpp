// The spatial re-sort of the grains in memory (PileDef::reorder_interval): it is a
// storage change only. Grain indices, contacts and their histories look the same
// through the API; the re-sorted order is the documented (row, column, index)
// order; the trajectory does not depend on how step() calls are split or where a
// save/restore falls; and the observer sees grain indices, never slots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "arches/errors.h"
#include "pile_fixture.h"

using namespace arches;
using arches::testing::PileContext;
using arches::testing::refusal_of;

namespace {

DepositionDef deposit_of(int32_t n, uint64_t seed) {
    DepositionDef dep;
    dep.grain_count = n;
    dep.seed = seed;
    return dep;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_configuration(const Configuration& a, const Configuration& b) {
    ASSERT_EQ(a.grains.size(), b.grains.size());
    for (size_t i = 0; i < a.grains.size(); ++i) {
        const GrainState &p = a.grains[i], &q = b.grains[i];
        EXPECT_TRUE(same_bits(p.x, q.x) && same_bits(p.z, q.z) && same_bits(p.vx, q.vx) && same_bits(p.vz, q.vz) &&
                    same_bits(p.omega, q.omega) && same_bits(p.theta, q.theta))
            << "grain " << i;
    }
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (size_t k = 0; k < a.contacts.size(); ++k) {
        const ContactState &c = a.contacts[k], &d = b.contacts[k];
        EXPECT_EQ(c.i, d.i);
        EXPECT_EQ(c.j, d.j);
        EXPECT_TRUE(same_bits(c.nx, d.nx) && same_bits(c.nz, d.nz) && same_bits(c.px, d.px) &&
                    same_bits(c.pz, d.pz) && same_bits(c.overlap, d.overlap) && same_bits(c.zeta, d.zeta) &&
                    same_bits(c.normal_force, d.normal_force) && same_bits(c.tangential_force, d.tangential_force))
            << "contact " << c.i << "-" << c.j;
        EXPECT_EQ(c.formed_order, d.formed_order);
        EXPECT_EQ(c.formed_step, d.formed_step);
    }
}

// A pile of 200 grains that has fallen and piled up for t = 8 (80000 steps, eight
// re-sorts), with more than one contact per grain.
constexpr int64_t kFallSteps = 80000;
PileContext fallen_pile(const PileDef& def = {}) {
    PileContext ctx(def);
    ctx.deposit(deposit_of(200, 3));
    ctx.pile().step(kFallSteps);
    return ctx;
}

}  // namespace

// Restoring a state into a different storage order changes nothing visible: the
// snapshot and the hash are bit for bit the same.
TEST(Reorder, StorageOrderIsInvisibleThroughTheApi) {
    PileContext a = fallen_pile();
    PileState st = a.pile().save_state();
    ASSERT_GT(st.contacts.size(), 150u);
    std::vector<int32_t> reversed(st.storage_order.rbegin(), st.storage_order.rend());
    st.storage_order = reversed;
    Pile b(a.def());
    b.restore_state(st);
    expect_same_configuration(a.pile().configuration(), b.configuration());
    EXPECT_EQ(a.pile().state_hash(), b.state_hash());
    EXPECT_EQ(b.save_state().storage_order, reversed);
    for (int32_t i = 0; i < 200; i += 37) EXPECT_EQ(a.pile().contact_count(i), b.contact_count(i));
}

// One step from two storage orders of the same state. Positions and half-step
// velocities are the same bits (the first kick and the drift are per grain), so
// every contact force is the same bits: the law is exactly symmetric in i and j.
// Only the order of each grain's force sum differs, and a sum of n terms in two
// orders differs by at most 2 (n - 1) u sum|terms| (u = 2^-53, the unit roundoff).
TEST(Reorder, AnotherStorageOrderOnlyReordersTheForceSums) {
    PileDef def;
    def.reorder_interval = 0;  // keep each pile in the order it was restored in
    PileContext a = fallen_pile(def);
    PileState st = a.pile().save_state();
    Pile b(def);
    const std::vector<int32_t> reversed(st.storage_order.rbegin(), st.storage_order.rend());
    st.storage_order = reversed;
    b.restore_state(st);
    a.pile().step(1);
    b.step(1);
    const Configuration ca = a.pile().configuration(), cb = b.configuration();
    ASSERT_EQ(ca.contacts.size(), cb.contacts.size());
    std::vector<double> sum_abs_x(200, 1.0), sum_abs_z(200, 1.0);  // gravity: (0, -1) mg
    std::vector<int> terms(200, 1);
    for (size_t k = 0; k < ca.contacts.size(); ++k) {
        const ContactState &c = ca.contacts[k], &d = cb.contacts[k];
        EXPECT_TRUE(same_bits(c.normal_force, d.normal_force) && same_bits(c.tangential_force, d.tangential_force))
            << "contact " << c.i << "-" << c.j;
        double fx, fz;
        arches::testing::contact_force_on_i(c, fx, fz);
        for (const int32_t g : {c.i, c.j}) {
            if (g < 0) continue;
            sum_abs_x[g] += std::fabs(fx);
            sum_abs_z[g] += std::fabs(fz);
            ++terms[g];
        }
    }
    const double u = std::ldexp(1.0, -53);
    int differing = 0;
    for (int32_t i = 0; i < 200; ++i) {
        double fa[3], fb[3];
        a.pile().net_force(i, fa[0], fa[1], fa[2]);
        b.net_force(i, fb[0], fb[1], fb[2]);
        EXPECT_LE(std::fabs(fa[0] - fb[0]), 2.0 * (terms[i] - 1) * u * sum_abs_x[i]) << "grain " << i;
        EXPECT_LE(std::fabs(fa[1] - fb[1]), 2.0 * (terms[i] - 1) * u * sum_abs_z[i]) << "grain " << i;
        differing += !same_bits(fa[0], fb[0]) || !same_bits(fa[1], fb[1]);
    }
    std::printf("net forces differing in the last bits: %d of 200 grains\n", differing);
}

// The re-sort at step 0 puts the grains in (row, column, index) order of
// one-diameter cells, computed from the positions at that step.
TEST(Reorder, ResortFollowsRowsThenColumns) {
    PileContext ctx;
    ctx.deposit(deposit_of(300, 5));
    const Configuration start = ctx.pile().configuration();
    std::vector<int32_t> expected(300);
    std::iota(expected.begin(), expected.end(), 0);
    auto cell = [&](int32_t i) {
        return std::make_pair(std::floor(start.grains[i].z), std::floor(start.grains[i].x));
    };
    std::sort(expected.begin(), expected.end(), [&](int32_t a, int32_t b) {
        return cell(a) != cell(b) ? cell(a) < cell(b) : a < b;
    });
    // The dilute start is random in space, so index order is far from row order.
    ASSERT_NE(expected[0], 0);
    ctx.pile().step(1);
    EXPECT_EQ(ctx.pile().save_state().storage_order, expected);
}

// Re-sorts happen at fixed step numbers, so step(25000) equals any split of it,
// and a save/restore just before, at, or just after a re-sort continues the same.
TEST(Reorder, TrajectoryDoesNotDependOnHowStepsAreSplitOrResumed) {
    PileContext whole;
    whole.deposit(deposit_of(128, 9));
    whole.pile().step(25000);
    const uint64_t h = whole.pile().state_hash();

    PileContext split;
    split.deposit(deposit_of(128, 9));
    for (const int64_t k : {3, 9996, 1, 1, 14999}) split.pile().step(k);
    EXPECT_EQ(split.pile().step_count(), 25000);
    EXPECT_EQ(split.pile().state_hash(), h);

    for (const int64_t at : {9999, 10000, 10001}) {
        PileContext first;
        first.deposit(deposit_of(128, 9));
        first.pile().step(at);
        Pile resumed(first.def());
        resumed.restore_state(first.pile().save_state());
        resumed.step(25000 - at);
        EXPECT_EQ(resumed.state_hash(), h) << "saved at step " << at;
    }
}

// The observer hears grain indices with i < j: a chronology fed by it through
// several re-sorts holds exactly the pile's contacts, in the pile's formation order.
TEST(Reorder, ObserverSeesGrainIndicesThroughResorts) {
    PileContext ctx;
    ctx.deposit(deposit_of(200, 3));
    ContactChronology chronology(200);
    ctx.pile().set_contact_observer(&chronology);
    ctx.pile().step(kFallSteps);
    ctx.pile().set_contact_observer(nullptr);
    for (const ContactEvent& e : chronology.log()) {
        if (e.j >= 0) {
            ASSERT_LT(e.i, e.j);
        }
        ASSERT_GE(e.i, 0);
        ASSERT_LT(e.i, 200);
    }
    int64_t checked = 0;
    for (int32_t i = 0; i < 200; ++i) {
        std::vector<int32_t> from_pile;
        for (const ContactState& c : ctx.pile().contacts_in_formation_order(i)) from_pile.push_back(c.i == i ? c.j : c.i);
        EXPECT_EQ(chronology.contacts_in_formation_order(i), from_pile) << "grain " << i;
        checked += static_cast<int64_t>(from_pile.size());
    }
    EXPECT_GT(checked, 300);
}

TEST(Reorder, BadIntervalAndBadStorageOrderAreRefused) {
    PileDef def;
    def.reorder_interval = -1;
    const std::string refused = refusal_of(def);
    EXPECT_NE(refused.find("reorder_interval"), std::string::npos) << "accepted or unnamed: '" << refused << "'";
    PileContext a = fallen_pile();
    PileState st = a.pile().save_state();
    st.storage_order[5] = st.storage_order[6];  // a duplicate: not a permutation
    Pile b(a.def());
    try {
        b.restore_state(st);
        FAIL() << "a storage order with a duplicate was accepted";
    } catch (const InvalidParameter& e) {
        EXPECT_NE(std::string(e.what()).find("storage_order[6]"), std::string::npos) << e.what();
    }
}
