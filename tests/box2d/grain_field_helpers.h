// Helpers of the fast path's tests (test_grain_field.cpp, test_game_preset.cpp): a
// field definition from a law, the steps of a collision's birth and death, and
// stepping through one collision.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>

#include <box2d/box2d.h>

#include "arches/box2d/grain_field.h"
#include "arches/chronology.h"

namespace arches::box2d::test {

inline GrainFieldDef field_def(const GranularDef& law) {
    GrainFieldDef d;
    d.granular = law;
    return d;
}

// A static box of half sizes (hx, hz) centred at (cx, cz), turned by angle [rad].
inline b2Body* static_box(b2World& world, double cx, double cz, double hx, double hz, double angle = 0.0) {
    b2BodyDef bd;
    bd.position.Set(static_cast<float>(cx), static_cast<float>(cz));
    bd.angle = static_cast<float>(angle);
    b2Body* b = world.CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(hx), static_cast<float>(hz));
    b->CreateFixture(&box, 0.0f);
    return b;
}

// A static U of one chain (floor and walls, three one-sided edges, the inside on
// their right), w wide and h high, its floor at z = 0.
inline b2Body* chain_container(b2World& world, float w, float h) {
    b2BodyDef bd;
    b2Body* ground = world.CreateBody(&bd);
    const b2Vec2 u[4] = {{w, h}, {w, 0.0f}, {0.0f, 0.0f}, {0.0f, h}};
    b2ChainShape chain;
    chain.CreateChain(u, 4, b2Vec2(w, h + 1.0f), b2Vec2(0.0f, h + 1.0f));
    ground->CreateFixture(&chain, 0.0f);
    return ground;
}

// Records the steps of births and deaths.
struct Steps : ContactObserver {
    int64_t begin = -1, end = -1;
    void on_contact_event(const ContactEvent& e) override {
        (e.kind == ContactEvent::Kind::Begin ? begin : end) = e.step;
    }
};

// Steps (one coupling each) until the field has touched and every contact has
// ended again; a test failure if that takes more than 200 000 steps.
inline void through_the_collision(GrainField& f) {
    bool touched = false;
    for (int k = 0; k < 200000; ++k) {
        f.step();
        const int32_t c = f.stats().contacts;
        touched = touched || c > 0;
        if (touched && c == 0) return;
    }
    FAIL() << "the collision did not end";
}

}  // namespace arches::box2d::test
