// deposit_tiled(): a large dense start from copies of a settled pile.
#include <algorithm>
#include <cmath>
#include <string>

#include "arches/errors.h"
#include "arches/scene.h"

namespace arches {

void deposit_tiled(Pile& pile, const Configuration& tile, const TilingDef& def) {
    if (def.columns < 1) throw InvalidParameter("tiling.columns", std::to_string(def.columns), ">= 1");
    if (def.rows < 1) throw InvalidParameter("tiling.rows", std::to_string(def.rows), ">= 1");
    if (!(std::isfinite(def.row_gap) && def.row_gap >= 0.0))
        throw InvalidParameter("tiling.row_gap", format_value(def.row_gap), "a finite gap >= 0 [d]");
    if (pile.grain_count() != 0)
        throw InvalidParameter("pile", std::to_string(pile.grain_count()) + " grains", "an empty pile to deposit into");
    if (tile.grains.empty()) throw InvalidParameter("tile", "0 grains", "a pile with grains to copy");
    const PileDef& pd = pile.def();
    if (tile.grain_diameter != pd.grain_diameter)
        throw InvalidParameter("tile grain_diameter", format_value(tile.grain_diameter),
                               "the pile's grain diameter " + format_value(pd.grain_diameter));
    const double L0 = tile.box_width, L = pd.box_width;
    const double expected_width = def.columns * L0;
    if (std::fabs(L - expected_width) > 1e-9 * expected_width)
        throw InvalidParameter("box_width", format_value(L),
                               format_value(expected_width) + " = tiling.columns x the tile's box width " +
                                   format_value(L0));
    const double R = 0.5 * pd.grain_diameter;
    // A settled grain sits inside a wall or the floor by its contact's overlap (up
    // to ~1e-3 d at the bottom of an N = 512 pile); add_grain wants it inside the
    // box, so it is moved onto the wall. More than the engine's blow-up bound is an error.
    const double max_wall_overlap = pd.max_overlap;  // [d]
    double top = 0.0;
    for (size_t k = 0; k < tile.grains.size(); ++k) {
        const GrainState& g = tile.grains[k];
        const double z = g.z - tile.box_z;
        if (g.x < R - max_wall_overlap || g.x > L0 - R + max_wall_overlap || z < R - max_wall_overlap)
            throw InvalidParameter("tile grain " + std::to_string(k), "(" + format_value(g.x) + ", " + format_value(z) + ")",
                                   "inside the tile's box, within max_overlap = " + format_value(max_wall_overlap) + " d of its walls and floor");
        top = std::max(top, z + R);
    }
    const double row_height = top + def.row_gap;
    for (int32_t r = 0; r < def.rows; ++r)
        for (int32_t c = 0; c < def.columns; ++c)
            for (const GrainState& g : tile.grains) {
                GrainInit init;
                init.x = c * L0 + std::clamp(g.x, R, L0 - R);
                init.z = r * row_height + std::max(g.z - tile.box_z, R);
                init.theta = g.theta;
                pile.add_grain(init);
            }
}

}  // namespace arches
