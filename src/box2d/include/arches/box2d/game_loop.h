// The game loop of an embedded pile: a fixed-step accumulator that turns the
// application's variable frame time into whole sub-steps of the pile's dt, with
// an interpolation factor for rendering and a cap on the sub-steps of one frame.
//
//   while (running) {
//       const FrameReport r = pile.advance(frame_seconds);  // 0..max sub-steps of dt
//       pile.fill_positions(xz.data(), r.alpha);            // prev + alpha (curr - prev)
//       draw(xz);
//   }
//
// Time is counted in sub-steps, not in accumulated seconds: each frame adds
// frame_dt / dt to a remainder r in [0, 1); the frame takes n = floor(r + frame_dt/dt
// + 1e-9) sub-steps and keeps the rest. The 1e-9 of a sub-step absorbs the rounding
// of frame_dt / dt (e.g. (1/60) / (1/240) = 3.9999999999999996), so frames that add
// up to a whole number K of sub-steps take exactly K sub-steps: 60 frames of 1/60
// at dt = 1/1200 are 1200 steps, pile.time() = 1200 dt, not 1199. In general, after
// frames of total T, step_count() = floor(T/dt + 1e-9) and (step_count() + alpha) dt
// = T to the rounding of the frame_dt/dt divisions (~1e-16 each), as long as the
// cap was never hit.
//
// Spiral of death: a frame that would need more than max_substeps_per_frame
// sub-steps (a slow frame, a debugger pause) takes only that many and drops the
// rest of its time (whole sub-steps; the fractional remainder is kept), so the
// simulation falls behind wall time instead of taking ever longer frames. The
// report says so (capped, dropped_steps) and dropped_steps_total() keeps count.
#pragma once

#include <cstdint>

namespace arches::box2d {

/// What one advance(frame_dt) did.
struct FrameReport {
    int32_t substeps = 0;       ///< sub-steps of dt taken in this frame [-]
    double alpha = 0.0;         ///< remainder in [0, 1): where the frame ends between the last two sub-steps [-]
    bool capped = false;        ///< max_substeps_per_frame was hit
    int64_t dropped_steps = 0;  ///< whole sub-steps of this frame's time dropped by the cap [-]
};

/// The accumulator alone (no Box2D): GranularPile::advance uses one.
class FrameClock {
public:
    /// dt [time] > 0, max_substeps_per_frame >= 1 [-]; throws InvalidParameter.
    FrameClock(double time_step, int32_t max_substeps_per_frame);
    /// Adds frame_dt [time] (finite, >= 0) and returns the report; the caller
    /// takes report.substeps steps of dt.
    FrameReport advance(double frame_dt);
    double alpha() const { return remainder_; }
    int64_t dropped_steps_total() const { return dropped_total_; }
    int32_t max_substeps_per_frame() const { return max_substeps_; }

private:
    double time_step_;
    int32_t max_substeps_;
    double remainder_ = 0.0;  // [sub-steps], in [0, 1)
    int64_t dropped_total_ = 0;
};

}  // namespace arches::box2d
