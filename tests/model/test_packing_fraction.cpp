// The slab packing fraction: exact clipping and the slab placement.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/errors.h"
#include "arches/packing_fraction.h"

using namespace arches;

TEST(PackingFraction, BandAreaIsExactForHalvesAndSegments) {
    const double r = 0.5;
    // A band through the centre up to the top holds exactly half the disk.
    EXPECT_NEAR(disk_area_in_band(0.0, r, 0.0, 1.0), M_PI * r * r / 2, 1e-15);
    // A band covering the whole disk holds all of it.
    EXPECT_NEAR(disk_area_in_band(3.0, r, -10.0, 10.0), M_PI * r * r, 1e-15);
    // Segment of height r/2 above the chord: r^2 acos(1/2) - (r/2) sqrt(r^2 - r^2/4).
    const double seg = r * r * std::acos(0.5) - 0.5 * r * std::sqrt(0.75 * r * r);
    EXPECT_NEAR(disk_area_in_band(0.0, r, 0.5 * r, 5.0), seg, 1e-15);
    EXPECT_EQ(disk_area_in_band(0.0, r, 2.0, 3.0), 0.0);
}

TEST(PackingFraction, SquareLatticeGivesPiOverFourWhateverTheCut) {
    // Columns of touching disks on a square lattice: a slab spanning an integer
    // number of lattice periods holds pi/4 of its area exactly (the clipped parts
    // of the cut disks add up to whole disks).
    Configuration c;
    c.box_width = 8.0;
    c.box_z = 0.0;
    for (int col = 0; col < 8; ++col)
        for (int row = 0; row < 20; ++row) c.grains.push_back({0.5 + col, 0.5 + row, 0, 0, 0, 0});
    // H = 20, z_cm = 10, slab = [5, 15]: 10 full periods.
    const PackingFraction p = measure_packing_fraction(c);
    EXPECT_NEAR(p.column_height, 20.0, 1e-12);
    EXPECT_NEAR(p.centre_of_mass_z, 10.0, 1e-12);
    EXPECT_NEAR(p.slab_bottom, 5.0, 1e-12);
    EXPECT_NEAR(p.slab_top, 15.0, 1e-12);
    EXPECT_NEAR(p.phi, M_PI / 4, 1e-12);
}

TEST(PackingFraction, ClippingCountsOnlyTheInsideOfCutDisks) {
    // One column of 4 disks; a slab fraction of 0.3 puts the edges at 2 +- 0.6,
    // cutting disks 1 and 2 (centres 1.5 and 2.5) 0.1 below/above their centres.
    Configuration c;
    c.box_width = 1.0;
    for (int row = 0; row < 4; ++row) c.grains.push_back({0.5, 0.5 + row, 0, 0, 0, 0});
    const PackingFraction p = measure_packing_fraction(c, {0.3});
    const double expected =
        (disk_area_in_band(1.5, 0.5, 1.4, 2.6) + disk_area_in_band(2.5, 0.5, 1.4, 2.6) +
         disk_area_in_band(0.5, 0.5, 1.4, 2.6) + disk_area_in_band(3.5, 0.5, 1.4, 2.6)) / 1.2;
    EXPECT_NEAR(p.phi, expected, 1e-14);
    // Disks 1 and 2 each put half their area plus a strip of width 0.1 (area < 0.1)
    // into the 1.2-high slab: phi in (pi/4 / 1.2, (pi/4 + 0.2) / 1.2).
    EXPECT_GT(p.phi, M_PI / 4 / 1.2);
    EXPECT_LT(p.phi, (M_PI / 4 + 0.2) / 1.2);
    EXPECT_THROW(measure_packing_fraction(c, {0.0}), InvalidParameter);
}

TEST(PackingFraction, MixedRadiiAreClippedEachWithItsOwnRadius) {
    // A small disk (d = 1) at z = 1 and a large one (d = 1.4) at z = 3 in a box
    // 10 wide on the floor z = 0: the column's top is 3.7, the centre of mass 2.
    // A slab fraction 2 / 3.7 makes the slab [1, 3]: it cuts both disks through
    // their centres, so it holds half of each, pi (0.5^2 + 0.7^2) / 2, in 2 x 10.
    Configuration c;
    c.box_width = 10.0;
    c.grains.push_back({2.0, 1.0, 0, 0, 0, 0});
    c.grains.push_back({6.0, 3.0, 0, 0, 0, 0});
    c.diameters = {1.0, 1.4};
    c.masses = {1.0, 1.96};
    const PackingFraction p = measure_packing_fraction(c, {2.0 / 3.7});
    EXPECT_NEAR(p.column_height, 3.7, 1e-14);
    EXPECT_NEAR(p.slab_bottom, 1.0, 1e-14);
    EXPECT_NEAR(p.slab_top, 3.0, 1e-14);
    EXPECT_NEAR(p.phi, M_PI * (0.25 + 0.49) / 2.0 / 20.0, 1e-14);
}
