#include "contact_geometry.h"

#include <algorithm>
#include <cmath>

#include "arches/contact_kinematics.h"

namespace arches::box2d::detail {

namespace {

struct Point {
    double x, z;
};
Point position(const b2Body& b) { return {b.GetPosition().x, b.GetPosition().y}; }
Point velocity(const b2Body& b) { return {b.GetLinearVelocity().x, b.GetLinearVelocity().y}; }

// The normal, the overlap and the contact point (in the middle of the overlap, as
// the double engine reports it) of grain i centred at ci.
void set_geometry(ContactGeometry& g, const ContactFrame& n, double overlap, Point ci, double radius) {
    g.nx = n.nx;
    g.nz = n.nz;
    g.overlap = overlap;
    const ContactPoint p = contact_point(ci.x, ci.z, radius, overlap, n.nx, n.nz);
    g.px = p.x;
    g.pz = p.z;
}
// v_n and v_t from the relative velocity (dvx, dvz) and the rolling term.
void set_velocities(ContactGeometry& g, const ContactFrame& n, double dvx, double dvz, double rolling) {
    const ContactKinematics k = contact_kinematics(n, g.overlap, dvx, dvz, rolling);
    g.vn = k.normal_velocity;
    g.vt = k.tangential_velocity;
}

}  // namespace

ContactGeometry grain_grain(const b2Body& i, const b2Body& j, double radius_i, double radius_j) {
    ContactGeometry g;
    const Point pi = position(i), pj = position(j);
    const double dx = pj.x - pi.x, dz = pj.z - pi.z;
    const double r = std::sqrt(dx * dx + dz * dz);
    if (!(r > 0.0)) {
        g.degenerate = true;
        return g;
    }
    const ContactFrame n = frame_along<Normalise::ByDivision>(dx, dz, r);
    const bool one_size = radius_i == radius_j;
    set_geometry(g, n, pair_overlap(one_size ? 2.0 * radius_i : radius_i + radius_j, r), pi, radius_i);
    const Point vi = velocity(i), vj = velocity(j);
    const double wi = i.GetAngularVelocity(), wj = j.GetAngularVelocity();
    set_velocities(g, n, vi.x - vj.x, vi.z - vj.z, one_size ? radius_i * (wi + wj) : radius_i * wi + radius_j * wj);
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
    const ContactFrame n = frame_along<Normalise::ByDivision>(dx, dz, dist);
    set_geometry(g, n, pair_overlap(radius + w.skin, dist), p, radius);
    // Velocity of the wall's material point at the contact: v_b + w_b x (c - c_b).
    const b2Vec2 vb = w.body->GetLinearVelocity();
    const double wb = w.body->GetAngularVelocity();
    const b2Vec2 cb = w.body->GetWorldCenter();
    const double vwx = vb.x - wb * (g.pz - cb.y), vwz = vb.y + wb * (g.px - cb.x);
    const Point vi = velocity(i);
    set_velocities(g, n, vi.x - vwx, vi.z - vwz, radius * static_cast<double>(i.GetAngularVelocity()));
    return g;
}

}  // namespace arches::box2d::detail
