// Coloured triangles drawn with one glDrawArrays (OpenGL 1.1 client-side arrays,
// which Mesa's software renderer under Xvfb supports): disks, thick segments and
// convex polygons. Unlike an ImDrawList with Debian's 16-bit ImDrawIdx (whose
// OpenGL 2 back-end cannot offset vertices), it has no 65 536-vertex limit: the
// viewer aborted at N >= 650 grains ("Too many vertices in ImDrawList using
// 16-bit indices").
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
    /// Draws in framebuffer pixels (origin top left, y down) and keeps the
    /// triangles; clear() empties the batch.
    void draw(int framebuffer_width, int framebuffer_height) const;
    void clear();
    size_t vertices() const { return xy_.size() / 2; }

private:
    void vertex(float x, float y, Rgba c);
    std::vector<float> xy_;
    std::vector<uint8_t> rgba_;
};

}  // namespace arches::viewer
