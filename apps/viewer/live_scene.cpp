#include "live_scene.h"

namespace arches::viewer {

b2Body* drop_demo_box(b2World& world, double x, double top) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(x), static_cast<float>(top + 3.0));
    bd.angle = 0.2f;
    b2Body* body = world.CreateBody(&bd);
    b2PolygonShape shape;
    shape.SetAsBox(1.0f, 0.6f);  // 2 d x 1.2 d
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 2.0f;  // 2.4 d^2 of it: 4.8 m
    fd.friction = 0.5f;
    body->CreateFixture(&fd);
    return body;
}

}  // namespace arches::viewer
