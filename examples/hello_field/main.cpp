// hello_field: a game's world in metres with 2 000 grains of 5 cm on the fast path
// (arches/box2d/grain_field.h), the way a game drops a pile into a scene:
//   1. a pile poured on a lattice settles and falls asleep (GrainFieldDef::sleep);
//   2. it is saved (configuration()) and loaded into a second world, at rest with its
//      contact springs (add_configuration), as a level would load a prefab pile;
//   3. a crate dropped on the loaded pile wakes it (the impact's wave crosses a pile
//      this small), lands, and the pile goes back to sleep under it.
// Headless; prints what happened and exits non-zero if something is off.
#include <box2d/box2d.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include <arches/box2d/grain_field.h>
#include <arches/box2d/presets.h>

namespace {

const arches::box2d::WorldUnits kUnits{0.05, 0.01, 9.81};  // 5 cm grains of 10 g, g in m/s^2
constexpr float kWidth = 3.0f;                              // the bin [m]: 60 grains wide

// A static bin: one chain (floor and two walls), its inside on the chain's right.
void make_bin(b2World& world) {
    b2BodyDef bd;
    b2Body* bin = world.CreateBody(&bd);
    const b2Vec2 v[4] = {{kWidth, 3.0f}, {kWidth, 0.0f}, {0.0f, 0.0f}, {0.0f, 3.0f}};
    b2ChainShape chain;
    chain.CreateChain(v, 4, b2Vec2(kWidth, 4.0f), b2Vec2(0.0f, 4.0f));
    bin->CreateFixture(&chain, 0.0f);
}

arches::box2d::GrainFieldDef field_def() {
    arches::box2d::GrainFieldDef def;
    def.granular = arches::box2d::to_si(arches::box2d::game_preset(), kUnits);  // 25 steps a 1/60 s frame
    def.motion_lead_steps = 60.0;  // fewer broadphase re-insertions while the pile moves
    def.sleep.enabled = true;      // grains at rest stop costing
    return def;
}

// Frames of 1/60 s until every grain sleeps (at most max_frames); returns the frames.
int until_asleep(arches::box2d::GrainField& field, int max_frames) {
    int f = 0;
    for (; f < max_frames && field.asleep_count() < field.grain_count(); ++f) field.advance(1.0 / 60.0);
    return f;
}

}  // namespace

int main() {
    // 1. Pour and settle.
    b2World world(b2Vec2(0.0f, static_cast<float>(-kUnits.gravity)));
    make_bin(world);
    arches::box2d::GrainField field(&world, field_def());
    const double d = kUnits.grain_diameter;
    for (int k = 0; k < 2000; ++k)
        field.add_grain({(0.6 + (k % 58) * 1.02 + 0.5 * ((k / 58) % 2)) * d, (0.6 + (k / 58) * 0.9) * d});
    const int settle = until_asleep(field, 1200);
    std::printf("hello_field: 2000 grains poured, all asleep after %.1f s (%d of %d)\n", settle / 60.0,
                field.asleep_count(), field.grain_count());

    // 2. Save, and load into a second world built the same way.
    const arches::Configuration saved = field.configuration();
    b2World level(b2Vec2(0.0f, static_cast<float>(-kUnits.gravity)));
    make_bin(level);
    arches::box2d::GrainField loaded(&level, field_def());
    loaded.add_configuration(saved);
    const int resettle = until_asleep(loaded, 600);
    double moved = 0.0;  // the largest displacement of a grain after loading [m]
    for (int i = 0; i < loaded.grain_count(); ++i)
        moved = std::max(moved, std::hypot(loaded.grain(i).x - saved.grains[i].x, loaded.grain(i).z - saved.grains[i].z));
    std::printf("hello_field: loaded %zu contacts with their springs; asleep again after %.1f s, grains moved "
                "at most %.2g mm\n", saved.contacts.size(), resettle / 60.0, 1e3 * moved);

    // 3. A 20 cm crate of 0.2 kg (20 grains) dropped from 25 cm above the pile: it lands at
    // 2.2 m/s. (From 1 m, at 4.4 m/s, it would squeeze the grains it lands on past the game
    // preset's overlap guard, 0.25 d, and the field would throw SimulationFault.)
    double top = 0.0;
    for (int i = 0; i < loaded.grain_count(); ++i) top = std::max(top, loaded.grain(i).z);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(1.5f, static_cast<float>(top + 0.25 + 0.1));
    b2Body* crate = level.CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(0.1f, 0.1f);
    crate->CreateFixture(&box, 5.0f);  // 0.04 m^2 at 5 kg/m^2
    const int64_t wakes = loaded.wakes_total();
    for (int f = 0; f < 60; ++f) loaded.advance(1.0 / 60.0);
    const int64_t woken = loaded.wakes_total() - wakes;
    const int back = until_asleep(loaded, 1800);
    // The CPU time of a frame of the sleeping pile with the crate on it.
    const auto t0 = std::chrono::steady_clock::now();
    for (int f = 0; f < 60; ++f) loaded.advance(1.0 / 60.0);
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 60;
    std::printf("hello_field: the crate woke %lld grains and rests at z = %.3f m (%.1f cm above the pile's top);\n"
                "             the pile slept again after %.1f s more; a sleeping frame takes %.2f ms\n",
                static_cast<long long>(woken), crate->GetPosition().y, 100.0 * (crate->GetPosition().y - top),
                back / 60.0, ms);
    const bool ok = field.asleep_count() == 2000 && loaded.asleep_count() == 2000 && moved < 0.1 * d && woken > 0 &&
                    crate->GetPosition().y > top - 0.1 && crate->GetLinearVelocity().Length() < 0.01;
    return ok ? 0 : 1;
}
