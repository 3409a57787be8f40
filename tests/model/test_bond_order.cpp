// Bond-orientational order psi6 on lattices with known answers, a random gas, and
// the cell grid against an all-pairs search.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "arches/bond_order.h"
#include "arches/errors.h"
#include "arches/rng.h"
#include "hand_made_configuration.h"

using namespace arches;

namespace {

// Lattice values are sums of at most six unit phasors u^6 built from coordinates
// O(10) d: each carries a rounding of a few 1e-16, so 1e-9 is loose by orders.
constexpr double kLattice = 1e-9;

constexpr int kSide = 15;
const double kRowHeight = std::sqrt(3.0) / 2.0;

// A kSide x kSide hexagonal patch at spacing d, rows along x, rotated by `angle`
// about the origin; grain index = row * kSide + column.
Configuration hexagonal_patch(double angle = 0.0) {
    Configuration c;
    c.box_width = kSide + 1.0;
    const double ca = std::cos(angle), sa = std::sin(angle);
    for (int row = 0; row < kSide; ++row)
        for (int col = 0; col < kSide; ++col) {
            const double x = col + 0.5 * (row % 2), z = row * kRowHeight;
            c.grains.push_back({ca * x - sa * z, sa * x + ca * z, 0, 0, 0, 0});
        }
    return c;
}

// The grains of the patch with six neighbours: rows 1..13 and columns 1..13.
// In those rows the two end grains have bonds on one side only: an even row
// (x = col) starts with 3 (right, upper and lower right) and ends with 5; an odd
// row (x = col + 1/2) starts with 5 and ends with 3.
std::vector<int32_t> patch_interior() {
    std::vector<int32_t> out;
    for (int row = 1; row < kSide - 1; ++row)
        for (int col = 1; col < kSide - 1; ++col) out.push_back(row * kSide + col);
    return out;
}

// psi6 by an all-pairs search and trigonometry, independent of the module's grid and u^6.
std::vector<GrainBondOrder> brute_force(const Configuration& c, double cutoff) {
    std::vector<GrainBondOrder> out(c.grains.size());
    for (size_t i = 0; i < c.grains.size(); ++i) {
        std::complex<double> sum = 0.0;
        int n = 0;
        for (size_t j = 0; j < c.grains.size(); ++j) {
            if (j == i) continue;
            const double dx = c.grains[j].x - c.grains[i].x, dz = c.grains[j].z - c.grains[i].z;
            if (dx * dx + dz * dz >= cutoff * cutoff) continue;
            sum += std::polar(1.0, 6.0 * std::atan2(dz, dx));
            ++n;
        }
        out[i].neighbours = n;
        out[i].psi6 = sum / static_cast<double>(std::max(n, 6));
    }
    return out;
}

}  // namespace

TEST(BondOrder, HexagonalPatchIsOrderedInsideAndNSixthsAtItsEdges) {
    const Configuration c = hexagonal_patch();
    const std::vector<GrainBondOrder> g = grain_bond_order(c);
    int six = 0;
    for (size_t i = 0; i < g.size(); ++i) {
        if (g[i].neighbours != 6) continue;
        ++six;
        EXPECT_NEAR(g[i].modulus(), 1.0, kLattice) << "grain " << i;
        EXPECT_NEAR(g[i].psi6.imag(), 0.0, kLattice) << "grain " << i;  // bonds at multiples of 60 deg
    }
    EXPECT_EQ(six, 13 * 13);
    const BondOrderSummary s = summarize_bond_order(g, patch_interior());
    EXPECT_EQ(s.grains, 13 * 13);
    EXPECT_NEAR(s.mean_modulus, 1.0, kLattice);
    EXPECT_NEAR(s.global_order, 1.0, kLattice);
    EXPECT_EQ(s.crystalline_fraction, 1.0);
    EXPECT_EQ(s.mean_neighbours, 6.0);
    // An end grain with n aligned bonds gets n/6; a bottom corner 2/6 or 3/6.
    EXPECT_EQ(g[1 * kSide + 0].neighbours, 5);  // odd row, left end
    EXPECT_NEAR(g[1 * kSide + 0].modulus(), 5.0 / 6.0, kLattice);
    EXPECT_EQ(g[2 * kSide + 0].neighbours, 3);  // even row, left end
    EXPECT_NEAR(g[2 * kSide + 0].modulus(), 3.0 / 6.0, kLattice);
    EXPECT_EQ(g[0].neighbours, 2);               // bottom-left corner: right, upper right
    EXPECT_NEAR(g[0].modulus(), 2.0 / 6.0, kLattice);
    EXPECT_EQ(g[kSide - 1].neighbours, 3);       // bottom-right corner: left, upper left, upper right
    EXPECT_NEAR(g[kSide - 1].modulus(), 3.0 / 6.0, kLattice);
    // The band of rows 1..13 (edges between rows): per row 13 interior grains at 1
    // and end grains at 5/6 and 3/6, all with phase 0 -> mean and global order
    // (13 + 8/6) / 15 = 43/45; 5/6 > 0.7 > 3/6, so 14 of 15 are crystalline.
    const BondOrderSummary band = measure_bond_order(c, {}, 0.5 * kRowHeight, 13.5 * kRowHeight);
    EXPECT_EQ(band.grains, 13 * 15);
    EXPECT_NEAR(band.mean_modulus, 43.0 / 45.0, kLattice);
    EXPECT_NEAR(band.global_order, 43.0 / 45.0, kLattice);
    EXPECT_NEAR(band.crystalline_fraction, 14.0 / 15.0, 1e-15);  // a ratio of small integers
    // The band's edges are included: [row 1, row 1] holds row 1's 15 grains.
    EXPECT_EQ(measure_bond_order(c, {}, kRowHeight, kRowHeight).grains, kSide);
    // Default band: the whole patch.
    EXPECT_EQ(measure_bond_order(c).grains, kSide * kSide);
}

TEST(BondOrder, RotatedPatchKeepsItsModulusAndTurnsItsPhaseSixfold) {
    const double angle = 0.3737;  // arbitrary, 6 * angle = 2.2422 rad, inside (-pi, pi]
    const std::vector<GrainBondOrder> g = grain_bond_order(hexagonal_patch(angle));
    for (const int32_t i : patch_interior()) {
        ASSERT_EQ(g[static_cast<size_t>(i)].neighbours, 6) << "grain " << i;  // distances are unchanged
        EXPECT_NEAR(g[static_cast<size_t>(i)].modulus(), 1.0, kLattice) << "grain " << i;
        EXPECT_NEAR(g[static_cast<size_t>(i)].phase(), 6.0 * angle, kLattice) << "grain " << i;
    }
    const BondOrderSummary s = summarize_bond_order(g, patch_interior());
    EXPECT_NEAR(s.mean_modulus, 1.0, kLattice);
    EXPECT_NEAR(s.global_order, 1.0, kLattice);  // one orientation: the phases agree
}

TEST(BondOrder, SquareLatticeCancels) {
    // Four bonds at 0, 90, 180, 270 deg: exp(6 i k pi/2) = (-1)^k sums to 0. The
    // diagonals (sqrt 2 d = 1.41 d) lie beyond the 1.2 d cutoff.
    Configuration c;
    for (int row = 0; row < kSide; ++row)
        for (int col = 0; col < kSide; ++col) c.grains.push_back({0.5 + col, 0.5 + row, 0, 0, 0, 0});
    const std::vector<GrainBondOrder> g = grain_bond_order(c);
    int interior = 0;
    for (int row = 1; row < kSide - 1; ++row)
        for (int col = 1; col < kSide - 1; ++col) {
            const GrainBondOrder& x = g[static_cast<size_t>(row * kSide + col)];
            EXPECT_EQ(x.neighbours, 4);
            EXPECT_NEAR(x.modulus(), 0.0, kLattice);
            ++interior;
        }
    EXPECT_EQ(interior, 13 * 13);
    // An edge grain (0, 90, 180 deg: 1 - 1 + 1) gets 1/6.
    EXPECT_EQ(g[5].neighbours, 3);
    EXPECT_NEAR(g[5].modulus(), 1.0 / 6.0, kLattice);
    EXPECT_EQ(measure_bond_order(c).crystalline_fraction, 0.0);
}

TEST(BondOrder, RandomGasIsDisordered) {
    // 500 non-overlapping disks by random sequential insertion in a square of area
    // 500 (pi/4) / 0.3 (area fraction 0.3, far below RSA jamming at 0.55).
    const int n = 500;
    const double side = std::sqrt(n * M_PI / 4.0 / 0.3);
    Rng rng(2024);
    Configuration c;
    c.box_width = side;
    int attempts = 0;
    while (static_cast<int>(c.grains.size()) < n) {
        ASSERT_LT(++attempts, 1000000) << "insertion stalled at " << c.grains.size();
        const double x = rng.uniform(0.5, side - 0.5), z = rng.uniform(0.5, side - 0.5);
        bool free = true;
        for (const GrainState& g : c.grains)
            if ((g.x - x) * (g.x - x) + (g.z - z) * (g.z - z) < 1.0) {
                free = false;
                break;
            }
        if (free) c.grains.push_back({x, z, 0, 0, 0, 0});
    }
    const BondOrderSummary s = measure_bond_order(c);
    EXPECT_EQ(s.grains, n);
    // At number density 0.38 / d^2 a grain has ~0.5-1 neighbours within 1.2 d
    // (the annulus 1 < r < 1.2 holds 1.38 d^2). With n random bonds E|psi6| is
    // E|sum of n unit phasors| / 6: 0, 1/6, 0.21, 0.28 for n = 0..3, so the mean is
    // near 0.1, against 1 for a crystal; 0.2 would need most grains to have 2-3
    // neighbours, which this density does not allow.
    EXPECT_LT(s.mean_modulus, 0.2);
    EXPECT_LT(s.mean_neighbours, 2.0);
    EXPECT_EQ(s.crystalline_fraction, 0.0);  // > 0.7 needs >= 5 neighbours (n/6 at best)
    EXPECT_LT(s.global_order, s.mean_modulus);
}

TEST(BondOrder, GridFindsTheSameNeighboursAsAllPairs) {
    // A dense random cloud (overlaps allowed: only the neighbour search is under
    // test), with negative coordinates, at three cutoffs (cells of 0.7, 1.2, 2.5 d).
    Rng rng(77);
    Configuration c;
    for (int k = 0; k < 1500; ++k) c.grains.push_back({rng.uniform(-12.0, 18.0), rng.uniform(-3.0, 17.0), 0, 0, 0, 0});
    // A far-flung grain makes the bounding box 1e6 d tall: the grid widens its
    // cells to stay O(N) and must still find every neighbour.
    Configuration far = c;
    far.grains.push_back({0.0, 1.0e6, 0, 0, 0, 0});
    for (const Configuration* config : {&c, &far})
        for (const double cutoff : {0.7, 1.2, 2.5}) {
            BondOrderDef def;
            def.neighbour_cutoff = cutoff;
            const std::vector<GrainBondOrder> grid = grain_bond_order(*config, def);
            const std::vector<GrainBondOrder> all = brute_force(*config, cutoff);
            ASSERT_EQ(grid.size(), all.size());
            int64_t bonds = 0;
            for (size_t i = 0; i < grid.size(); ++i) {
                ASSERT_EQ(grid[i].neighbours, all[i].neighbours) << "grain " << i << " cutoff " << cutoff;
                bonds += grid[i].neighbours;
                // u^6 against polar(1, 6 atan2): a few ulp per bond, up to ~60 bonds at 2.5 d.
                EXPECT_NEAR(grid[i].psi6.real(), all[i].psi6.real(), 1e-12) << "grain " << i;
                EXPECT_NEAR(grid[i].psi6.imag(), all[i].psi6.imag(), 1e-12) << "grain " << i;
            }
            EXPECT_GT(bonds, 1500) << "the cloud is dense enough to test the search";
        }
}

TEST(BondOrder, ValidateNamesTheParameter) {
    BondOrderDef def;
    EXPECT_NO_THROW(validate(def));
    def.neighbour_cutoff = 0.0;
    try {
        validate(def);
        FAIL() << "cutoff 0 accepted";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "bond_order.neighbour_cutoff");
    }
    def = {};
    def.crystalline_threshold = 1.0;
    EXPECT_THROW(validate(def), InvalidParameter);
    def.crystalline_threshold = std::nan("");
    EXPECT_THROW(grain_bond_order(hexagonal_patch(), def), InvalidParameter);
    Configuration bad = hexagonal_patch();
    bad.grains[3].z = std::nan("");
    EXPECT_THROW(grain_bond_order(bad), InvalidParameter);
    const std::vector<GrainBondOrder> g(4);
    EXPECT_THROW(summarize_bond_order(g, {4}), InvalidParameter);
    // Empty set: no grains, NaN means.
    const BondOrderSummary empty = summarize_bond_order(g, {});
    EXPECT_EQ(empty.grains, 0);
    EXPECT_TRUE(std::isnan(empty.mean_modulus));
    EXPECT_TRUE(grain_bond_order(Configuration{}).empty());
}

namespace arches {
namespace {

TEST(BondOrder, TheCutoffScalesWithThePairsContactDistance) {
    // A large grain (d = 1.4) ringed by six large ones 1.4 apart (touching), and a
    // small grain far away that makes the pile polydisperse. The cutoff 1.2 counts
    // in contact distances: 1.68 for a large pair, so the ring is found and the
    // centre is perfectly hexagonal; an unscaled 1.2 would find no neighbour.
    test::HandMadeConfiguration h(40.0);
    h.grain(10.0, 10.0, 1.4);
    for (int k = 0; k < 6; ++k) {
        const auto [x, z] = test::polar(10.0, 10.0, 1.4, 60.0 * k + 15.0);
        h.grain(x, z, 1.4);
    }
    h.grain(30.0, 30.0, 1.0);
    const std::vector<GrainBondOrder> order = grain_bond_order(h.get());
    EXPECT_EQ(order[0].neighbours, 6);
    EXPECT_NEAR(order[0].modulus(), 1.0, 1e-12);
    EXPECT_EQ(order[7].neighbours, 0);
    EXPECT_EQ(large_species(h.get()), (std::vector<uint8_t>{1, 1, 1, 1, 1, 1, 1, 0}));
}

TEST(BondOrder, MixingIndexOfAlternatingAndOfDemixedSpecies) {
    // A row of touching grains, large and small alternating: every bond is unlike,
    // twice the random mix's 2 x (1 - x) = 1/2 at x = 1/2.
    test::HandMadeConfiguration row(40.0);
    double x = 1.0;
    for (int k = 0; k < 8; ++k) {
        const double d = k % 2 ? 1.0 : 1.4;
        if (k > 0) x += 0.5 * d;
        row.grain(x, 5.0, d);
        x += 0.5 * d;
    }
    const NeighbourMixing alternating = neighbour_mixing(row.get());
    EXPECT_DOUBLE_EQ(alternating.large_fraction, 0.5);
    EXPECT_DOUBLE_EQ(alternating.unlike_fraction, 1.0);
    EXPECT_DOUBLE_EQ(alternating.mixing_index, 2.0);
    // Two rows far apart, one of each species: no unlike bond, index 0.
    test::HandMadeConfiguration apart(40.0);
    for (int k = 0; k < 4; ++k) apart.grain(1.0 + 1.4 * k, 5.0, 1.4);
    for (int k = 0; k < 4; ++k) apart.grain(1.0 + 1.0 * k, 20.0, 1.0);
    const NeighbourMixing demixed = neighbour_mixing(apart.get());
    EXPECT_DOUBLE_EQ(demixed.unlike_fraction, 0.0);
    EXPECT_DOUBLE_EQ(demixed.mixing_index, 0.0);
    // Monodisperse: no species.
    test::HandMadeConfiguration mono(10.0);
    mono.grain(1.0, 1.0);
    mono.grain(2.0, 1.0);
    EXPECT_TRUE(std::isnan(neighbour_mixing(mono.get()).mixing_index));
}

}  // namespace
}  // namespace arches
