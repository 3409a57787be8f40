// deposit_tiled(): copies of a settled pile side by side and on top of each other,
// the start of the large piles of arches_bench --scaling.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arches/errors.h"
#include "pile_fixture.h"

using namespace arches;
using arches::testing::PileContext;

namespace {

// 60 grains settled in a box 6 d wide (about 11 layers).
const Configuration& settled_tile() {
    static const Configuration tile = [] {
        PileDef def;
        def.box_width = 6.0;
        PileContext ctx(def);
        DepositionDef dep;
        dep.grain_count = 60;
        dep.seed = 4;
        ctx.deposit(dep);
        EXPECT_TRUE(ctx.settle().at_rest);
        return ctx.pile().configuration();
    }();
    return tile;
}

}  // namespace

TEST(Tiling, CopiesAreShiftedByTheTileWidthAndHeight) {
    const Configuration& tile = settled_tile();
    PileDef def;
    def.box_width = 3 * tile.box_width;
    Pile pile(def);
    TilingDef tiling;
    tiling.columns = 3;
    tiling.rows = 2;
    tiling.row_gap = 0.05;
    deposit_tiled(pile, tile, tiling);
    const int32_t n = static_cast<int32_t>(tile.grains.size());
    ASSERT_EQ(pile.grain_count(), 6 * n);
    double top = 0.0;
    for (const GrainState& g : tile.grains) top = std::max(top, g.z + 0.5);
    // Grain (c = 2, r = 1, k): the tile's grain k moved by 2 L0 and (top + gap); grains
    // pressed into a wall by their contact (overlap ~1e-5 d) are moved onto it.
    for (int32_t k = 0; k < n; ++k) {
        const GrainState& g = pile.grain((1 * 3 + 2) * n + k);
        EXPECT_NEAR(g.x, 2 * tile.box_width + tile.grains[k].x, 1e-3);
        EXPECT_NEAR(g.z, top + 0.05 + tile.grains[k].z, 1e-3);
        EXPECT_EQ(g.vx, 0.0);
        EXPECT_EQ(g.vz, 0.0);
    }
}

// The tiled start is a valid dense start: it settles, and at rest the walls carry
// the whole weight (static equilibrium, to the rest criterion's force bound of
// 1e-3 mg per grain).
TEST(Tiling, TiledPileSettlesAndTheWallsCarryItsWeight) {
    const Configuration& tile = settled_tile();
    PileDef def;
    def.box_width = 2 * tile.box_width;
    PileContext ctx(def);
    TilingDef tiling;
    deposit_tiled(ctx.pile(), tile, tiling);
    ASSERT_EQ(ctx.pile().grain_count(), 4 * static_cast<int32_t>(tile.grains.size()));
    const RestResult rest = ctx.settle();
    ASSERT_TRUE(rest.at_rest);
    // Settling from the tiled start is short: the upper row falls 0.05 d, the seams adjust.
    EXPECT_LT(rest.elapsed, 30.0);
    const arches::testing::WallForceSum w = arches::testing::sum_wall_forces(ctx.pile().configuration());
    EXPECT_NEAR(w.vertical(), ctx.weight(), 1e-3 * ctx.pile().grain_count());
}

TEST(Tiling, WrongBoxWidthIsRefused) {
    const Configuration& tile = settled_tile();
    PileDef def;
    def.box_width = 2 * tile.box_width + 0.5;
    Pile pile(def);
    try {
        deposit_tiled(pile, tile, TilingDef{});
        FAIL() << "a box of the wrong width was accepted";
    } catch (const InvalidParameter& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("box_width"), std::string::npos) << what;
        EXPECT_NE(what.find("12.5"), std::string::npos) << what;
    }
}
