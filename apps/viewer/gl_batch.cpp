#include "gl_batch.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

namespace arches::viewer {

void TriangleBatch::vertex(float x, float y, Rgba c) {
    xy_.push_back(x);
    xy_.push_back(y);
    rgba_.insert(rgba_.end(), {c.r, c.g, c.b, c.a});
}

void TriangleBatch::add_disk(float cx, float cy, float r, Rgba c, int segments) {
    float px = cx + r, py = cy;
    for (int k = 1; k <= segments; ++k) {
        const double a = 2.0 * M_PI * k / segments;
        const float qx = cx + r * static_cast<float>(std::cos(a)), qy = cy + r * static_cast<float>(std::sin(a));
        vertex(cx, cy, c);
        vertex(px, py, c);
        vertex(qx, qy, c);
        px = qx;
        py = qy;
    }
}

void TriangleBatch::add_segment(float ax, float ay, float bx, float by, float w, Rgba c) {
    const float dx = bx - ax, dy = by - ay, len = std::sqrt(dx * dx + dy * dy);
    if (!(len > 0.0f)) return;
    const float nx = -dy / len * 0.5f * w, ny = dx / len * 0.5f * w;
    const float quad[4][2] = {{ax + nx, ay + ny}, {bx + nx, by + ny}, {bx - nx, by - ny}, {ax - nx, ay - ny}};
    add_convex(&quad[0][0], 4, c);
}

void TriangleBatch::add_convex(const float* xy, int count, Rgba c) {
    for (int k = 1; k + 1 < count; ++k) {
        vertex(xy[0], xy[1], c);
        vertex(xy[2 * k], xy[2 * k + 1], c);
        vertex(xy[2 * k + 2], xy[2 * k + 3], c);
    }
}

void TriangleBatch::begin_point_pass() { ++pass_; }

void TriangleBatch::add_round_point(float cx, float cy, float r, Rgba c) {
    // Diameters to a quarter pixel, so that a polydisperse pile makes a few layers
    // (one glDrawArrays each), not one a grain.
    const float diameter = std::round(8.0f * r) / 4.0f;
    PointLayer* layer = nullptr;
    for (size_t k = live_layers_; k-- > 0 && layers_[k].pass == pass_;)
        if (layers_[k].diameter == diameter) {
            layer = &layers_[k];
            break;
        }
    if (!layer) {
        if (live_layers_ == layers_.size()) layers_.emplace_back();
        layer = &layers_[live_layers_++];
        layer->pass = pass_;
        layer->diameter = diameter;
        layer->xy.clear();
        layer->rgba.clear();
    }
    layer->xy.insert(layer->xy.end(), {cx, cy});
    layer->rgba.insert(layer->rgba.end(), {c.r, c.g, c.b, c.a});
}

size_t TriangleBatch::points() const {
    size_t n = 0;
    for (size_t k = 0; k < live_layers_; ++k) n += layers_[k].xy.size() / 2;
    return n;
}

void TriangleBatch::draw_points(int /*w*/, int /*h*/) const {
    if (live_layers_ == 0) return;
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, range);
    glEnable(GL_POINT_SMOOTH);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    std::vector<float> txy;  // a layer too wide for a point, as triangles
    std::vector<uint8_t> trgba;
    for (size_t k = 0; k < live_layers_; ++k) {
        const PointLayer& l = layers_[k];
        if (l.xy.empty()) continue;
        if (l.diameter <= range[1]) {
            glPointSize(std::max(l.diameter, range[0]));
            glVertexPointer(2, GL_FLOAT, 0, l.xy.data());
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, l.rgba.data());
            glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(l.xy.size() / 2));
            continue;
        }
        TriangleBatch disks;
        const int segments = std::clamp(static_cast<int>(l.diameter), 8, 48);
        for (size_t p = 0; p < l.xy.size() / 2; ++p)
            disks.add_disk(l.xy[2 * p], l.xy[2 * p + 1], 0.5f * l.diameter,
                           {l.rgba[4 * p], l.rgba[4 * p + 1], l.rgba[4 * p + 2], l.rgba[4 * p + 3]}, segments);
        glVertexPointer(2, GL_FLOAT, 0, disks.xy_.data());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, disks.rgba_.data());
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(disks.xy_.size() / 2));
    }
    glDisable(GL_POINT_SMOOTH);
}

void TriangleBatch::draw(int w, int h) const {
    if (xy_.empty() && live_layers_ == 0) return;
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_TRANSFORM_BIT | GL_POINT_BIT | GL_HINT_BIT);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0.0, w, h, 0.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    draw_points(w, h);
    if (!xy_.empty()) {
        glVertexPointer(2, GL_FLOAT, 0, xy_.data());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba_.data());
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xy_.size() / 2));
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glPopAttrib();
}

void TriangleBatch::clear() {
    xy_.clear();
    rgba_.clear();
    live_layers_ = 0;
    pass_ = 0;
}

}  // namespace arches::viewer
