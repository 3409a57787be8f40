// The one world-to-screen transform of the viewer: the pile fitted into its screen
// rectangle (open top above the highest grain), then the user's zoom and pan.
// World: x to the right, z up [d]; screen: pixels, origin top left, y down.
#pragma once

#include <imgui.h>

namespace arches::viewer {

/// A world point [d].
struct WorldPoint {
    double x = 0.0, z = 0.0;
};

/// What the automatic fit must show [d].
struct WorldRect {
    double x_min = 0.0, x_max = 1.0, z_min = 0.0, z_max = 1.0;
};

/// The user's view on top of the fit: zoom (1 = fitted) and, once the user panned or
/// zoomed, the world point at the centre of the screen rectangle. Without a centre
/// the view follows the fit (the pile's height changes during a tap).
struct Camera {
    double zoom = 1.0;      ///< [-], > 0
    bool centred = false;   ///< false: the fit's own centre
    WorldPoint centre;      ///< [d], when centred
    void reset() { *this = Camera{}; }
};

/// screen = origin + scale (x, -z).
class WorldToScreen {
public:
    WorldToScreen(double scale, double origin_x, double origin_y) : scale_(scale), ox_(origin_x), oy_(origin_y) {}
    ImVec2 to_screen(double x, double z) const {
        return ImVec2(static_cast<float>(ox_ + scale_ * x), static_cast<float>(oy_ - scale_ * z));
    }
    WorldPoint to_world(ImVec2 p) const { return {(p.x - ox_) / scale_, (oy_ - p.y) / scale_}; }
    double pixels_per_length() const { return scale_; }  ///< [px / d]

private:
    double scale_, ox_, oy_;
};

/// The transform that shows `fit` in the screen rectangle [lo, hi] (aspect kept,
/// centred), magnified by camera.zoom about camera.centre (or the fit's centre).
WorldToScreen make_transform(ImVec2 lo, ImVec2 hi, const WorldRect& fit, const Camera& camera);

/// Multiplies the zoom by `factor` keeping the world point under `cursor` fixed.
void zoom_about(Camera& camera, const WorldToScreen& current, ImVec2 lo, ImVec2 hi, ImVec2 cursor, double factor);

/// Moves the view by a drag of `delta` pixels (the world follows the mouse).
void pan(Camera& camera, const WorldToScreen& current, ImVec2 lo, ImVec2 hi, ImVec2 delta);

}  // namespace arches::viewer
