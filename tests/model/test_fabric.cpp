// Fabric with and without wall contacts against hand calculations, and the noise
// floor of the deviator fraction against a Monte Carlo of isotropic normals.
// (The grain-grain basics are in tests/model/test_stress.cpp, Fabric.IsotropicAndUniaxial.)
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arches/errors.h"
#include "arches/fabric.h"
#include "arches/rng.h"
#include "hand_made_configuration.h"

using namespace arches;
using arches::test::HandMadeConfiguration;
using arches::test::polar;

namespace {

// Round-off only: averages of a handful of products of O(1) numbers.
constexpr double kRoundOff = 1e-12;

}  // namespace

TEST(Fabric, VerticalContactsWithAndWithoutTheFloor) {
    // A column of three grains on the floor: two vertical grain-grain contacts and a
    // floor contact (normal (0,-1)): every normal is vertical in both sets.
    HandMadeConfiguration h(4.0, 0.0);
    h.grain(2.0, 0.5);
    h.grain(2.0, 1.499);
    h.grain(2.0, 2.498);
    h.contact(0, kFloor, 0);
    h.contact(0, 1, 1);
    h.contact(1, 2, 2);
    for (const FabricContacts set : {FabricContacts::GrainGrain, FabricContacts::WithWalls}) {
        const FabricTensor f = contact_fabric(h.get(), set);
        EXPECT_NEAR(f.zz, 1.0, kRoundOff);
        EXPECT_NEAR(f.xx, 0.0, kRoundOff);
        EXPECT_NEAR(f.deviator_fraction(), 1.0, kRoundOff);
        EXPECT_NEAR(f.vertical_excess(), 1.0, kRoundOff);
    }
    EXPECT_EQ(contact_fabric(h.get(), FabricContacts::GrainGrain).contacts, 2);
    EXPECT_EQ(contact_fabric(h.get(), FabricContacts::GrainGrain).wall_contacts, 0);
    EXPECT_EQ(contact_fabric(h.get(), FabricContacts::WithWalls).contacts, 3);
    EXPECT_EQ(contact_fabric(h.get(), FabricContacts::WithWalls).wall_contacts, 1);
}

TEST(Fabric, WallContactsByHand) {
    // Grain 0 in the bottom-left corner touches the floor, the left wall, grain 1 to
    // its right (n = (1,0)) and grain 2 above it (n = (0,1)).
    HandMadeConfiguration h(10.0, 0.0);
    h.grain(0.5, 0.5);
    h.grain(1.499, 0.5);
    h.grain(0.5, 1.499);
    h.contact(0, kFloor, 0);     // contact point z = 0
    h.contact(0, kLeftWall, 1);  // z = 0.5
    h.contact(0, 1, 2);          // z = 0.5
    h.contact(0, 2, 3);          // z = 0.9995
    // Grain-grain: one horizontal, one vertical -> F = diag(1/2, 1/2), isotropic.
    const FabricTensor gg = contact_fabric(h.get(), FabricContacts::GrainGrain);
    EXPECT_NEAR(gg.deviator_fraction(), 0.0, kRoundOff);
    EXPECT_NEAR(gg.vertical_excess(), 0.0, kRoundOff);
    // With walls: two horizontal (left wall, grain 1), two vertical (floor, grain 2): still isotropic.
    const FabricTensor all = contact_fabric(h.get(), FabricContacts::WithWalls);
    EXPECT_EQ(all.contacts, 4);
    EXPECT_EQ(all.wall_contacts, 2);
    EXPECT_NEAR(all.xx, 0.5, kRoundOff);
    EXPECT_NEAR(all.zz, 0.5, kRoundOff);
    EXPECT_NEAR(all.deviator_fraction(), 0.0, kRoundOff);
    // The band [0.25, 2] drops the floor contact (z = 0): xx = 2/3, zz = 1/3, so
    // the side wall tips the fabric to the horizontal: excess -1/3, deviator 1/3.
    const FabricTensor band = contact_fabric(h.get(), FabricContacts::WithWalls, 0.25, 2.0);
    EXPECT_EQ(band.contacts, 3);
    EXPECT_EQ(band.wall_contacts, 1);
    EXPECT_NEAR(band.vertical_excess(), -1.0 / 3.0, kRoundOff);
    EXPECT_NEAR(band.deviator_fraction(), 1.0 / 3.0, kRoundOff);
    // The band [-1, 0.75] drops grain 2's contact: floor, left wall, grain 1 ->
    // xx = 2/3, zz = 1/3 with walls; only the horizontal grain contact without.
    EXPECT_NEAR(contact_fabric(h.get(), FabricContacts::WithWalls, -1.0, 0.75).vertical_excess(), -1.0 / 3.0,
                kRoundOff);
    EXPECT_NEAR(contact_fabric(h.get(), -1.0, 0.75).vertical_excess(), -1.0, kRoundOff);
}

TEST(Fabric, FloorContactShiftsATiltedFabric) {
    // Grain 0 on the floor with one grain-grain contact at 60 deg from x,
    // n = (1/2, sqrt3/2). Grain-grain alone: xx 1/4, zz 3/4, xz sqrt3/4 ->
    // excess 1/2, deviator 1 (a single normal is maximally anisotropic).
    // With the floor (0,-1): xx 1/8, zz 7/8, xz sqrt3/8 -> excess 3/4,
    // deviator sqrt((3/4)^2 + 4 * 3/64) = sqrt(12/16) = sqrt3/2.
    HandMadeConfiguration h(10.0, 0.0);
    h.grain(5.0, 0.5);
    const auto [x1, z1] = polar(5.0, 0.5, 0.999, 60.0);
    h.grain(x1, z1);
    h.contact(0, kFloor, 0);
    h.contact(0, 1, 1);
    const FabricTensor gg = contact_fabric(h.get(), FabricContacts::GrainGrain);
    EXPECT_NEAR(gg.vertical_excess(), 0.5, kRoundOff);
    EXPECT_NEAR(gg.deviator_fraction(), 1.0, kRoundOff);
    const FabricTensor all = contact_fabric(h.get(), FabricContacts::WithWalls);
    EXPECT_NEAR(all.xx, 1.0 / 8.0, kRoundOff);
    EXPECT_NEAR(all.zz, 7.0 / 8.0, kRoundOff);
    EXPECT_NEAR(all.xz, std::sqrt(3.0) / 8.0, kRoundOff);
    EXPECT_NEAR(all.vertical_excess(), 0.75, kRoundOff);
    EXPECT_NEAR(all.deviator_fraction(), std::sqrt(3.0) / 2.0, kRoundOff);
}

TEST(Fabric, EvenlySpacedNormalsAreIsotropic) {
    // K normals at 2 pi k / K + offset: sum_k exp(2 i a_k) = 0 for every K >= 3,
    // so both measures vanish, whatever the offset.
    for (const int k_count : {3, 5, 7}) {
        HandMadeConfiguration h(20.0, 0.0);
        h.grain(10.0, 10.0);
        for (int k = 0; k < k_count; ++k) {
            const auto [x, z] = polar(10.0, 10.0, 0.999, 17.0 + 360.0 * k / k_count);
            h.grain(x, z);
            h.contact(0, k + 1, static_cast<uint64_t>(k));
        }
        const FabricTensor f = contact_fabric(h.get(), FabricContacts::WithWalls);
        EXPECT_EQ(f.contacts, k_count);
        EXPECT_NEAR(f.trace(), 1.0, kRoundOff);
        EXPECT_NEAR(f.deviator_fraction(), 0.0, kRoundOff) << k_count << " normals";
        EXPECT_NEAR(f.vertical_excess(), 0.0, kRoundOff) << k_count << " normals";
    }
}

TEST(Fabric, GrainGrainSetIsTheOriginalFabric) {
    // The original contact_fabric(config, z_lo, z_hi) is the GrainGrain set, and
    // both equal an independent sum over the grain-grain contacts in the band.
    HandMadeConfiguration h(6.0, 0.0);
    Rng rng(9);
    for (int k = 0; k < 40; ++k) h.grain(rng.uniform(0.5, 5.5), rng.uniform(0.5, 8.0));
    for (int k = 0; k < 60; ++k) {
        const int32_t i = static_cast<int32_t>(rng.below(40));
        const int32_t j = static_cast<int32_t>(rng.below(43)) - 3;  // walls -3..-1 or a grain
        if (j == i) continue;
        h.contact(i, j, static_cast<uint64_t>(k));
    }
    const double lo = 2.0, hi = 6.0;
    double xx = 0.0, xz = 0.0, zz = 0.0;
    int n = 0;
    for (const ContactState& c : h.get().contacts) {
        if (is_wall(c.j) || c.pz < lo || c.pz > hi) continue;
        xx += c.nx * c.nx;
        xz += c.nx * c.nz;
        zz += c.nz * c.nz;
        ++n;
    }
    ASSERT_GT(n, 5);
    const FabricTensor a = contact_fabric(h.get(), lo, hi);
    const FabricTensor b = contact_fabric(h.get(), FabricContacts::GrainGrain, lo, hi);
    EXPECT_EQ(a.contacts, n);
    EXPECT_EQ(b.contacts, n);
    EXPECT_NEAR(a.xx, xx / n, kRoundOff);
    EXPECT_NEAR(a.xz, xz / n, kRoundOff);
    EXPECT_NEAR(a.zz, zz / n, kRoundOff);
    EXPECT_EQ(a.xx, b.xx);
    EXPECT_EQ(a.xz, b.xz);
    EXPECT_EQ(a.zz, b.zz);
    EXPECT_GT(contact_fabric(h.get(), FabricContacts::WithWalls, lo, hi).wall_contacts, 0);
}

TEST(Fabric, NoiseFloorOfIsotropicNormals) {
    EXPECT_NEAR(fabric_noise_floor(200), std::sqrt(M_PI / 800.0), 1e-15);
    EXPECT_THROW(fabric_noise_floor(0), InvalidParameter);
    // M sets of N_c independent normals, angles uniform in [0, 2 pi). The deviator
    // fraction D is |<exp(2 i a)>|: E D = sqrt(pi / (4 N_c)) up to a relative
    // 1/(16 N_c) = 3e-4 (2e-5 absolute, a tenth of the standard error below), and
    // E D^2 = 1 / N_c exactly. The signed excess averages to 0.
    const int32_t n_c = 200;
    const int sets = 40000;
    Rng rng(31);
    Configuration c;
    c.grains.push_back({0, 0, 0, 0, 0, 0});
    c.contacts.resize(n_c);
    for (ContactState& k : c.contacts) {
        k.i = 0;
        k.j = 1;  // a grain (contact_fabric reads only j's sign, the normal and pz)
    }
    double sum = 0.0, sum2 = 0.0, sum4 = 0.0, excess = 0.0, excess2 = 0.0;
    for (int s = 0; s < sets; ++s) {
        for (ContactState& k : c.contacts) {
            const double a = 2.0 * M_PI * rng.uniform();
            k.nx = std::cos(a);
            k.nz = std::sin(a);
        }
        const FabricTensor f = contact_fabric(c);
        ASSERT_EQ(f.contacts, n_c);
        const double d = f.deviator_fraction(), e = f.vertical_excess();
        sum += d;
        sum2 += d * d;
        sum4 += d * d * d * d;
        excess += e;
        excess2 += e * e;
    }
    const double mean = sum / sets, mean2 = sum2 / sets, mean_e = excess / sets;
    const double se = std::sqrt((mean2 - mean * mean) / (sets - 1));
    const double se2 = std::sqrt((sum4 / sets - mean2 * mean2) / (sets - 1));
    const double se_e = std::sqrt((excess2 / sets - mean_e * mean_e) / (sets - 1));
    // Within 3 standard errors (a 0.3% chance of failing for a correct formula).
    EXPECT_NEAR(mean, fabric_noise_floor(n_c), 3.0 * se);
    EXPECT_NEAR(mean2, 1.0 / n_c, 3.0 * se2);
    EXPECT_NEAR(mean_e, 0.0, 3.0 * se_e);
}
