#include "world_sentinel.h"

#include <box2d/box2d.h>

namespace arches::box2d::detail {

WorldStepSentinel::WorldStepSentinel(b2World* world) : world_(world) {
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    bd.allowSleep = false;
    body_ = world_->CreateBody(&bd);
}

WorldStepSentinel::~WorldStepSentinel() {
    if (!world_->IsLocked()) world_->DestroyBody(body_);
}

void WorldStepSentinel::before_step() { body_->SetLinearVelocity(b2Vec2(x_ > 0.0f ? -1.0f : 1.0f, 0.0f)); }

void WorldStepSentinel::after_step() { x_ = body_->GetPosition().x; }

bool WorldStepSentinel::moved() const { return body_->GetPosition().x != x_; }

}  // namespace arches::box2d::detail
