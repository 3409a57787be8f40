// The real-time benchmark's system (arches_realtime_bench): the embedding as a game
// uses it, a box2d::GranularPile in an application's b2World (the PreSolve path),
// stepped by advance(frame_dt) one display frame at a time.
//
// The pile: N grains in a box as deep as the paper's N = 512 pile and N/512 times
// as wide (L = 12.39 N / 512 d: for N = 20000, 484 d, i.e. 24 m wide and 2 m deep in
// 5 cm grains). The depth, hence the pressure and the soft preset's overlaps (at most
// ~0.04 d at the floor against its 0.25 d guard), stays that of the paper's pile;
// the paper's sqrt(N) widening would make N = 20000 ~230 d deep and put the soft
// preset at its blow-up guard. Grains start on a triangular lattice of touching
// grains resting on the floor (no settling run: at N = 20000 the PreSolve path
// takes minutes per time unit), which carries ~3 contacts per grain against ~2 in a
// settled random pile: the cost per step is, if anything, a little high.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <memory>

#include "arches/box2d/granular_pile.h"

namespace arches::bench {

/// L = 12.39 N / 512 [d]: the paper's depth for any N.
double realtime_box_width(int32_t grain_count);

class RealtimePile {
public:
    RealtimePile(int32_t grain_count, const box2d::GranularDef& law);
    /// `frames` calls of advance(frame_dt); returns their wall time [s].
    double run_frames(int32_t frames, double frame_dt);
    const box2d::GranularPile& pile() const { return *pile_; }

private:
    b2World world_{b2Vec2(0.0f, -1.0f)};
    std::unique_ptr<box2d::GranularPile> pile_;
};

}  // namespace arches::bench
