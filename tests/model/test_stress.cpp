// Per-grain stress tensor (Eq. 3) and fabric against hand calculations.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/errors.h"
#include "arches/fabric.h"
#include "arches/rng.h"
#include "arches/stress.h"
#include "hand_made_configuration.h"

namespace arches {
namespace {

using test::HandMadeConfiguration;
using test::polar;

// Round-off only: every expected value is a handful of products of O(1) numbers.
constexpr double kRoundOff = 1e-12;

TEST(Stress, HandCalculationOfTwoContacts) {
    // Grain 0 at (0, 0) on the floor (z = -0.5, no overlap) with F_n = 1, F_t = 0.2,
    // and a grain at 60 deg, centres 0.999 apart (overlap 0.001) with F_n = 2, F_t = 0.5.
    HandMadeConfiguration h(10.0, -0.5);
    h.grain(0.0, 0.0);
    const auto [x1, z1] = polar(0.0, 0.0, 0.999, 60.0);
    h.grain(x1, z1);
    h.contact(0, kFloor, 0, 1.0, 0.2);
    h.contact(0, 1, 1, 2.0, 0.5);
    const std::vector<StressTensor> s = grain_stresses(h.get());
    // Floor: n = (0,-1), t = (1,0), f = (0.2, 1), b = (0, -0.5):
    //   sigma = -(4/pi) f (x) b -> xx 0, xz 0.4/pi, zx 0, zz 2/pi.
    // Grain: n = (1/2, sqrt3/2), t = (-sqrt3/2, 1/2), f = -2 n + 0.5 t = (-1.43301, -1.48205),
    //   b = 0.4995 n = (0.24975, 0.43258): xx 0.455686, xz 0.789271, zx 0.471280, zz 0.816280.
    EXPECT_NEAR(s[0].xx, 0.45568596792919963, kRoundOff);
    EXPECT_NEAR(s[0].xz, 0.4 / M_PI + 0.7892712487495755, kRoundOff);
    EXPECT_NEAR(s[0].zx, 0.4712796724519686, kRoundOff);
    EXPECT_NEAR(s[0].zz, 2.0 / M_PI + 0.816280337261228, kRoundOff);
    EXPECT_NEAR(s[0].trace(), 1.9085860775580087, kRoundOff);
    EXPECT_GT(s[0].trace(), 0.0);  // compression positive
    // Grain 1 gets -f with branch -b: the same tensor as the grain-grain part of grain 0.
    EXPECT_NEAR(s[1].xx, 0.45568596792919963, kRoundOff);
    EXPECT_NEAR(s[1].zz, 0.816280337261228, kRoundOff);
    EXPECT_NEAR(s[1].deviator(), 0.816280337261228 - 0.45568596792919963, kRoundOff);
}

TEST(Stress, SumOverGrainsEqualsSumOverContacts) {
    // sum_i A sigma_i = -sum_contacts f_i (x) (b_i - b_j) = -sum f_i (x) (r_j - r_i)
    // (for a wall contact, -f_i (x) b_i), for any forces.
    HandMadeConfiguration h(6.0, 0.0);
    Rng rng(3);
    for (int row = 0; row < 3; ++row)
        for (int k = 0; k < 5; ++k) h.grain(0.5 + k * 0.999 + 0.5 * (row % 2), 0.5 + row * 0.865);
    uint64_t order = 0;
    const auto& grains = h.get().grains;
    for (int i = 0; i < static_cast<int>(grains.size()); ++i) {
        for (int j = i + 1; j < static_cast<int>(grains.size()); ++j) {
            const double dx = grains[j].x - grains[i].x, dz = grains[j].z - grains[i].z;
            if (dx * dx + dz * dz < 1.0) h.contact(i, j, order++, rng.uniform(0, 3), rng.uniform(-1, 1));
        }
        if (grains[i].z < 0.5 + 1e-9) h.contact(i, kFloor, order++, rng.uniform(0, 3), rng.uniform(-1, 1));
        if (grains[i].x < 0.5 + 1e-9) h.contact(i, kLeftWall, order++, rng.uniform(0, 3), rng.uniform(-1, 1));
    }
    ASSERT_GT(h.get().contacts.size(), 20u);
    const double area = M_PI / 4.0;
    double grains_sum[4] = {0, 0, 0, 0};
    for (const StressTensor& s : grain_stresses(h.get())) {
        grains_sum[0] += area * s.xx;
        grains_sum[1] += area * s.xz;
        grains_sum[2] += area * s.zx;
        grains_sum[3] += area * s.zz;
    }
    double contacts_sum[4] = {0, 0, 0, 0};
    for (const ContactState& c : h.get().contacts) {
        const double tx = -c.nz, tz = c.nx;
        const double fx = -c.normal_force * c.nx + c.tangential_force * tx;
        const double fz = -c.normal_force * c.nz + c.tangential_force * tz;
        double lx, lz;
        if (c.j >= 0) {
            lx = grains[c.j].x - grains[c.i].x;
            lz = grains[c.j].z - grains[c.i].z;
        } else {
            lx = c.px - grains[c.i].x;
            lz = c.pz - grains[c.i].z;
        }
        contacts_sum[0] -= fx * lx;
        contacts_sum[1] -= fx * lz;
        contacts_sum[2] -= fz * lx;
        contacts_sum[3] -= fz * lz;
    }
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(grains_sum[k], contacts_sum[k], 1e-12 * h.get().contacts.size());
}

TEST(Fabric, IsotropicAndUniaxial) {
    HandMadeConfiguration h(10.0);
    h.grain(5, 5);
    h.grain(6, 5);
    h.grain(5, 6);
    h.contact(0, 1, 0);
    h.contact(0, 2, 1);
    h.contact(0, kFloor, 2);  // wall contacts are left out
    FabricTensor f = contact_fabric(h.get());
    EXPECT_EQ(f.contacts, 2);
    EXPECT_NEAR(f.trace(), 1.0, kRoundOff);
    EXPECT_NEAR(f.deviator_fraction(), 0.0, kRoundOff);  // one horizontal + one vertical
    HandMadeConfiguration v(10.0);
    v.grain(5, 5);
    v.grain(5, 6);
    v.contact(0, 1, 0);
    EXPECT_NEAR(contact_fabric(v.get()).deviator_fraction(), 1.0, kRoundOff);  // all vertical
    // Two contacts at +-30 deg from vertical: F_xx = 1/4, F_zz = 3/4, F_xz = 0 -> 1/2.
    HandMadeConfiguration w(10.0);
    w.grain(5, 5);
    const auto [ax, az] = polar(5, 5, 1.0, 60);
    const auto [bx, bz] = polar(5, 5, 1.0, 120);
    w.grain(ax, az);
    w.grain(bx, bz);
    w.contact(0, 1, 0);
    w.contact(0, 2, 1);
    EXPECT_NEAR(contact_fabric(w.get()).deviator_fraction(), 0.5, kRoundOff);
    EXPECT_NEAR(contact_fabric(w.get()).vertical_excess(), 0.5, kRoundOff);
    EXPECT_NEAR(f.vertical_excess(), 0.0, kRoundOff);
}

}  // namespace
}  // namespace arches

namespace arches {
namespace {

TEST(Stress, UnequalDisksUseTheirOwnAreaAndBranchVectors) {
    // A large grain (d = 1.4) at the origin and a small one (d = 1) at 60 deg,
    // centres 1.199 apart (overlap 0.001), F_n = 2, F_t = 0.5. Hand calculation:
    //   n = (1/2, sqrt3/2), t = (-sqrt3/2, 1/2), f on the large grain = -2 n + 0.5 t;
    //   b_large = (0.7 - 0.0005) n, b_small = -(0.5 - 0.0005) n;
    //   sigma_large = -f (x) b_large / (pi 0.7^2), sigma_small = -(-f) (x) b_small / (pi 0.5^2).
    HandMadeConfiguration h(10.0, -10.0);
    h.grain(0.0, 0.0, 1.4);
    const auto [x1, z1] = polar(0.0, 0.0, 1.199, 60.0);
    h.grain(x1, z1, 1.0);
    h.contact(0, 1, 0, 2.0, 0.5);
    ASSERT_NEAR(h.get().contacts[0].overlap, 0.001, kRoundOff);
    const std::vector<StressTensor> s = grain_stresses(h.get());
    const double nx = 0.5, nz = std::sqrt(3.0) / 2.0, tx = -nz, tz = nx;
    const double fx = -2.0 * nx + 0.5 * tx, fz = -2.0 * nz + 0.5 * tz;
    const double bl = 0.6995, bs = 0.4995;
    const double al = M_PI * 0.49, as = M_PI * 0.25;
    EXPECT_NEAR(s[0].xx, -fx * bl * nx / al, kRoundOff);
    EXPECT_NEAR(s[0].xz, -fx * bl * nz / al, kRoundOff);
    EXPECT_NEAR(s[0].zx, -fz * bl * nx / al, kRoundOff);
    EXPECT_NEAR(s[0].zz, -fz * bl * nz / al, kRoundOff);
    EXPECT_NEAR(s[1].xx, -fx * bs * nx / as, kRoundOff);
    EXPECT_NEAR(s[1].zz, -fz * bs * nz / as, kRoundOff);
    // The identity sum_i area_i sigma_i = -f (x) (r_j - r_i): the centre separation,
    // whatever the sizes (the contact point drops out).
    const double sep = 1.199;
    EXPECT_NEAR(al * s[0].xx + as * s[1].xx, -fx * sep * nx, kRoundOff);
    EXPECT_NEAR(al * s[0].xz + as * s[1].xz, -fx * sep * nz, kRoundOff);
    EXPECT_NEAR(al * s[0].zx + as * s[1].zx, -fz * sep * nx, kRoundOff);
    EXPECT_NEAR(al * s[0].zz + as * s[1].zz, -fz * sep * nz, kRoundOff);
}

TEST(Stress, SizesThatDoNotMatchTheGrainsAreRefused) {
    HandMadeConfiguration h(10.0);
    h.grain(1.0, 1.0, 1.2);
    h.grain(3.0, 1.0, 0.8);
    Configuration c = h.get();
    c.masses.pop_back();
    EXPECT_THROW(grain_stresses(c), InvalidParameter);
    c = h.get();
    c.diameters[1] = -1.0;
    EXPECT_THROW(grain_stresses(c), InvalidParameter);
}

}  // namespace
}  // namespace arches
