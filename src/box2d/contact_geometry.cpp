#include "contact_geometry.h"

#include <algorithm>
#include <cmath>

namespace arches::box2d::detail {

namespace {

struct Point {
    double x, z;
};
Point position(const b2Body& b) { return {b.GetPosition().x, b.GetPosition().y}; }
Point velocity(const b2Body& b) { return {b.GetLinearVelocity().x, b.GetLinearVelocity().y}; }

// Contact point in the middle of the overlap, as the double engine reports it.
void finish(ContactGeometry& g, Point ci, double radius) {
    g.px = ci.x + (radius - 0.5 * g.overlap) * g.nx;
    g.pz = ci.z + (radius - 0.5 * g.overlap) * g.nz;
}

}  // namespace

ContactGeometry grain_grain(const b2Body& i, const b2Body& j, double radius) {
    ContactGeometry g;
    const Point pi = position(i), pj = position(j);
    const double dx = pj.x - pi.x, dz = pj.z - pi.z;
    const double r = std::sqrt(dx * dx + dz * dz);
    if (!(r > 0.0)) {
        g.degenerate = true;
        return g;
    }
    g.nx = dx / r;
    g.nz = dz / r;
    g.overlap = 2.0 * radius - r;
    const Point vi = velocity(i), vj = velocity(j);
    const double dvx = vi.x - vj.x, dvz = vi.z - vj.z;
    g.vn = -(dvx * g.nx + dvz * g.nz);
    g.vt = -dvx * g.nz + dvz * g.nx + radius * (static_cast<double>(i.GetAngularVelocity()) + j.GetAngularVelocity());
    finish(g, pi, radius);
    return g;
}

ContactGeometry grain_wall(const b2Body& i, const EdgeWall& w, double radius) {
    ContactGeometry g;
    // The edge in world coordinates (the body's float transform, applied in double).
    const b2Transform& xf = w.body->GetTransform();
    const double c = xf.q.c, s = xf.q.s, ox = xf.p.x, oz = xf.p.y;
    const double ax = ox + c * w.ax - s * w.az, az = oz + s * w.ax + c * w.az;
    const double bx = ox + c * w.bx - s * w.bz, bz = oz + s * w.bx + c * w.bz;
    const Point p = position(i);
    const double ex = bx - ax, ez = bz - az, len2 = ex * ex + ez * ez;
    const double u = len2 > 0.0 ? std::clamp(((p.x - ax) * ex + (p.z - az) * ez) / len2, 0.0, 1.0) : 0.0;
    const double qx = ax + u * ex, qz = az + u * ez;  // closest point of the segment
    const double dx = qx - p.x, dz = qz - p.z;
    const double dist = std::sqrt(dx * dx + dz * dz);
    if (!(dist > 0.0)) {
        g.degenerate = true;
        return g;
    }
    g.nx = dx / dist;
    g.nz = dz / dist;
    g.overlap = radius + w.skin - dist;
    finish(g, p, radius);
    // Velocity of the wall's material point at the contact: v_b + w_b x (c - c_b).
    const b2Vec2 vb = w.body->GetLinearVelocity();
    const double wb = w.body->GetAngularVelocity();
    const b2Vec2 cb = w.body->GetWorldCenter();
    const double vwx = vb.x - wb * (g.pz - cb.y), vwz = vb.y + wb * (g.px - cb.x);
    const Point vi = velocity(i);
    const double dvx = vi.x - vwx, dvz = vi.z - vwz;
    g.vn = -(dvx * g.nx + dvz * g.nz);
    g.vt = -dvx * g.nz + dvz * g.nx + radius * static_cast<double>(i.GetAngularVelocity());
    return g;
}

}  // namespace arches::box2d::detail
