// Pouring and draining grains in an embedded pile: an emitter that adds grains
// in a rectangle at a rate, deterministic given its seed, and the removal of the
// grains in a rectangle (a sink).
//
//   arches::box2d::Emitter tap(EmitterDef{...});
//   every frame:  pile.advance(dt_frame); tap.update(pile, dt_frame);
//                 arches::box2d::remove_grains_in(pile, {0, 12.39, -10, -2});  // fell off
#pragma once

#include <cstdint>

#include "arches/size_distribution.h"

namespace arches::box2d {

class GranularPile;
class GrainField;

/// An axis-aligned rectangle [length].
struct Region {
    double x_min = 0.0, x_max = 0.0;  ///< [length]
    double z_min = 0.0, z_max = 0.0;  ///< [length]
};

struct EmitterDef {
    Region region{1.0, 11.39, 20.0, 24.0};  ///< where grain centres are drawn [length]; default: above the paper's box
    double rate = 50.0;                     ///< grains per unit time [1/time]
    double vx = 0.0, vz = 0.0;              ///< initial velocity of every grain [velocity]
    int32_t attempts = 8;                   ///< placements tried per grain before it is skipped [-]
    int64_t max_grains = -1;                ///< grains to emit in all, then stop; -1: no limit [-]
    uint64_t seed = 1;                      ///< of the placements (and the sizes) [-]
    /// The emitted grains' sizes: monodisperse (the default) gives every grain the
    /// pile's diameter and mass, and draws nothing, so the placements are those of
    /// an emitter without sizes. Otherwise each grain's diameter is the pile's
    /// times relative_diameter(sizes, u) (arches/size_distribution.h: mean d over
    /// many grains), u the grain's first draw of the seed's stream, and its mass
    /// follows `mass` (Area: m (d_i / d)^2).
    SizeDistributionDef sizes{};
    MassRule mass = MassRule::Area;
};

/// Throws InvalidParameter naming the first bad field.
void validate(const EmitterDef& def);

/// Adds floor(rate * elapsed time + 1e-9) grains in total (the fraction carried
/// from call to call; the 1e-9 absorbs the rounding of rate * frame time), each at a uniform point of the region (shrunk by a grain radius)
/// where it overlaps no grain and no other fixture's bounding box; a grain that
/// finds no free place in `attempts` draws is skipped (counted). The draws come
/// from a SplitMix64 stream of the seed, so the same pile, seed and calls give the
/// same grains on every platform.
class Emitter {
public:
    explicit Emitter(const EmitterDef& def);
    /// Emits the grains due after `elapsed` [time] more; returns how many were added.
    /// Call between steps (e.g. after advance).
    int32_t update(GranularPile& pile, double elapsed);
    /// The same for the fast path's grains (placements away from the field's grains
    /// and from every fixture's bounding box).
    int32_t update(GrainField& field, double elapsed);
    int64_t emitted() const { return emitted_; }
    int64_t skipped() const { return skipped_; }
    const EmitterDef& def() const { return def_; }

private:
    template <class Grains>
    int32_t emit(Grains& grains, double elapsed);
    double uniform();  // [0, 1)
    EmitterDef def_;
    uint64_t state_;
    double due_ = 0.0;  // fraction of a grain carried over [-]
    int64_t emitted_ = 0, skipped_ = 0;
};

/// Removes every grain whose centre lies in `region` (indices change as for
/// GranularPile::remove_grain); returns how many. Call between steps.
int32_t remove_grains_in(GranularPile& pile, const Region& region);
int32_t remove_grains_in(GrainField& field, const Region& region);

}  // namespace arches::box2d
