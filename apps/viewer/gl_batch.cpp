#include "gl_batch.h"

#include <GL/gl.h>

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

void TriangleBatch::draw(int w, int h) const {
    if (xy_.empty()) return;
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_TRANSFORM_BIT);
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
    glVertexPointer(2, GL_FLOAT, 0, xy_.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xy_.size() / 2));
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
}

}  // namespace arches::viewer
