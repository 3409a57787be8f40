// Coloured triangles drawn with one glDrawArrays (OpenGL 1.1 client-side arrays,
// which Mesa's software renderer under Xvfb supports): disks, thick segments and
// convex polygons. Unlike an ImDrawList with Debian's 16-bit ImDrawIdx (whose
// OpenGL 2 back-end cannot offset vertices), it has no 65 536-vertex limit: the
// viewer aborted at N >= 650 grains ("Too many vertices in ImDrawList using
// 16-bit indices").
//
// Grains are round points: one vertex a disk (GL_POINTS with GL_POINT_SMOOTH, one
// glDrawArrays per point size), instead of 8-24 triangles, so 20 000 grains are
// 20 000 vertices, not 480 000. This is OpenGL 1.1's instancing: the disk's shape is
// the rasteriser's, its centre, diameter and colour the instance's. The points of
// one pass (begin_point_pass) are drawn before the triangles and after the
// points of the passes before it; a disk wider than the GL's largest smooth point
// is drawn as triangles instead (zoomed in far).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace arches::viewer {

struct Rgba {
    uint8_t r, g, b, a;
};

class TriangleBatch {
public:
    /// A filled disk of radius r [px] as `segments` triangles.
    void add_disk(float cx, float cy, float r, Rgba colour, int segments);
    /// A segment of width w [px] (a quad).
    void add_segment(float ax, float ay, float bx, float by, float w, Rgba colour);
    /// A filled convex polygon (a fan from the first point).
    void add_convex(const float* xy, int count, Rgba colour);
    /// Starts a pass of round points: drawn after the points of earlier passes (a
    /// pass of dark rims, then one of fills), in any order within the pass.
    void begin_point_pass();
    /// A filled disk of radius r [px] as one round point of the current pass.
    void add_round_point(float cx, float cy, float r, Rgba colour);
    /// Draws in framebuffer pixels (origin top left, y down) and keeps the
    /// triangles; clear() empties the batch.
    void draw(int framebuffer_width, int framebuffer_height) const;
    void clear();
    /// Triangle vertices, and round points (of all passes).
    size_t vertices() const { return xy_.size() / 2; }
    size_t points() const;

private:
    void vertex(float x, float y, Rgba c);
    // Points of one pass and one diameter [px].
    struct PointLayer {
        int pass;
        float diameter;
        std::vector<float> xy;
        std::vector<uint8_t> rgba;
    };
    void draw_points(int framebuffer_width, int framebuffer_height) const;
    std::vector<float> xy_;
    std::vector<uint8_t> rgba_;
    std::vector<PointLayer> layers_;  // by pass, then as met
    int pass_ = 0;
    size_t live_layers_ = 0;  // layers_[0, live_layers_) hold this frame's points (the rest keep their memory)
};

}  // namespace arches::viewer
