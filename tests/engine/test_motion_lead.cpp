// GrainKernel::set_motion_lead, the motion-predictive fat boxes: the same bits as
// without (the candidates are a superset of the contacts either way), fewer
// re-insertions for grains that move steadily, candidates that are still exactly
// the fat-box overlaps, and fat boxes that a rebuilt broadphase reproduces.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "arches/errors.h"
#include "arches/grain_kernel.h"

namespace {

using arches::GrainKernel;

struct Events final : arches::KernelEvents {
    int64_t step = 0, births = 0;
    uint64_t order = 0;
    void begin_contact(int64_t& formed_step, uint64_t& formed_order, int32_t, int32_t) override {
        formed_step = step;
        formed_order = order++;
        ++births;
    }
    void end_contact(double& zeta, double& fn, double& ft, uint8_t& sliding, uint64_t, int32_t, int32_t) override {
        zeta = fn = ft = 0.0;
        sliding = 0;
    }
    [[noreturn]] void overlap_fault(const char* kind, double overlap, int32_t i) override {
        throw std::runtime_error(std::string(kind) + " overlap " + std::to_string(overlap) + " at " +
                                 std::to_string(i));
    }
};

// d = m = 1, no gravity: two 8 x 8 blocks of grains (spacing 1.02 d) 0.5 d apart,
// flying at each other at 0.5 sqrt(gd) each. The law's contact lasts ~7e-3 and
// dt = 5e-4 (14 steps a contact); a grain moves v dt = 2.5e-4 d a step, so it
// leaves the 0.1 d margin every ~400 steps while it flies, and a lead of 400 steps
// doubles the margin ahead of it.
constexpr double kDt = 5.0e-4;

void add_blocks(GrainKernel& k) {
    for (int b = 0; b < 2; ++b)
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 8; ++c) {
                arches::detail::GrainDyn g{};
                g.x = (b == 0 ? 0.0 : 8.0 * 1.02 + 0.5) + c * 1.02;
                g.z = r * 1.02 + (b == 0 ? 0.0 : 0.3);  // offset rows: the blocks shear as they meet
                g.vx = b == 0 ? 0.5 : -0.5;
                k.add(g, 0.0, 1.0, 1.0);
            }
}

void step(GrainKernel& k, Events& e, bool pending) {
    k.kick_and_drift(kDt, 0.0, 0.0, pending);
    k.pair_forces(arches::ContactLawDef{}, kDt, 0.5, false, e);
    ++e.step;
}

uint64_t state_hash(const GrainKernel& k) {
    uint64_t h = 1469598103934665603ull;
    for (int32_t i = 0; i < k.size(); ++i) {
        const arches::detail::GrainDyn& g = k.dyn()[i];
        for (const double v : {g.x, g.z, g.vx, g.vz, g.om, k.theta()[i]}) {
            uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
    }
    return h;
}

bool overlap(const std::array<float, 4>& a, const std::array<float, 4>& b) {
    return !(b[0] > a[2] || b[1] > a[3] || a[0] > b[2] || a[1] > b[3]);
}

// The listed candidates (holes left out) against every pair's fat boxes, and the
// touching pairs among them.
void expect_canonical(GrainKernel& k) {
    std::vector<std::array<float, 4>> fat;
    for (int32_t i = 0; i < k.size(); ++i) fat.push_back(k.fat_box(i));
    std::set<std::pair<int32_t, int32_t>> want, have;
    for (int32_t i = 0; i < k.size(); ++i)
        for (int32_t j = i + 1; j < k.size(); ++j)
            if (overlap(fat[i], fat[j])) want.insert({i, j});
    for (const arches::detail::Pair& p : k.pairs())
        if (p.i != p.j) have.insert({p.i, p.j});
    EXPECT_EQ(have, want);
}

}  // namespace

TEST(MotionLead, KeepsTheBitsAndTheCandidatesAndSavesReinsertions) {
    GrainKernel plain(1.0, 1.0, 1.0), led(1.0, 1.0, 1.0);
    led.set_motion_lead(400.0, 0.5);
    add_blocks(plain);
    add_blocks(led);
    Events ep, el;
    for (int s = 0; s < 3000; ++s) {
        step(plain, ep, s > 0);
        step(led, el, s > 0);
        ASSERT_EQ(state_hash(plain), state_hash(led)) << "step " << s;
        if (s % 500 == 250) expect_canonical(led);
    }
    EXPECT_EQ(el.births, ep.births);
    EXPECT_GT(ep.births, 16);  // the blocks met: a row of contacts at least
    // Flying, a grain is re-inserted every 0.1 d / (v dt) = 400 steps without the
    // lead and every 0.2 d / (v dt) = 800 with it; the collision makes the rest.
    EXPECT_LT(static_cast<double>(led.reinsertions()), 0.75 * static_cast<double>(plain.reinsertions()));
    expect_canonical(led);
}

TEST(MotionLead, ARebuiltBroadphaseReproducesTheLeadingFatBoxes) {
    GrainKernel k(1.0, 1.0, 1.0);
    k.set_motion_lead(400.0, 0.5);
    add_blocks(k);
    Events e;
    for (int s = 0; s < 1500; ++s) step(k, e, s > 0);
    std::vector<std::array<float, 4>> before;
    for (int32_t i = 0; i < k.size(); ++i) before.push_back(k.fat_box(i));
    // The last grain removed: no renaming, the broadphase rebuilt from the anchors
    // and leads at the next use.
    k.remove_swap(k.size() - 1);
    for (int32_t i = 0; i < k.size(); ++i) {
        const std::array<float, 4> after = k.fat_box(i);
        EXPECT_EQ(std::memcmp(after.data(), before[static_cast<size_t>(i)].data(), sizeof after), 0) << "grain " << i;
    }
    // Some boxes do lead (wider than anchor + 2 x 0.1 on one side).
    int leading = 0;
    for (const auto& f : before) leading += (f[2] - f[0]) > 1.2f + 1e-3f;
    EXPECT_GT(leading, 0);
    step(k, e, true);
    expect_canonical(k);
}

TEST(MotionLead, RefusesBadSteps) {
    GrainKernel k(1.0, 1.0, 1.0);
    EXPECT_THROW(k.set_motion_lead(-1.0, 0.5), arches::InvalidParameter);
    EXPECT_THROW(k.set_motion_lead(2.0e6, 0.5), arches::InvalidParameter);
    EXPECT_THROW(k.set_motion_lead(10.0, 0.0), arches::InvalidParameter);
}
