#include "fixture_geometry.h"

#include <algorithm>
#include <cmath>

namespace arches::box2d::detail {

ShapeChild shape_child(const b2Shape& shape, int32_t child) {
    ShapeChild s;
    s.skin = shape.m_radius;
    switch (shape.GetType()) {
        case b2Shape::e_circle: {
            const auto& c = static_cast<const b2CircleShape&>(shape);
            s.kind = ShapeChild::Kind::Circle;
            s.vx[0] = c.m_p.x;
            s.vz[0] = c.m_p.y;
            break;
        }
        case b2Shape::e_polygon: {
            const auto& p = static_cast<const b2PolygonShape&>(shape);
            s.kind = ShapeChild::Kind::Polygon;
            s.count = p.m_count;
            for (int32_t k = 0; k < p.m_count; ++k) {
                s.vx[k] = p.m_vertices[k].x;
                s.vz[k] = p.m_vertices[k].y;
                // The float normals, renormalised in double.
                const double nx = p.m_normals[k].x, nz = p.m_normals[k].y, l = std::sqrt(nx * nx + nz * nz);
                s.nx[k] = nx / l;
                s.nz[k] = nz / l;
            }
            break;
        }
        case b2Shape::e_edge:
        case b2Shape::e_chain: {
            b2EdgeShape edge;
            if (shape.GetType() == b2Shape::e_chain) {
                const auto& chain = static_cast<const b2ChainShape&>(shape);
                chain.GetChildEdge(&edge, child);
                // A loop repeats its first vertex last: its child 0 follows the last child.
                const bool loop = chain.m_count > 2 && chain.m_vertices[0] == chain.m_vertices[chain.m_count - 1];
                s.shared_start = child > 0 || loop;
            } else {
                edge = static_cast<const b2EdgeShape&>(shape);
            }
            s.kind = ShapeChild::Kind::Edge;
            s.skin = edge.m_radius;
            s.ax = edge.m_vertex1.x;
            s.az = edge.m_vertex1.y;
            s.bx = edge.m_vertex2.x;
            s.bz = edge.m_vertex2.y;
            s.a0x = edge.m_vertex0.x;
            s.a0z = edge.m_vertex0.y;
            s.b3x = edge.m_vertex3.x;
            s.b3z = edge.m_vertex3.y;
            s.one_sided = edge.m_oneSided;
            break;
        }
        default:
            break;
    }
    return s;
}

namespace {

// From the grain's local centre (qx, qz) to the closest core point (px, pz), both
// local: the world normal and the overlap, or false (out of reach, or no normal).
bool from_closest(const BodyPose& pose, double qx, double qz, double px, double pz, double reach,
                  FixtureTouch& out) {
    const double dx = px - qx, dz = pz - qz, d2 = dx * dx + dz * dz;
    if (!(d2 < reach * reach) || !(d2 > 0.0)) return false;
    const double d = std::sqrt(d2), lx = dx / d, lz = dz / d;
    out.nx = pose.cos * lx - pose.sin * lz;
    out.nz = pose.sin * lx + pose.cos * lz;
    out.overlap = reach - d;
    return true;
}

bool touch_edge(const ShapeChild& s, const BodyPose& pose, double qx, double qz, double reach, FixtureTouch& out) {
    const double ex = s.bx - s.ax, ez = s.bz - s.az;
    // b2CollideEdgeAndCircle: the right of a -> b is the solid side of a one-sided edge.
    if (s.one_sided && ez * (qx - s.ax) - ex * (qz - s.az) < 0.0) return false;
    const double u = ex * (s.bx - qx) + ez * (s.bz - qz);  // > 0: before b
    const double v = ex * (qx - s.ax) + ez * (qz - s.az);  // > 0: after a
    if (v <= 0.0) {
        // Region A: the previous edge's, if there is one (its vertex b), or if the
        // grain lies in the ghost edge's face region (Box2D's rule).
        if (s.shared_start) return false;
        if (s.one_sided && (s.ax - s.a0x) * (s.ax - qx) + (s.az - s.a0z) * (s.az - qz) > 0.0) return false;
        return from_closest(pose, qx, qz, s.ax, s.az, reach, out);
    }
    if (u <= 0.0) {
        if (s.one_sided && (s.b3x - s.bx) * (qx - s.bx) + (s.b3z - s.bz) * (qz - s.bz) > 0.0) return false;
        return from_closest(pose, qx, qz, s.bx, s.bz, reach, out);
    }
    const double t = v / (ex * ex + ez * ez);
    return from_closest(pose, qx, qz, s.ax + t * ex, s.az + t * ez, reach, out);
}

bool touch_polygon(const ShapeChild& s, const BodyPose& pose, double qx, double qz, double reach, FixtureTouch& out) {
    // The face of largest separation (b2CollidePolygonAndCircle).
    int32_t face = 0;
    double sep = -INFINITY;
    for (int32_t k = 0; k < s.count; ++k) {
        const double sk = s.nx[k] * (qx - s.vx[k]) + s.nz[k] * (qz - s.vz[k]);
        if (sk > sep) {
            sep = sk;
            face = k;
        }
    }
    if (!(sep < reach)) return false;
    if (sep <= 0.0) {
        // The centre inside the core: out through that face.
        out.nx = -(pose.cos * s.nx[face] - pose.sin * s.nz[face]);
        out.nz = -(pose.sin * s.nx[face] + pose.cos * s.nz[face]);
        out.overlap = reach - sep;
        return true;
    }
    const int32_t next = face + 1 < s.count ? face + 1 : 0;
    const double ax = s.vx[face], az = s.vz[face], bx = s.vx[next], bz = s.vz[next];
    if ((qx - ax) * (bx - ax) + (qz - az) * (bz - az) <= 0.0) return from_closest(pose, qx, qz, ax, az, reach, out);
    if ((qx - bx) * (ax - bx) + (qz - bz) * (az - bz) <= 0.0) return from_closest(pose, qx, qz, bx, bz, reach, out);
    // The face itself: along its normal (sep > 0).
    out.nx = -(pose.cos * s.nx[face] - pose.sin * s.nz[face]);
    out.nz = -(pose.sin * s.nx[face] + pose.cos * s.nz[face]);
    out.overlap = reach - sep;
    return true;
}

}  // namespace

bool touch(const ShapeChild& s, const BodyPose& pose, double x, double z, double R, FixtureTouch& out) {
    double qx, qz;
    pose.to_local(x, z, qx, qz);
    const double reach = R + s.skin;
    switch (s.kind) {
        case ShapeChild::Kind::Circle:
            return from_closest(pose, qx, qz, s.vx[0], s.vz[0], reach, out);
        case ShapeChild::Kind::Polygon:
            return touch_polygon(s, pose, qx, qz, reach, out);
        case ShapeChild::Kind::Edge:
            return touch_edge(s, pose, qx, qz, reach, out);
    }
    return false;
}

void bounds(const ShapeChild& s, const BodyPose& pose, double& lo_x, double& lo_z, double& hi_x, double& hi_z) {
    lo_x = lo_z = INFINITY;
    hi_x = hi_z = -INFINITY;
    auto add = [&](double lx, double lz) {
        double x, z;
        pose.to_world(lx, lz, x, z);
        lo_x = std::min(lo_x, x);
        lo_z = std::min(lo_z, z);
        hi_x = std::max(hi_x, x);
        hi_z = std::max(hi_z, z);
    };
    switch (s.kind) {
        case ShapeChild::Kind::Circle:
            add(s.vx[0], s.vz[0]);
            break;
        case ShapeChild::Kind::Polygon:
            for (int32_t k = 0; k < s.count; ++k) add(s.vx[k], s.vz[k]);
            break;
        case ShapeChild::Kind::Edge:
            add(s.ax, s.az);
            add(s.bx, s.bz);
            break;
    }
    lo_x -= s.skin;
    lo_z -= s.skin;
    hi_x += s.skin;
    hi_z += s.skin;
}

}  // namespace arches::box2d::detail
