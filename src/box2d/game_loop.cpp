// The fixed-step accumulator of the game loop.
#include "arches/box2d/game_loop.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/errors.h"

namespace arches::box2d {
namespace {
// Rounding slack of one frame's frame_dt / dt [sub-steps]: far above the 1e-16
// relative error of the division, far below any real fraction of a step.
constexpr double kSlack = 1e-9;
}  // namespace

FrameClock::FrameClock(double time_step, int32_t max_substeps_per_frame)
    : time_step_(time_step), max_substeps_(max_substeps_per_frame) {
    require_positive("granular.time_step", time_step);
    if (max_substeps_per_frame < 1)
        throw InvalidParameter("granular.max_substeps_per_frame", std::to_string(max_substeps_per_frame), ">= 1");
}

FrameReport FrameClock::advance(double frame_dt) {
    require_non_negative("frame_dt", frame_dt);
    const double total = remainder_ + frame_dt / time_step_;  // [sub-steps]
    const double floor_total = std::floor(total + kSlack);
    const double whole = std::min(floor_total, 1e18);  // no int64 overflow on an absurd frame
    FrameReport r;
    remainder_ = total - floor_total;
    if (!(remainder_ > 0.0 && remainder_ < 1.0)) remainder_ = 0.0;  // within kSlack below a whole step
    if (whole > static_cast<double>(max_substeps_)) {
        r.capped = true;
        r.dropped_steps = static_cast<int64_t>(whole) - max_substeps_;
        dropped_total_ += r.dropped_steps;
        r.substeps = max_substeps_;
    } else {
        r.substeps = static_cast<int32_t>(whole);
    }
    r.alpha = remainder_;
    return r;
}

}  // namespace arches::box2d
