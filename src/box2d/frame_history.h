// What the bulk render buffers interpolate from: every grain's position and angle
// one sub-step before the end of the last advance() (fill_positions writes
// prev + alpha (curr - prev)). One class for both embedding paths, GranularPile
// (grains as b2Bodies) and GrainField (grains in the field's arrays).
//
// Invariant: the history covers a prefix of the grains, 0 <= k <= grain count:
// those that existed at the last record(); a grain added since, or moved into
// the slot of a removed grain without a history of its own, is drawn at its
// current state (alpha ignored).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace arches::box2d::detail {

struct FramePose {
    double x, z;   ///< [length]
    double angle;  ///< [rad]
};
struct FramePosition {
    double x, z;  ///< [length]
};

class FrameHistory {
public:
    /// Records grains 0..n-1: pose(i) gives their FramePose.
    template <class Pose>
    void record(size_t n, Pose pose) {
        xz_.resize(2 * n);
        angle_.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const FramePose p = pose(i);
            xz_[2 * i] = static_cast<float>(p.x);
            xz_[2 * i + 1] = static_cast<float>(p.z);
            angle_[i] = static_cast<float>(p.angle);
        }
    }

    /// xz[2i], xz[2i+1] for grains 0..n-1, whose current position is the FramePosition position(i).
    template <class Position>
    void fill_positions(float* xz, size_t n, double alpha, Position position) const {
        for (size_t i = 0; i < n; ++i) {
            const FramePosition p = position(i);
            const bool old = i < angle_.size();
            xz[2 * i] = old ? lerp(xz_[2 * i], p.x, alpha) : static_cast<float>(p.x);
            xz[2 * i + 1] = old ? lerp(xz_[2 * i + 1], p.z, alpha) : static_cast<float>(p.z);
        }
    }

    /// angle[i] for grains 0..n-1, whose current angle is angle_of(i) [rad].
    template <class Angle>
    void fill_angles(float* angle, size_t n, double alpha, Angle angle_of) const {
        for (size_t i = 0; i < n; ++i) {
            const double a = angle_of(i);
            angle[i] = i < angle_.size() ? lerp(angle_[i], a, alpha) : static_cast<float>(a);
        }
    }

    /// Grain i of `count` was removed and the last grain moved into its slot.
    void remove_swap(size_t i, size_t count) {
        const size_t last = count - 1;
        if (last < angle_.size()) {  // the moved grain has a history: it moves with it
            xz_[2 * i] = xz_[2 * last];
            xz_[2 * i + 1] = xz_[2 * last + 1];
            angle_[i] = angle_[last];
        } else {
            truncate(i);  // the moved grain has none, nor may any grain after it
        }
        truncate(last);
    }

private:
    // The interpolation in double, rounded once.
    static float lerp(float prev, double curr, double alpha) {
        return static_cast<float>(prev + alpha * (curr - prev));
    }
    void truncate(size_t k) {
        k = std::min(k, angle_.size());
        xz_.resize(2 * k);
        angle_.resize(k);
    }

    std::vector<float> xz_, angle_;
};

}  // namespace arches::box2d::detail
