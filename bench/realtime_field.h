// The real-time benchmark's fast-path system (arches_realtime_bench --paths field):
// a box2d::GrainField beside an application's b2World holding a static chain
// container and 10 rigid bodies, stepped by advance(frame_dt) one display frame at
// a time, in reduced units or in a world of metres.
//
// The pile is RealtimePile's: N grains on a triangular lattice of touching grains
// on the floor, in a container as deep as the paper's N = 512 pile and
// L = 12.39 N / 512 d wide (realtime_box_width). The container is one b2ChainShape
// (its two walls and the floor: three one-sided child edges, the inside on their
// right, no skin). The 10 bodies, spread along the width above the pile: 6 dynamic boxes,
// 2 dynamic disks, a dynamic plank (all of the grains' areal density, so a box
// weighs ~10 grains) and a kinematic paddle turning at 0.5 rad per time unit that
// dips into the top layers. Sizes shrink with L so that narrow piles hold them.
// In metres every length is times d, masses times m, gravity (0, -g), and the law
// is to_si(law, units).
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <memory>

#include "arches/box2d/grain_field.h"
#include "arches/box2d/presets.h"

namespace arches::bench {

class RealtimeField {
public:
    /// `law` in reduced units; `metres`: the world in metres with `units`' grains.
    RealtimeField(int32_t grain_count, const box2d::GranularDef& law, bool metres,
                  const box2d::WorldUnits& units = {}, double fat_margin = box2d::GrainFieldDef{}.fat_margin,
                  int32_t substeps_per_body_step = 1,
                  double motion_lead_steps = box2d::GrainFieldDef{}.motion_lead_steps,
                  const box2d::GrainSleepDef& sleep = {});
    /// `frames` calls of advance(frame_dt) [world time]; returns their wall time [s].
    double run_frames(int32_t frames, double frame_dt);
    const box2d::GrainField& field() const { return *field_; }
    /// The world's time unit sqrt(d/g) [world time]: 1 in reduced units.
    double time_unit() const { return time_unit_; }
    int32_t body_count() const { return bodies_; }

private:
    b2World world_{b2Vec2(0.0f, -1.0f)};
    std::unique_ptr<box2d::GrainField> field_;
    double time_unit_ = 1.0;
    int32_t bodies_ = 0;
};

}  // namespace arches::bench
