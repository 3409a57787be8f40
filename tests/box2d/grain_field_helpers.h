// Helpers of the fast path's tests (test_grain_field.cpp, test_game_preset.cpp): a
// field definition from a law, the steps of a collision's birth and death, and
// stepping through one collision.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>

#include "arches/box2d/grain_field.h"
#include "arches/chronology.h"

namespace arches::box2d::test {

inline GrainFieldDef field_def(const GranularDef& law) {
    GrainFieldDef d;
    d.granular = law;
    return d;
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
