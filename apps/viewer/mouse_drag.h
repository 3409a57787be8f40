// Dragging a body of the world (a grain or a dropped box) with the mouse: a
// b2MouseJoint (Box2D 2.4.1) from a static anchor body to the picked point of the
// body, its target moved with the cursor. The joint is solved by Box2D's own
// velocity solver inside the pile's steps, so the drag works while the pile steps;
// the grain's granular contacts still follow the contact law. The joint's target
// does not jump to the cursor: it moves towards it at a bounded speed, so that a
// grain thrown into the pile does not hit it hard enough to blow the soft preset up.
#pragma once

#include <box2d/box2d.h>

namespace arches::viewer {

/// How the joint pulls, in the world's reduced units (d = m = g = 1).
struct DragDef {
    float frequency = 5.0f;      ///< of the soft joint [1/sqrt(d/g)]: slow against a contact (7-71)
    float damping_ratio = 0.7f;  ///< [-]
    /// Largest pull, in weights of the dragged body [-]: 50 m g presses a grain
    /// 5e-4 d into the paper's pile (k_n = 1e5) and 0.05 d into the soft one
    /// (k_n ~ 1e3), below either preset's blow-up guard.
    float max_force_in_weights = 50.0f;
    /// Speed of the target towards the cursor [sqrt(gd)]: a grain hitting the pile at
    /// 5 overlaps ~0.08 d under the soft preset (0.56 v / 31.6 per presets.h's
    /// estimate, against its 0.25 d guard) and ~0.01 d under the paper's law.
    /// Unbounded, the saturated joint overshot the cursor for several time units.
    double max_target_speed = 5.0;
};

class MouseDrag {
public:
    /// `world` is not owned and must outlive the drag; the drag adds a static body
    /// without fixtures to it (the joint's anchor), which the world frees.
    explicit MouseDrag(b2World* world, DragDef def = {});
    MouseDrag(const MouseDrag&) = delete;
    MouseDrag& operator=(const MouseDrag&) = delete;

    /// Grabs the dynamic body whose fixture contains `point` [d] (the one whose
    /// centre is nearest if several); returns false if there is none. Between steps.
    bool grab(b2Vec2 point);
    /// Sets where the grabbed point is to go [d] (the cursor).
    void drag_to(b2Vec2 goal) { goal_ = goal; }
    /// Moves the joint's target towards the goal by at most max_target_speed
    /// times `elapsed` [time]; call before the steps that take that long.
    void follow(double elapsed);
    /// Destroys the joint; the body keeps its velocity.
    void release();
    bool active() const { return joint_ != nullptr; }
    const b2Body* body() const { return joint_ ? joint_->GetBodyB() : nullptr; }

private:
    b2World* world_;
    b2Body* anchor_;
    DragDef def_;
    b2MouseJoint* joint_ = nullptr;
    b2Vec2 goal_{0.0f, 0.0f};
};

}  // namespace arches::viewer
