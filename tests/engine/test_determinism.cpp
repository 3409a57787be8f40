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
uint64_t pinned_hash_of(const DepositionDef& dep, const char* what, int64_t reorder_interval,
                        int64_t sign_mask_min_pairs) {
    PileDef def;
    def.reorder_interval = reorder_interval;
    def.sign_mask_min_pairs = sign_mask_min_pairs;
    PileContext ctx(def);
    ctx.deposit(dep);
    ctx.pile().step(20000);
    const uint64_t h = ctx.pile().state_hash();
    std::printf("pinned small %s deposit, reorder_interval %lld, sign_mask_min_pairs %lld: state hash 0x%016llxULL\n",
                what, static_cast<long long>(reorder_interval), static_cast<long long>(sign_mask_min_pairs),
                static_cast<unsigned long long>(h));
    return h;
}
uint64_t pinned_hash(int64_t reorder_interval, int64_t sign_mask_min_pairs = PileDef{}.sign_mask_min_pairs) {
    return pinned_hash_of(small_deposit(1), "monodisperse", reorder_interval, sign_mask_min_pairs);
}

// The same deposit with the grains of the 50:50 mix at diameter ratio 1.4 (docs/model.md
// section 1a): the polydisperse force loop (per-grain radii R_i + R_j, R_i w_i + R_j w_j,
// R_i F_t and R_j F_t) and integrator (per-grain 1/m_i, 1/I_i). Pinned from the scalar
// polydisperse pair loop (main at 2043cd3), before that path had SIMD lanes: the
// lanes must give its bits.
DepositionDef small_bidisperse_deposit(uint64_t seed) {
    DepositionDef dep = small_deposit(seed);
    dep.sizes.kind = SizeDistributionKind::Bidisperse;
    dep.sizes.ratio = 1.4;
    dep.sizes.fraction = 0.5;
    return dep;
}
uint64_t pinned_bidisperse_hash(int64_t reorder_interval,
                                int64_t sign_mask_min_pairs = PileDef{}.sign_mask_min_pairs) {
    return pinned_hash_of(small_bidisperse_deposit(1), "bidisperse", reorder_interval, sign_mask_min_pairs);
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

// The bidisperse deposit, the sign of F_s by branch (the default at ~100 candidates)
// and by mask. With the re-sort off it has the same hash (so measured at 2043cd3,
// unlike the monodisperse deposit's): both are pinned, so either changing fails.
constexpr uint64_t kPinnedBidisperse = 0xbabf0f0da7b5c3e2ULL;
TEST(Determinism, PinnedSmallBidisperseDeposit) {
    EXPECT_EQ(pinned_bidisperse_hash(PileDef{}.reorder_interval), kPinnedBidisperse);
    EXPECT_EQ(pinned_bidisperse_hash(0), kPinnedBidisperse);
    EXPECT_EQ(pinned_bidisperse_hash(PileDef{}.reorder_interval, 0), kPinnedBidisperse);
    EXPECT_EQ(pinned_bidisperse_hash(0, 0), kPinnedBidisperse);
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
TEST(Determinism, Sse2LanesAreTheSameBidisperseTrajectory) {
    const Sse2LanesOnly sse2;
    EXPECT_EQ(pinned_bidisperse_hash(PileDef{}.reorder_interval), kPinnedBidisperse);
    EXPECT_EQ(pinned_bidisperse_hash(0), kPinnedBidisperse);
}
#endif

namespace {
// A deposit's chronology (every birth and death: its kind, step, order number and
// pair, hashed) and its state after `steps`, with the sign of F_s by branch or by
// mask and on the default lanes (AVX where the CPU has it) or the SSE2 ones.
struct Chronology {
    int64_t events = 0;
    uint64_t event_hash = 0, state_hash = 0;
};
Chronology chronology_of(const DepositionDef& dep, int64_t steps, bool sse2_only, int64_t sign_mask_min_pairs) {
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
#if ARCHES_PAIR_LANES
    const bool avx_before = detail::avx_lanes_enabled();
    if (sse2_only) detail::set_avx_lanes_enabled(false);
#else
    (void)sse2_only;  // the scalar loop only: one walk
#endif
    PileDef def;
    def.sign_mask_min_pairs = sign_mask_min_pairs;
    PileContext ctx(def);
    EventHash events;
    ctx.pile().set_contact_observer(&events);
    ctx.deposit(dep);
    ctx.pile().step(steps);
    Chronology c{events.count, events.h.value(), ctx.pile().state_hash()};
    ctx.pile().set_contact_observer(nullptr);
#if ARCHES_PAIR_LANES
    detail::set_avx_lanes_enabled(avx_before);
#endif
    std::printf("chronology: %lld events, event hash 0x%016llxULL, state hash 0x%016llxULL\n",
                static_cast<long long>(c.events), static_cast<unsigned long long>(c.event_hash),
                static_cast<unsigned long long>(c.state_hash));
    return c;
}
void expect_chronology(const DepositionDef& dep, int64_t steps, const Chronology& pinned) {
    for (const bool sse2_only : {false, true})
        for (const int64_t sign_mask_min_pairs : {int64_t{0}, int64_t{1} << 40}) {
            const Chronology c = chronology_of(dep, steps, sse2_only, sign_mask_min_pairs);
            const std::string where = std::string(sse2_only ? "SSE2 lanes" : "default lanes") +
                                      ", sign_mask_min_pairs " + std::to_string(sign_mask_min_pairs);
            EXPECT_EQ(c.events, pinned.events) << where;
            EXPECT_EQ(c.event_hash, pinned.event_hash) << where;
            EXPECT_EQ(c.state_hash, pinned.state_hash) << where;
        }
}
}  // namespace

// The chronology and the state of a 512-grain deposit falling and landing, 30000
// steps, ~700 births, pinned from an engine that walked all candidates in ascending
// (i, j) in one loop: these constants hold the invariant that splitting the walk into
// gap and contact lists gives the same events in the same order and the same bits.
// With the sign of F_s by branch and by mask, and on the SSE2 lanes as well as the
// default (AVX where the CPU has it).
TEST(Determinism, PinnedChronologyOfALargerDeposit) {
    DepositionDef dep;
    dep.grain_count = 512;
    dep.seed = 5;
    expect_chronology(dep, 30000, {1339, 0xa282a80d9bc15672ULL, 0x019a3718f0ff4528ULL});
}

// The same for the 50:50 mix at ratio 1.4: births and deaths in the polydisperse gap
// and contact walks (touching at R_i + R_j). Pinned from the scalar polydisperse pair
// loop (main at 2043cd3), before that path had SIMD lanes.
TEST(Determinism, PinnedChronologyOfALargerBidisperseDeposit) {
    DepositionDef dep;
    dep.grain_count = 512;
    dep.seed = 5;
    dep.sizes.kind = SizeDistributionKind::Bidisperse;
    dep.sizes.ratio = 1.4;
    dep.sizes.fraction = 0.5;
    expect_chronology(dep, 30000, {1098, 0xce9c1896140c47d4ULL, 0x66824c19ad9c6408ULL});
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
