#include "view_transform.h"

#include <algorithm>

namespace arches::viewer {

namespace {
ImVec2 middle(ImVec2 lo, ImVec2 hi) { return ImVec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)); }

// The centre the view has now: the camera's, or the one `current` puts mid-screen.
WorldPoint current_centre(const Camera& camera, const WorldToScreen& current, ImVec2 lo, ImVec2 hi) {
    return camera.centred ? camera.centre : current.to_world(middle(lo, hi));
}
}  // namespace

WorldToScreen make_transform(ImVec2 lo, ImVec2 hi, const WorldRect& fit, const Camera& camera) {
    const double width = fit.x_max - fit.x_min, height = fit.z_max - fit.z_min;
    const double fitted = std::min((hi.x - lo.x) / width, (hi.y - lo.y) / height);  // [px / d]
    const double scale = fitted * camera.zoom;
    const WorldPoint c = camera.centred ? camera.centre
                                        : WorldPoint{0.5 * (fit.x_min + fit.x_max), 0.5 * (fit.z_min + fit.z_max)};
    const ImVec2 m = middle(lo, hi);
    return WorldToScreen(scale, m.x - scale * c.x, m.y + scale * c.z);
}

void zoom_about(Camera& camera, const WorldToScreen& current, ImVec2 lo, ImVec2 hi, ImVec2 cursor, double factor) {
    // Keep p = to_world(cursor) under the cursor: the centre moves towards p by
    // (1 - 1/factor) of their distance.
    const WorldPoint p = current.to_world(cursor), c = current_centre(camera, current, lo, hi);
    const double keep = 1.0 / factor;
    camera.centre = {p.x + (c.x - p.x) * keep, p.z + (c.z - p.z) * keep};
    camera.centred = true;
    camera.zoom *= factor;
}

void pan(Camera& camera, const WorldToScreen& current, ImVec2 lo, ImVec2 hi, ImVec2 delta) {
    const WorldPoint c = current_centre(camera, current, lo, hi);
    const double s = current.pixels_per_length();
    camera.centre = {c.x - delta.x / s, c.z + delta.y / s};
    camera.centred = true;
}

}  // namespace arches::viewer
