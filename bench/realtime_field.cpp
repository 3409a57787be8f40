#include "realtime_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "realtime_pile.h"

namespace arches::bench {

RealtimeField::RealtimeField(int32_t n, const box2d::GranularDef& law, bool metres, const box2d::WorldUnits& units,
                             double fat_margin, int32_t substeps_per_body_step, double motion_lead_steps,
                             const box2d::GrainSleepDef& sleep) {
    const double len = metres ? units.length() : 1.0;       // one d in world lengths
    const double mass = metres ? units.grain_mass : 1.0;    // one m in world masses
    const double g = metres ? units.gravity : 1.0;
    time_unit_ = metres ? units.time() : 1.0;
    world_.SetGravity(b2Vec2(0.0f, static_cast<float>(-g)));
    box2d::GrainFieldDef def;
    def.granular = metres ? box2d::to_si(law, units) : law;
    def.fat_margin = fat_margin;
    def.motion_lead_steps = motion_lead_steps;
    def.substeps_per_body_step = substeps_per_body_step;
    def.sleep = sleep;
    field_ = std::make_unique<box2d::GrainField>(&world_, def);

    const double L = realtime_box_width(n), row_height = std::sqrt(3.0) / 2.0;
    const int32_t columns = static_cast<int32_t>(std::floor(L - 0.5));
    const int32_t rows = (n + columns - 1) / columns;
    const double top = 0.5 + (rows - 1) * row_height + 0.5;  // the pile's surface [d]
    const double H = top + 30.0;
    auto v = [&](double x, double z) { return b2Vec2(static_cast<float>(x * len), static_cast<float>(z * len)); };

    b2BodyDef ground_def;
    b2Body* ground = world_.CreateBody(&ground_def);
    const b2Vec2 u[4] = {v(L, H), v(L, 0.0), v(0.0, 0.0), v(0.0, H)};
    b2ChainShape chain;
    chain.CreateChain(u, 4, v(L, H + 1.0), v(0.0, H + 1.0));
    // No skin: a chain's is b2_polygonRadius = 0.01 world lengths (0.2 d of 5 cm grains
    // in metres), and CreateFixture's copy resets it, so it is cleared on the
    // fixture's own shape: the walls are the segments, as GranularPile's box.
    ground->CreateFixture(&chain, 0.0f)->GetShape()->m_radius = 0.0f;

    // The grains' areal density m / (pi d^2 / 4), in world units.
    const float density = static_cast<float>(4.0 / M_PI * mass / (len * len));
    const double s = std::min(1.0, L / 60.0);  // body sizes shrink with narrow piles
    auto slot_x = [&](int k) { return L * (k + 0.5) / 10.0; };
    auto body = [&](b2BodyType type, double x, double z) {
        b2BodyDef bd;
        bd.type = type;
        bd.position = v(x, z);
        ++bodies_;
        return world_.CreateBody(&bd);
    };
    b2PolygonShape box;
    for (int k = 0; k < 6; ++k) {
        box.SetAsBox(static_cast<float>(2.0 * s * len), static_cast<float>(1.0 * s * len));
        body(b2_dynamicBody, slot_x(k), top + 1.5 * s + 0.5)->CreateFixture(&box, density);
    }
    b2CircleShape disk;
    disk.m_radius = static_cast<float>(2.0 * s * len);
    for (int k = 6; k < 8; ++k) body(b2_dynamicBody, slot_x(k), top + 2.5 * s + 0.5)->CreateFixture(&disk, density);
    box.SetAsBox(static_cast<float>(2.5 * s * len), static_cast<float>(0.5 * s * len));
    body(b2_dynamicBody, slot_x(8), top + s + 0.5)->CreateFixture(&box, density);
    // The paddle: half length 4 s d, its centre 3 s d above the surface, turning.
    b2Body* paddle = body(b2_kinematicBody, slot_x(9), top + 3.0 * s);
    box.SetAsBox(static_cast<float>(4.0 * s * len), static_cast<float>(0.4 * s * len));
    paddle->CreateFixture(&box, 0.0f);
    paddle->SetAngularVelocity(static_cast<float>(0.5 / time_unit_));

    for (int32_t k = 0; k < n; ++k) {
        const int32_t row = k / columns, col = k % columns;
        field_->add_grain({(0.5 + col + (row % 2 ? 0.5 : 0.0)) * len, (0.5 + row * row_height) * len});
    }
}

double RealtimeField::run_frames(int32_t frames, double frame_dt) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int32_t f = 0; f < frames; ++f) field_->advance(frame_dt);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace arches::bench
