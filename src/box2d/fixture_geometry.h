// The geometry of a grain against one child of an application's fixture (circle,
// polygon, edge; a chain through its child edges), in double, for the fast path
// (arches/box2d/grain_field.h).
//
// The fixture's surface is Box2D's: the core shape grown by b2Shape::m_radius (the
// skin). n points from the grain's centre towards the surface, the overlap is
// R + skin - distance to the core (> 0 while touching), and the contact point is
// in the middle of the overlap on the line through the grain's centre along n
// (arches/contact_kinematics.h: contact_point). One-sided edges follow
// b2CollideEdgeAndCircle of Box2D 2.4.1: a grain on the left of v1 -> v2 does not
// touch, and a vertex region is left to the neighbouring edge when the ghost
// vertex says the grain lies in that edge's face region. One rule more than
// Box2D's: a chain child whose first vertex is shared with a real previous child
// never takes that vertex (the previous child's second vertex is the same point),
// so a grain resting on a convex chain vertex has one contact, not two (Box2D
// gives it a manifold from each edge).
#pragma once

#include <box2d/box2d.h>

#include <cstdint>

namespace arches::box2d::detail {

/// One child of a fixture in its body's frame [length].
struct ShapeChild {
    enum class Kind : uint8_t { Circle, Polygon, Edge };
    Kind kind = Kind::Circle;
    double skin = 0.0;  ///< b2Shape::m_radius (a circle's radius) [length]
    int32_t count = 0;  ///< polygon vertices
    double vx[b2_maxPolygonVertices] = {}, vz[b2_maxPolygonVertices] = {};  ///< polygon vertices; circle centre in [0]
    double nx[b2_maxPolygonVertices] = {}, nz[b2_maxPolygonVertices] = {};  ///< polygon face normals
    double ax = 0, az = 0, bx = 0, bz = 0;      ///< edge vertices
    double a0x = 0, a0z = 0, b3x = 0, b3z = 0;  ///< ghost vertices of a one-sided edge
    bool one_sided = false;
    bool shared_start = false;  ///< a chain child after a real child: its vertex a belongs to that one
};

/// The shape's child `child` (0 but for chains).
ShapeChild shape_child(const b2Shape& shape, int32_t child);

/// A body's frame at one instant: centre of mass c, rotation (cos, sin), local
/// centre of mass lc, velocity of c and angular velocity [length, -, velocity, 1/time].
struct BodyPose {
    double cx = 0, cz = 0, cos = 1, sin = 0, lcx = 0, lcz = 0;
    double vx = 0, vz = 0, w = 0;
    /// A local point in world coordinates.
    void to_world(double lx, double lz, double& x, double& z) const {
        const double rx = lx - lcx, rz = lz - lcz;
        x = cx + cos * rx - sin * rz;
        z = cz + sin * rx + cos * rz;
    }
    /// A world point in local coordinates.
    void to_local(double x, double z, double& lx, double& lz) const {
        const double rx = x - cx, rz = z - cz;
        lx = lcx + cos * rx + sin * rz;
        lz = lcz - sin * rx + cos * rz;
    }
};

struct FixtureTouch {
    double nx = 0, nz = 0;  ///< unit normal from the grain towards the fixture (world) [-]
    double overlap = 0;     ///< [length], > 0
};

/// Whether a grain centred at (x, z) of radius R [length] touches the child at
/// `pose`; if so, its normal and overlap. A centre on the core surface (no normal) does not touch.
bool touch(const ShapeChild& shape, const BodyPose& pose, double x, double z, double R, FixtureTouch& out);

/// The child's bounding box at `pose`, skin included [length].
void bounds(const ShapeChild& shape, const BodyPose& pose, double& lo_x, double& lo_z, double& hi_x, double& hi_z);

}  // namespace arches::box2d::detail
