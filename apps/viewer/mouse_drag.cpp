#include "mouse_drag.h"

#include <cmath>

namespace arches::viewer {

namespace {
// The dynamic body under a point: fixtures whose AABB holds the point, tested exactly.
class BodyAtPoint : public b2QueryCallback {
public:
    explicit BodyAtPoint(b2Vec2 p) : point_(p) {}
    bool ReportFixture(b2Fixture* fixture) override {
        b2Body* body = fixture->GetBody();
        if (body->GetType() != b2_dynamicBody || !fixture->TestPoint(point_)) return true;
        const float d = b2DistanceSquared(body->GetWorldCenter(), point_);
        if (!found || d < best_) {
            found = body;
            best_ = d;
        }
        return true;  // keep looking: overlapping grains may both hold the point
    }
    b2Body* found = nullptr;

private:
    b2Vec2 point_;
    float best_ = 0.0f;
};
}  // namespace

MouseDrag::MouseDrag(b2World* world, DragDef def) : world_(world), def_(def) {
    const b2BodyDef static_body;  // b2_staticBody at the origin
    anchor_ = world_->CreateBody(&static_body);
}

bool MouseDrag::grab(b2Vec2 point) {
    release();
    BodyAtPoint query(point);
    const b2Vec2 eps(1e-3f, 1e-3f);
    world_->QueryAABB(&query, b2AABB{point - eps, point + eps});
    if (!query.found) return false;
    b2MouseJointDef md;
    md.bodyA = anchor_;
    md.bodyB = query.found;
    md.target = point;
    md.maxForce = def_.max_force_in_weights * query.found->GetMass() * world_->GetGravity().Length();
    b2LinearStiffness(md.stiffness, md.damping, def_.frequency, def_.damping_ratio, md.bodyA, md.bodyB);
    joint_ = static_cast<b2MouseJoint*>(world_->CreateJoint(&md));
    goal_ = point;
    query.found->SetAwake(true);
    return true;
}

void MouseDrag::follow(double elapsed) {
    if (!joint_) return;
    const b2Vec2 target = joint_->GetTarget(), gap = goal_ - target;
    const double reach = def_.max_target_speed * elapsed, distance = gap.Length();
    const float part = distance > reach ? static_cast<float>(reach / distance) : 1.0f;
    joint_->SetTarget(target + part * gap);  // also wakes the body
}

void MouseDrag::release() {
    if (!joint_) return;
    world_->DestroyJoint(joint_);
    joint_ = nullptr;
}

}  // namespace arches::viewer
