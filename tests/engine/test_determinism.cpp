// Determinism: same binary + same inputs => bit-identical trajectories (state_hash
// covers positions, velocities, angles, forces, contact histories and formation
// order), reading the state never changes it, and a save_state()/restore_state()
// continuation equals the uninterrupted run bit for bit, also in the middle of a tap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "arches/errors.h"
#include "arches/chronology.h"
#include "arches/state_hash.h"
#include "pair_lanes.h"
#include "pile_diff.h"
#include "pile_fixture.h"

using namespace arches;
using arches::testing::first_divergence;
using arches::testing::PileContext;
using arches::testing::refusal_of;

namespace {

DepositionDef small_deposit(uint64_t seed) {
    DepositionDef dep;
    dep.grain_count = 64;
    dep.seed = seed;
    return dep;
}

// Hashes after each of the given step counts (cumulative); the saved states too, when
// `states` is given, so that a mismatch can name the first field that diverged.
std::vector<uint64_t> hashes_at(uint64_t seed, const std::vector<int64_t>& checkpoints, bool read_every_step,
                                std::vector<PileState>* states = nullptr) {
    PileContext ctx;
    ctx.deposit(small_deposit(seed));
    std::vector<uint64_t> out;
    for (int64_t target : checkpoints) {
        while (ctx.pile().step_count() < target) {
            ctx.pile().step(read_every_step ? 1 : target - ctx.pile().step_count());
            if (read_every_step) {  // every read-only accessor, to prove it is read-only
                (void)ctx.pile().configuration();
                (void)ctx.pile().stats();
                (void)ctx.pile().state_hash();
                (void)ctx.pile().contacts_in_formation_order(0);
                (void)ctx.pile().save_state();
            }
        }
        out.push_back(ctx.pile().state_hash());
        if (states) states->push_back(ctx.pile().save_state());
    }
    return out;
}

// Twin traces must agree at every checkpoint; a mismatch names the first diverging field.
void expect_same_trace(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b,
                       const std::vector<PileState>& sa, const std::vector<PileState>& sb,
                       const std::vector<int64_t>& checkpoints) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k)
        EXPECT_EQ(a[k], b[k]) << "at step " << checkpoints[k] << ", first divergence: " << first_divergence(sa[k], sb[k]);
}

const std::vector<int64_t> kCheckpoints = {1, 1000, 5000, 20000};

}  // namespace

TEST(Determinism, TwinRunsAreBitIdentical) {
    std::vector<PileState> sa, sb;
    const std::vector<uint64_t> a = hashes_at(7, kCheckpoints, false, &sa), b = hashes_at(7, kCheckpoints, false, &sb);
    expect_same_trace(a, b, sa, sb, kCheckpoints);
    // Hashes change as the pile moves (the hash is not stuck on a constant).
    for (size_t k = 1; k < a.size(); ++k) EXPECT_NE(a[k], a[k - 1]);
}

// The message of a twin-run mismatch names the field: one ulp in one grain's vx is found.
TEST(Determinism, FirstDivergenceNamesTheField) {
    PileContext ctx;
    ctx.deposit(small_deposit(7));
    ctx.pile().step(100);
    const PileState a = ctx.pile().save_state();
    PileState b = a;
    EXPECT_EQ(first_divergence(a, b), "");
    b.vx[3] = std::nextafter(b.vx[3], 1e9);
    const std::string d = first_divergence(a, b);
    EXPECT_EQ(d.rfind("vx[3]: ", 0), 0u) << d;
}

TEST(Determinism, ReadingTheStateDoesNotChangeIt) {
    const std::vector<int64_t> early = {1, 500, 3000};
    std::vector<PileState> read, untouched;
    expect_same_trace(hashes_at(7, early, true, &read), hashes_at(7, early, false, &untouched), read, untouched, early);
}

TEST(Determinism, DifferentSeedsDiffer) {
    const std::vector<uint64_t> a = hashes_at(7, kCheckpoints, false), b = hashes_at(8, kCheckpoints, false);
    for (size_t k = 0; k < a.size(); ++k) EXPECT_NE(a[k], b[k]) << "after " << kCheckpoints[k] << " steps";
}

// A pinned trajectory: N = 64, seed 1, 20000 steps (t = 2, grains falling and the first
// ones landing). Any change to the arithmetic (order of the force sums, the contact
// law, the integrator, the deposition's random stream, the hash itself) changes this
// constant. An intentional change must update it in the same commit and say why;
// an unintentional one is a determinism or physics regression. To regenerate: run
//   build/bin/arches_tests --gtest_filter='Determinism.Pinned*'
// and copy the hash it prints.
uint64_t pinned_hash(int64_t reorder_interval, int64_t sign_mask_min_pairs = PileDef{}.sign_mask_min_pairs) {
    PileDef def;
    def.reorder_interval = reorder_interval;
    def.sign_mask_min_pairs = sign_mask_min_pairs;
    PileContext ctx(def);
    ctx.deposit(small_deposit(1));
    ctx.pile().step(20000);
    const uint64_t h = ctx.pile().state_hash();
    std::printf("pinned small deposit, reorder_interval %lld: state hash 0x%016llxULL\n",
                static_cast<long long>(reorder_interval), static_cast<unsigned long long>(h));
    return h;
}

// Default engine: the grains are re-sorted in memory at steps 0 and 10000
// (changed from 0xb0a6255e1682f704 when the re-sort came in: it changes the order
// of the force sums).
TEST(Determinism, PinnedSmallDeposit) { EXPECT_EQ(pinned_hash(PileDef{}.reorder_interval), 0x324b6feb3d7c0ff3ULL); }

// With the re-sort off the trajectory is the one pinned before the re-sort existed:
// the slot/index indirection changed no arithmetic.
TEST(Determinism, PinnedSmallDepositWithoutReorder) { EXPECT_EQ(pinned_hash(0), 0xb0a6255e1682f704ULL); }

// The two ways of taking the sign of F_s (arches::SignSelect, chosen by the candidate
// count) are the same trajectory: the N = 64 pile (~100 candidates) runs the branch by
// default; forced to the mask (threshold 0) it must give the same pinned bits.
TEST(Determinism, SignByMaskIsTheSameTrajectory) {
    EXPECT_EQ(pinned_hash(PileDef{}.reorder_interval, 0), 0x324b6feb3d7c0ff3ULL);
    EXPECT_EQ(pinned_hash(0, 0), 0xb0a6255e1682f704ULL);
}

#if ARCHES_PAIR_LANES
// The force loop's lanes (pair_lanes.h): four pairs in AVX where the CPU has it, two in
// SSE2 otherwise. This host runs the AVX walk by default; forced to the SSE2 walk it must
// give the same pinned bits (each lane is the scalar arithmetic, whatever the lane set).
struct Sse2LanesOnly {
    const bool was = detail::avx_lanes_enabled();
    Sse2LanesOnly() { detail::set_avx_lanes_enabled(false); }
    ~Sse2LanesOnly() { detail::set_avx_lanes_enabled(was); }
};
TEST(Determinism, Sse2LanesAreTheSameTrajectory) {
    const Sse2LanesOnly sse2;
    EXPECT_EQ(pinned_hash(PileDef{}.reorder_interval), 0x324b6feb3d7c0ff3ULL);
    EXPECT_EQ(pinned_hash(0), 0xb0a6255e1682f704ULL);
}
#endif

// The chronology (every birth and death, its step, order number and pair) and the state
// of a 512-grain deposit falling and landing, 30000 steps, ~700 births, pinned from an
// engine that walked all candidates in ascending (i, j) in one loop: these constants
// hold the invariant that splitting the walk into gap and contact lists gives the same
// events in the same order and the same bits.
// With the sign of F_s by branch and by mask, and on the SSE2 lanes as well as the
// default (AVX where the CPU has it).
TEST(Determinism, PinnedChronologyOfALargerDeposit) {
    struct EventHash : ContactObserver {
        detail::StateHasher h;
        int64_t count = 0;
        void on_contact_event(const ContactEvent& e) override {
            const uint8_t kind = static_cast<uint8_t>(e.kind);
            h.add_bytes(&kind, 1);
            h.add_bytes(&e.step, sizeof e.step);
            h.add_bytes(&e.order, sizeof e.order);
            h.add_bytes(&e.i, sizeof e.i);
            h.add_bytes(&e.j, sizeof e.j);
            ++count;
        }
    };
    for (const int lanes : {0, 1})
    for (const int64_t sign_mask_min_pairs : {int64_t{0}, int64_t{1} << 40}) {
#if ARCHES_PAIR_LANES
        const bool avx_before = detail::avx_lanes_enabled();
        if (lanes == 1) detail::set_avx_lanes_enabled(false);
#else
        if (lanes == 1) continue;
#endif
        PileDef def;
        def.sign_mask_min_pairs = sign_mask_min_pairs;
        PileContext ctx(def);
        EventHash events;
        ctx.pile().set_contact_observer(&events);
        DepositionDef dep;
        dep.grain_count = 512;
        dep.seed = 5;
        ctx.deposit(dep);
        ctx.pile().step(30000);
        EXPECT_EQ(events.count, 1339) << "sign_mask_min_pairs " << sign_mask_min_pairs;
        EXPECT_EQ(events.h.value(), 0xa282a80d9bc15672ULL) << "sign_mask_min_pairs " << sign_mask_min_pairs;
        EXPECT_EQ(ctx.pile().state_hash(), 0x019a3718f0ff4528ULL) << "sign_mask_min_pairs " << sign_mask_min_pairs;
        ctx.pile().set_contact_observer(nullptr);
#if ARCHES_PAIR_LANES
        detail::set_avx_lanes_enabled(avx_before);
#endif
    }
}

TEST(Determinism, NegativeSignThresholdIsRefused) {
    PileDef def;
    def.sign_mask_min_pairs = -1;
    const std::string sign = refusal_of(def);
    EXPECT_NE(sign.find("sign_mask_min_pairs"), std::string::npos) << "accepted or unnamed: '" << sign << "'";
    EXPECT_NE(sign.find("-1"), std::string::npos) << sign;
}

namespace {

// Runs `total` steps uninterrupted, and again with a save at `save_at` restored into
// a fresh pile; compares hashes at the end and at every checkpoint after the save.
void expect_resume_is_exact(PileContext& reference, PileContext& resumed, int64_t save_at,
                            const std::vector<int64_t>& later) {
    reference.pile().step(save_at - reference.pile().step_count());
    resumed.pile().restore_state(reference.pile().save_state());
    EXPECT_EQ(resumed.pile().state_hash(), reference.pile().state_hash())
        << "first divergence: " << first_divergence(resumed.pile(), reference.pile());
    for (int64_t target : later) {
        reference.pile().step(target - reference.pile().step_count());
        resumed.pile().step(target - resumed.pile().step_count());
        EXPECT_EQ(resumed.pile().state_hash(), reference.pile().state_hash())
            << "at step " << target << ", first divergence: " << first_divergence(resumed.pile(), reference.pile());
        EXPECT_EQ(resumed.pile().stats().births_total, reference.pile().stats().births_total);
    }
}

}  // namespace

TEST(Determinism, RestoreContinuesBitForBit) {
    PileContext reference, resumed;
    reference.deposit(small_deposit(3));
    // Save while grains are landing (contacts forming and breaking every step).
    expect_resume_is_exact(reference, resumed, 15000, {15001, 16000, 25000});
}

TEST(Determinism, RestoreContinuesBitForBitDuringATap) {
    PileContext reference, resumed;
    reference.deposit(small_deposit(3));
    reference.settle();  // coarse rest is enough: the tap throws everything up again
    const int64_t tap_step = reference.pile().step_count() + 10;
    const BoxPulse tap = BoxPulse::tap(5.0, static_cast<double>(tap_step) * reference.def().time_step);
    reference.pile().set_box_pulse(tap);
    // Mid-pulse: the box is moving (pulse lasts 1/pi = 3183 steps); then well after it.
    const int64_t mid = tap_step + 1500;
    expect_resume_is_exact(reference, resumed, mid, {mid + 1, mid + 1000, mid + 3000, mid + 10000});
    EXPECT_EQ(resumed.pile().box_pulse().start_time, tap.start_time);
    EXPECT_EQ(resumed.pile().box_pulse().amplitude, tap.amplitude);
}

// Rewinding the same pile to an earlier state replays the same trajectory.
TEST(Determinism, RewindReplaysTheSameTrajectory) {
    PileContext ctx;
    ctx.deposit(small_deposit(5));
    ctx.pile().step(8000);
    const PileState saved = ctx.pile().save_state();
    ctx.pile().step(4000);
    const uint64_t first = ctx.pile().state_hash();
    const PileState first_state = ctx.pile().save_state();
    ctx.pile().restore_state(saved);
    EXPECT_EQ(ctx.pile().step_count(), 8000);
    ctx.pile().step(4000);
    EXPECT_EQ(ctx.pile().state_hash(), first)
        << "first divergence: " << first_divergence(ctx.pile().save_state(), first_state);
}

// The pair forces are stored only by the last step of each step() call (the one a
// snapshot can see); the snapshot after step(30000) must show the same F_n, F_t
// bits as after 30000 calls of step(1), which store them every time (t = 3: grains landed).
TEST(Determinism, ReportedForcesDoNotDependOnHowStepsAreSplit) {
    PileContext whole, single;
    whole.deposit(small_deposit(11));
    single.deposit(small_deposit(11));
    whole.pile().step(30000);
    for (int k = 0; k < 30000; ++k) single.pile().step(1);
    const Configuration a = whole.pile().configuration(), b = single.pile().configuration();
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    ASSERT_GT(a.contacts.size(), 10u);  // grains landed: contacts to compare
    for (size_t k = 0; k < a.contacts.size(); ++k) {
        EXPECT_EQ(a.contacts[k].normal_force, b.contacts[k].normal_force) << "contact " << k;
        EXPECT_EQ(a.contacts[k].tangential_force, b.contacts[k].tangential_force) << "contact " << k;
        EXPECT_EQ(a.contacts[k].sliding, b.contacts[k].sliding) << "contact " << k;
    }
}
