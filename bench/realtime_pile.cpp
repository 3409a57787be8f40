#include "realtime_pile.h"

#include <chrono>
#include <cmath>

namespace arches::bench {

double realtime_box_width(int32_t grain_count) { return 12.39 * grain_count / 512.0; }

RealtimePile::RealtimePile(int32_t n, const box2d::GranularDef& law)
    : pile_(std::make_unique<box2d::GranularPile>(&world_, law)) {
    box2d::BoxDef box;
    box.width = realtime_box_width(n);
    pile_->add_box(box);
    // Rows of `columns` touching grains, every other row shifted by half a grain so
    // that each grain rests on two below; a row spans columns + 0.5 <= L.
    const double d = law.grain_diameter, row_height = std::sqrt(3.0) / 2.0 * d;
    const int32_t columns = static_cast<int32_t>(std::floor(box.width / d - 0.5));
    for (int32_t k = 0; k < n; ++k) {
        const int32_t row = k / columns, col = k % columns;
        pile_->add_grain({(0.5 + col + (row % 2 ? 0.5 : 0.0)) * d, 0.5 * d + row * row_height});
    }
}

double RealtimePile::run_frames(int32_t frames, double frame_dt) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int32_t f = 0; f < frames; ++f) pile_->advance(frame_dt);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace arches::bench
