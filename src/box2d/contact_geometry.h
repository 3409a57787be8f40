// Geometry and kinematics of one law-driven contact, from the bodies' float32
// state widened to double, in the conventions of arches/configuration.h:
// n from the grain i towards j (or towards the wall), t = (-n_z, n_x),
// v_n > 0 when separating, v_t = (v_i - v_j).t + R_i w_i + R_j w_j, where for a
// wall v_j is the velocity of the wall's material point at the contact.
#pragma once

#include <box2d/box2d.h>

namespace arches::box2d::detail {

/// An edge wall: a segment in its body's frame and the shape's skin radius,
/// which is part of the wall surface (Box2D collides against the rounded edge).
struct EdgeWall {
    b2Body* body = nullptr;
    double ax = 0.0, az = 0.0, bx = 0.0, bz = 0.0;  // local end points [d]
    double skin = 0.0;                               // b2EdgeShape::m_radius [d]
};

struct ContactGeometry {
    double nx = 0.0, nz = 0.0;  // unit normal from i towards j / the wall
    double overlap = 0.0;       // [d], <= 0 when Box2D's float test and ours disagree
    double px = 0.0, pz = 0.0;  // contact point, middle of the overlap [d]
    double vn = 0.0, vt = 0.0;  // [sqrt(gd)]
    bool degenerate = false;    // centres coincide: no normal
};

/// Grains i and j of radii radius_i and radius_j [d]. Equal radii R take the
/// one-size arithmetic (2R - r, R (w_i + w_j)), so a monosized pile keeps its bits.
ContactGeometry grain_grain(const b2Body& i, const b2Body& j, double radius_i, double radius_j);
ContactGeometry grain_wall(const b2Body& i, const EdgeWall& wall, double radius);

}  // namespace arches::box2d::detail
