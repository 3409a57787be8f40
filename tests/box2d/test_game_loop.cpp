// The game-loop API of the embedded pile (issue 17, part 1): presets from a
// frequency and a damping ratio, dt checked at creation, advance() with its
// fixed-step accumulator, the error for a world stepped by someone else, SI
// units, the emitter and removal, and the bulk buffers.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "arches/box2d/emitter.h"
#include "arches/box2d/game_loop.h"
#include "arches/box2d/granular_pile.h"
#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "arches/stress.h"

namespace {

using arches::box2d::ContactPresetDef;
using arches::box2d::GranularDef;
using arches::box2d::GranularPile;

// Bits of a double, to compare presets exactly (0.0 == -0.0 would hide a sign).
uint64_t bits(double v) {
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

TEST(GameLoopPresets, PaperPresetIsTheDefaultLawBitForBit) {
    const GranularDef p = arches::box2d::paper_preset(), d;
    EXPECT_EQ(bits(p.contact_law.normal_stiffness), bits(d.contact_law.normal_stiffness));
    EXPECT_EQ(bits(p.contact_law.normal_damping), bits(d.contact_law.normal_damping));
    EXPECT_EQ(bits(p.contact_law.tangential_stiffness), bits(d.contact_law.tangential_stiffness));
    EXPECT_EQ(bits(p.contact_law.tangential_damping), bits(d.contact_law.tangential_damping));
    EXPECT_EQ(bits(p.contact_law.friction), bits(d.contact_law.friction));
    EXPECT_EQ(bits(p.time_step), bits(d.time_step));
    // Its frequency and damping ratio are the defaults of ContactPresetDef, and
    // an uncompensated preset from them gives the paper's k_n, gamma_n back (to
    // the rounding of sqrt and 2 pi: a few ulps).
    const arches::box2d::PresetSummary s = arches::box2d::summarize(p);
    EXPECT_NEAR(s.frequency, ContactPresetDef{}.frequency, 1e-12 * s.frequency);
    EXPECT_NEAR(s.damping_ratio, ContactPresetDef{}.damping_ratio, 1e-14);
    EXPECT_NEAR(s.restitution, arches::analytic_head_on(d.contact_law, 0.5).restitution, 1e-12);
    EXPECT_NEAR(s.contact_duration, arches::analytic_head_on(d.contact_law, 0.5).duration, 1e-15);
    ContactPresetDef plain;
    plain.compensate_integrator = false;
    const GranularDef q = arches::box2d::granular_from_preset(plain);
    EXPECT_NEAR(q.contact_law.normal_stiffness, 1e5, 1e-13 * 1e5);
    EXPECT_NEAR(q.contact_law.normal_damping, 300.0, 1e-13 * 300.0);
    EXPECT_NEAR(q.contact_law.tangential_stiffness, 2e5 / 7.0, 1e-13 * 2e5 / 7.0);
    EXPECT_NEAR(q.contact_law.tangential_damping, 200.0, 1e-13 * 200.0);
}

// Head-on grain-grain collision in a b2World at the origin, gravity off:
// restitution (relative velocity out / in) and contact duration (steps in contact
// times dt).
struct Collision {
    double restitution = 0.0, duration = 0.0;
};
Collision collide(const GranularDef& def, double v0) {
    b2World world(b2Vec2(0.0f, 0.0f));
    GranularPile pile(&world, def);
    // The first overlap lands 0.37 of a step into the contact, not on a step.
    const double gap = 0.37 * v0 * def.time_step;
    pile.add_grain({-0.5 - 0.5 * gap, 0.0, 0.5 * v0, 0.0});
    pile.add_grain({0.5 + 0.5 * gap, 0.0, -0.5 * v0, 0.0});
    int64_t touching = 0;
    for (int k = 0; k < 100000; ++k) {
        pile.step();
        if (pile.stats().contacts > 0)
            ++touching;
        else if (touching > 0)
            break;
    }
    const double out = pile.grain_body(1)->GetLinearVelocity().x - pile.grain_body(0)->GetLinearVelocity().x;
    return {out / v0, static_cast<double>(touching) * def.time_step};
}

TEST(GameLoopPresets, SimulatedCollisionMatchesTheDampingRatioAndDuration) {
    for (double zeta : {0.1, 0.3, ContactPresetDef{}.damping_ratio}) {
        ContactPresetDef p = arches::box2d::soft_preset_def();
        p.damping_ratio = zeta;
        const double wd = 2.0 * M_PI * p.frequency * std::sqrt(1.0 - zeta * zeta), tc = M_PI / wd;
        p.time_step = tc / 200.37;  // ~200 steps per contact, not a whole number
        const GranularDef def = arches::box2d::granular_from_preset(p);
        const double e = std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
        const Collision c = collide(def, 1.0);
        std::printf("preset zeta %.4f: restitution %.5f (analytic %.5f), duration %.5f (pi/omega_d %.5f)\n", zeta,
                    c.restitution, e, c.duration, tc);
        // The compensated recurrence has the exact flow's eigenvalues; what is left is
        // the end of the contact quantised to a step: the duration is off by at most
        // one step (1/200 = 0.5 %), and the exit velocity by at most the dashpot's
        // change of it over one step, 2 zeta omega_0 dt = 2 zeta pi / (200 sqrt(1 -
        // zeta^2)) relative: 0.3 %, 1 % and 2.8 % at zeta = 0.1, 0.3, 0.67. The
        // issue's 3 % covers all three.
        EXPECT_NEAR(c.restitution, e, 0.03 * e) << "zeta " << zeta;
        EXPECT_NEAR(c.duration, tc, 0.03 * tc) << "zeta " << zeta;
    }
}

TEST(GameLoopPresets, SoftPresetAtItsOwnStep) {
    const GranularDef soft = arches::box2d::soft_preset();
    const arches::box2d::PresetSummary s = arches::box2d::summarize(arches::box2d::granular_from_preset([] {
        ContactPresetDef p = arches::box2d::soft_preset_def();
        p.compensate_integrator = false;
        return p;
    }()));
    // k_n ~ 1e3, gamma_n ~ 30 (the k_n/100, damping/10), lowered by the
    // compensation by O(omega_0 dt) = 4.5 %: measured 3.0 % and 2.9 %.
    EXPECT_NEAR(soft.contact_law.normal_stiffness, 1e3, 45.0);
    EXPECT_NEAR(soft.contact_law.normal_damping, 30.0, 1.35);
    EXPECT_NEAR(s.steps_per_contact, 94.8, 0.1);
    const Collision c = collide(soft, 1.0);
    std::printf("soft preset at dt %.0e: restitution %.5f (analytic %.5f), duration %.5f (%.5f)\n", soft.time_step,
                c.restitution, s.restitution, c.duration, s.contact_duration);
    // 95 steps per contact: the end-of-contact bound of the test above is
    // 2 zeta omega_0 dt = 6 %, the duration's one step 1.1 %.
    EXPECT_NEAR(c.restitution, s.restitution, 0.06 * s.restitution);
    EXPECT_NEAR(c.duration, s.contact_duration, 0.011 * s.contact_duration);
}

TEST(GameLoopMisuse, TimeStepTooLargeForTheLawIsRefusedAtCreation) {
    b2World world(b2Vec2(0.0f, -1.0f));
    for (GranularDef def : {GranularDef{}, arches::box2d::soft_preset()}) {
        def.time_step = 1.0 / 60.0;
        try {
            GranularPile pile(&world, def);
            FAIL() << "dt = 1/60 accepted";
        } catch (const arches::InvalidParameter& e) {
            const std::string what = e.what();
            const double bound = arches::analytic_head_on(def.contact_law, 0.5).duration / def.min_steps_per_contact;
            EXPECT_EQ(e.parameter(), "time_step");
            EXPECT_NE(what.find("0.016666666666666666"), std::string::npos) << what;
            EXPECT_NE(what.find("<= " + arches::format_value(bound)), std::string::npos) << what;
        }
    }
    EXPECT_EQ(world.GetBodyCount(), 0);
    GranularPile ok(&world, arches::box2d::soft_preset());  // its own dt is fine
    EXPECT_THROW(arches::box2d::granular_from_preset([] {
                     ContactPresetDef p;
                     p.damping_ratio = 1.0;
                     return p;
                 }()),
                 arches::InvalidParameter);
}

TEST(GameLoopMisuse, WorldSteppedDirectlyIsReported) {
    // With contacts: the callbacks see a Step that is not the pile's.
    {
        b2World world(b2Vec2(0.0f, -1.0f));
        GranularPile pile(&world, arches::box2d::soft_preset());
        pile.add_box({});
        pile.add_grain({6.0, 0.5});
        pile.step(10);
        world.Step(1.0f / 60.0f, 8, 3);
        try {
            pile.advance(1.0 / 60.0);
            FAIL() << "a direct b2World::Step went unnoticed";
        } catch (const arches::InvalidParameter& e) {
            EXPECT_EQ(e.parameter(), "b2World::Step");
            EXPECT_NE(std::string(e.what()).find("grain contact updates"), std::string::npos) << e.what();
        }
        EXPECT_NO_THROW(pile.step());  // reported once; the application may go on
    }
    // Without contacts (a grain in flight): the sentinel body moved.
    {
        b2World world(b2Vec2(0.0f, -1.0f));
        GranularPile pile(&world, GranularDef{});
        pile.add_grain({0.0, 50.0});
        pile.step(3);
        world.Step(1e-4f, 8, 3);
        EXPECT_THROW(pile.step(), arches::InvalidParameter);
        EXPECT_NO_THROW(pile.advance(1e-3));
        world.Step(1e-4f, 8, 3);
        EXPECT_THROW(pile.advance(1e-3), arches::InvalidParameter);
    }
}

TEST(GameLoopAccumulator, SixtyFramesAdvanceOneSecond) {
    // "Exactly" (arches/box2d/game_loop.h): step_count = floor(T/dt + 1e-9) whole
    // steps, and (step_count + alpha) dt = T to the rounding of 60 divisions frame/dt
    // (1e-16 relative each): 1e-12 is far above that and far below one step.
    for (double dt : {1e-3, 1.0 / 1200.0, 1.0 / 2400.0, 7e-4}) {
        b2World world(b2Vec2(0.0f, -1.0f));
        GranularDef def = arches::box2d::soft_preset();
        def.time_step = dt;
        GranularPile pile(&world, def);
        pile.add_box({});
        pile.add_grain({6.0, 3.0});
        arches::box2d::FrameReport r;
        int64_t substeps = 0;
        for (int f = 0; f < 60; ++f) {
            r = pile.advance(1.0 / 60.0);
            substeps += r.substeps;
            EXPECT_GE(r.alpha, 0.0);
            EXPECT_LT(r.alpha, 1.0);
            EXPECT_FALSE(r.capped);
        }
        const int64_t expected = static_cast<int64_t>(std::floor(1.0 / dt + 1e-9));
        EXPECT_EQ(pile.step_count(), expected) << "dt " << dt;
        EXPECT_EQ(substeps, expected);
        EXPECT_NEAR((static_cast<double>(pile.step_count()) + r.alpha) * dt, 1.0, 1e-12) << "dt " << dt;
        if (std::fabs(1.0 / dt - std::round(1.0 / dt)) < 1e-9) {
            EXPECT_DOUBLE_EQ(pile.time(), 1.0);
        }
    }
}

TEST(GameLoopAccumulator, CapDropsTheRestOfASlowFrame) {
    arches::box2d::FrameClock clock(1e-3, 100);
    const arches::box2d::FrameReport r = clock.advance(0.25);  // 250 steps due
    EXPECT_EQ(r.substeps, 100);
    EXPECT_TRUE(r.capped);
    EXPECT_EQ(r.dropped_steps, 150);
    EXPECT_EQ(clock.dropped_steps_total(), 150);
    EXPECT_EQ(clock.advance(0.0105).substeps, 10);  // the next frame is not behind
    EXPECT_NEAR(clock.alpha(), 0.5, 1e-9);
    EXPECT_THROW(clock.advance(-1.0), arches::InvalidParameter);
    EXPECT_THROW(arches::box2d::FrameClock(1e-3, 0), arches::InvalidParameter);
}

TEST(GameLoopUnits, SoftPresetInMetresRestsAtTheScaledOverlap) {
    arches::box2d::WorldUnits u;  // 5 cm grains of 10 g, g = 9.81 m/s^2
    u.grain_diameter = 0.05;
    u.grain_mass = 0.01;
    const GranularDef reduced = arches::box2d::soft_preset(), si = arches::box2d::to_si(reduced, u);
    EXPECT_NEAR(u.time(), std::sqrt(0.05 / 9.81), 1e-15);
    EXPECT_NEAR(si.time_step, 1e-3 * u.time(), 1e-18);
    EXPECT_NEAR(arches::box2d::summarize(si).frequency, arches::box2d::summarize(reduced).frequency / u.time(),
                1e-9 * arches::box2d::summarize(si).frequency);
    b2World world(b2Vec2(0.0f, static_cast<float>(-u.gravity)));
    GranularPile pile(&world, si);
    arches::box2d::BoxDef box;
    box.width = 12.39 * u.grain_diameter;
    box.wall_height = 10.0 * u.grain_diameter;
    pile.add_box(box);
    pile.add_grain({0.3, 0.5 * u.grain_diameter + 1e-3});
    for (int f = 0; f < 120; ++f) pile.advance(1.0 / 60.0);  // 2 s = 28 time units: at rest
    // Resting on the floor: k_n xi = m g, i.e. xi = d / k_n(reduced) = 5e-5 m. float
    // positions near 0.025 m have spacing 1.9e-9 m (4e-5 of xi); a grain stops moving
    // once v dt < half a spacing, v < 1.3e-5 m/s, and the dashpot then holds up to
    // gamma_n v = 4.2 N s/m * 1.3e-5 m/s = 6e-4 m g of spring imbalance: 2e-3 relative.
    const double xi = 0.5 * u.grain_diameter - pile.grain_body(0)->GetPosition().y;
    EXPECT_NEAR(xi, u.grain_diameter / reduced.contact_law.normal_stiffness,
                2e-3 * u.grain_diameter / reduced.contact_law.normal_stiffness);
    ContactPresetDef hz = arches::box2d::si_preset(100.0, 0.3, 2e-4, u);
    EXPECT_NEAR(arches::box2d::summarize(arches::box2d::granular_from_preset([&] {
                    hz.compensate_integrator = false;
                    return hz;
                }())).frequency,
                100.0, 1e-9);
}

// The pile's contacts agree with a chronology that heard every event.
void expect_consistent(const GranularPile& pile, const arches::ContactChronology& chronology) {
    const arches::Configuration c = pile.configuration();
    std::vector<std::multiset<int32_t>> partners(c.grains.size());
    for (const auto& k : c.contacts) {
        ASSERT_LT(k.i, pile.grain_count());
        ASSERT_LT(k.j, pile.grain_count());
        partners[k.i].insert(k.j);
        if (k.j >= 0) partners[k.j].insert(k.i);
    }
    for (size_t i = 0; i < c.grains.size(); ++i) {
        const std::vector<int32_t> logged = chronology.contacts_in_formation_order(static_cast<int32_t>(i));
        EXPECT_EQ(std::multiset<int32_t>(logged.begin(), logged.end()), partners[i]) << "grain " << i;
    }
    EXPECT_EQ(chronology.births() - chronology.deaths(), static_cast<int64_t>(c.contacts.size()));
}

struct PourResult {
    std::vector<float> xz;
    int64_t emitted = 0, skipped = 0;
    int32_t removed = 0, grains = 0;
};

PourResult pour(uint64_t seed) {
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, arches::box2d::soft_preset());
    arches::ContactChronology chronology(0);
    pile.set_contact_observer(&chronology);
    pile.add_box({});
    arches::box2d::EmitterDef e;
    e.region = {1.0, 11.39, 4.0, 12.0};  // falls of 12 d at most: impact overlaps < 0.1 d
    e.rate = 10.0;                        // grains per time unit
    e.vz = -2.0;                          // [sqrt(gd)], out of the region in 2.5 time units
    e.seed = seed;
    arches::box2d::Emitter emitter(e);
    PourResult out;
    for (int f = 0; f < 240; ++f) {  // 4 time units in frames of 1/60
        pile.advance(1.0 / 60.0);
        emitter.update(pile, 1.0 / 60.0);
        if (f == 230) out.removed = arches::box2d::remove_grains_in(pile, {0.0, 12.39, -1.0, 1.2});  // bottom layer
    }
    expect_consistent(pile, chronology);
    out.emitted = emitter.emitted();
    out.skipped = emitter.skipped();
    out.grains = pile.grain_count();
    out.xz.resize(2 * static_cast<size_t>(pile.grain_count()));
    pile.fill_positions(out.xz.data());
    return out;
}

TEST(GameLoopEmitter, CountsAndDeterminism) {
    const PourResult a = pour(7), b = pour(7), c = pour(8);
    // 10 grains per time unit over 240 frames of 1/60 (4 time units): 40 due, to the
    // rounding slack of 1e-9 grain (emitter.h). About 12 grains are in the region at a
    // time (2.5 time units each), excluding ~38 d^2 of the 66 d^2 where centres are
    // drawn: a try fails with p ~ 0.6, 8 tries with p ~ 1 %; 80 % placed is a loose floor.
    EXPECT_EQ(a.emitted + a.skipped, 40);
    EXPECT_GE(a.emitted, 32);
    EXPECT_GT(a.removed, 0);
    EXPECT_EQ(a.grains, a.emitted - a.removed);
    ASSERT_EQ(a.xz.size(), b.xz.size());
    EXPECT_EQ(std::memcmp(a.xz.data(), b.xz.data(), a.xz.size() * sizeof(float)), 0);
    EXPECT_TRUE(a.xz.size() != c.xz.size() ||
                std::memcmp(a.xz.data(), c.xz.data(), a.xz.size() * sizeof(float)) != 0);
}

TEST(GameLoopEmitter, RemovingGrainsKeepsContactsConsistent) {
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, arches::box2d::soft_preset());
    arches::ContactChronology chronology(0);
    pile.set_contact_observer(&chronology);
    pile.add_box({});
    for (int k = 0; k < 40; ++k) pile.add_grain({0.8 + 1.1 * (k % 10), 0.7 + 1.2 * (k / 10)});
    for (int f = 0; f < 300; ++f) pile.advance(1.0 / 60.0);
    ASSERT_GE(pile.stats().contacts, 30);
    const b2Body* last = pile.grain_body(39);
    pile.remove_grain(3);  // the last grain takes index 3
    EXPECT_EQ(pile.grain_count(), 39);
    EXPECT_EQ(pile.grain_body(3), last);
    EXPECT_EQ(pile.grain_index(last), 3);
    expect_consistent(pile, chronology);
    pile.remove_grain(pile.grain_count() - 1);
    pile.remove_grain(0);
    EXPECT_EQ(pile.grain_count(), 37);
    for (int f = 0; f < 60; ++f) pile.advance(1.0 / 60.0);
    expect_consistent(pile, chronology);
    EXPECT_THROW(pile.remove_grain(37), arches::InvalidParameter);
}

TEST(GameLoopBuffers, PositionsAnglesAndScalars) {
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, arches::box2d::soft_preset());
    pile.add_box({});
    for (int k = 0; k < 30; ++k) pile.add_grain({0.8 + 1.1 * (k % 10), 0.7 + 1.2 * (k / 10), 0.0, 0.0, 0.3});
    for (int f = 0; f < 120; ++f) pile.advance(1.0 / 60.0);
    const arches::box2d::FrameReport r = pile.advance(1.0 / 60.0);
    ASSERT_GT(r.substeps, 0);
    const size_t n = static_cast<size_t>(pile.grain_count());
    std::vector<float> now(2 * n), before(2 * n), mid(2 * n), angle(n), trace(n), arch(n), speed(n);
    pile.fill_positions(now.data());
    pile.fill_positions(before.data(), 0.0);
    pile.fill_positions(mid.data(), r.alpha);
    pile.fill_angles(angle.data());
    for (size_t i = 0; i < n; ++i) {
        EXPECT_EQ(now[2 * i], pile.grain_body(static_cast<int32_t>(i))->GetPosition().x);
        EXPECT_EQ(now[2 * i + 1], pile.grain_body(static_cast<int32_t>(i))->GetPosition().y);
        EXPECT_EQ(angle[i], pile.grain_body(static_cast<int32_t>(i))->GetAngle());
        // Between the state one sub-step back and now (float rounding of the blend: 1e-6).
        const float lo = std::min(before[2 * i + 1], now[2 * i + 1]), hi = std::max(before[2 * i + 1], now[2 * i + 1]);
        EXPECT_GE(mid[2 * i + 1], lo - 1e-6f);
        EXPECT_LE(mid[2 * i + 1], hi + 1e-6f);
    }
    pile.fill_scalars(GranularPile::GrainScalar::StressTrace, trace.data());
    pile.fill_scalars(GranularPile::GrainScalar::ArchId, arch.data());
    pile.fill_scalars(GranularPile::GrainScalar::Speed, speed.data());
    const std::vector<arches::StressTensor> sigma = arches::grain_stresses(pile.configuration());
    for (size_t i = 0; i < n; ++i) {
        EXPECT_EQ(trace[i], static_cast<float>(sigma[i].trace()));
        EXPECT_GE(arch[i], -1.0f);
        EXPECT_GE(speed[i], 0.0f);
    }
}

}  // namespace

namespace {

// 2000 grains emitted at once into a region of 200 x 200 d: they cover 4 % of it,
// so a placement is refused with p ~ 0.1 and 8 tries almost never all fail, and
// the sizes that are placed are the sizes that were drawn.
arches::Configuration emit_sized(const arches::SizeDistributionDef& sizes, arches::MassRule mass,
                                 int64_t* skipped = nullptr) {
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, {});
    arches::box2d::EmitterDef e;
    e.region = {0.0, 200.0, 0.0, 200.0};
    e.rate = 2000.0;
    e.sizes = sizes;
    e.mass = mass;
    e.seed = 11;
    arches::box2d::Emitter emitter(e);
    emitter.update(pile, 1.0);
    if (skipped) *skipped = emitter.skipped();
    EXPECT_EQ(emitter.emitted() + emitter.skipped(), 2000);
    return pile.configuration();
}

}  // namespace

TEST(GameLoopEmitter, MixedSizesFollowTheirDistribution) {
    arches::SizeDistributionDef bi;
    bi.kind = arches::SizeDistributionKind::Bidisperse;  // 50:50 at ratio 1.4
    int64_t skipped = 0;
    const arches::Configuration c = emit_sized(bi, arches::MassRule::Area, &skipped);
    EXPECT_LE(skipped, 20);
    const size_t n = c.grains.size();
    ASSERT_EQ(c.diameters.size(), n);
    // Mean 1 over the distribution: small d_s (1 + 0.5 * 0.4) = 1, large 1.4 d_s.
    const double small = 1.0 / 1.2, large = 1.4 / 1.2;
    size_t n_large = 0;
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const double d = c.diameters[i];
        EXPECT_TRUE(std::abs(d - small) < 1e-12 || std::abs(d - large) < 1e-12) << d;
        EXPECT_NEAR(c.masses[i], d * d, 1e-12);  // by area, m = 1 at d = 1
        n_large += d > 1.0 ? 1 : 0;
        sum += d;
    }
    // Binomial: the large fraction within 3 sigma = 3 sqrt(0.25 / n); the mean
    // diameter within 3 of its sampling errors, cv / sqrt(n) with cv = 0.4 * 0.5 / 1.2.
    EXPECT_NEAR(static_cast<double>(n_large) / n, 0.5, 3.0 * std::sqrt(0.25 / n));
    EXPECT_NEAR(sum / n, 1.0, 3.0 * (0.4 * 0.5 / 1.2) / std::sqrt(static_cast<double>(n)));

    arches::SizeDistributionDef uni;
    uni.kind = arches::SizeDistributionKind::Uniform;  // [0.8, 1.2]: mean 1, cv 0.4 / sqrt(12)
    const arches::Configuration u = emit_sized(uni, arches::MassRule::Constant);
    double usum = 0.0;
    for (size_t i = 0; i < u.grains.size(); ++i) {
        EXPECT_GE(u.diameters[i], 0.8);
        EXPECT_LT(u.diameters[i], 1.2);
        EXPECT_EQ(u.masses[i], 1.0);  // constant mass
        usum += u.diameters[i];
    }
    EXPECT_NEAR(usum / u.grains.size(), 1.0, 3.0 * (0.4 / std::sqrt(12.0)) / std::sqrt(double(u.grains.size())));

    // One size (the default) draws no size: the pile's grains, no per-grain columns.
    EXPECT_TRUE(emit_sized({}, arches::MassRule::Area).diameters.empty());
}

TEST(GameLoopEmitter, MixedGrainsArePlacedApartByTheirOwnRadii) {
    arches::SizeDistributionDef bi;
    bi.kind = arches::SizeDistributionKind::Bidisperse;
    bi.ratio = 2.0;
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile pile(&world, {});
    arches::box2d::EmitterDef e;
    e.region = {0.0, 12.0, 0.0, 12.0};  // crowded: many placements are refused
    e.rate = 200.0;
    e.sizes = bi;
    e.seed = 3;
    arches::box2d::Emitter emitter(e);
    emitter.update(pile, 1.0);
    const arches::Configuration c = pile.configuration();
    ASSERT_GT(c.grains.size(), 20u);
    EXPECT_GT(emitter.skipped(), 0);
    for (size_t i = 0; i < c.grains.size(); ++i)
        for (size_t j = i + 1; j < c.grains.size(); ++j) {
            const double dx = c.grains[i].x - c.grains[j].x, dz = c.grains[i].z - c.grains[j].z;
            // Float positions of the bodies: apart by the sum of radii to float resolution.
            EXPECT_GE(std::sqrt(dx * dx + dz * dz), 0.5 * (c.diameters[i] + c.diameters[j]) - 1e-5) << i << " " << j;
        }
}

TEST(GameLoopEmitter, ABadSizeDistributionNamesTheEmittersKey) {
    arches::box2d::EmitterDef e;
    e.sizes.kind = arches::SizeDistributionKind::Bidisperse;
    e.sizes.ratio = 0.9;
    try {
        arches::box2d::Emitter emitter(e);
        FAIL() << "accepted a ratio of 0.9";
    } catch (const arches::InvalidParameter& x) {
        EXPECT_EQ(x.parameter(), "emitter.sizes.ratio");
        EXPECT_EQ(std::stod(x.value()), 0.9);
    }
}
