// The game preset (arches/box2d/presets.h, docs/embedding.md "The game preset"):
// the law it derives meets its choices; in a world of metres on the fast path the
// head-on collision lies within the integrator's bounds at 10 steps per contact;
// a column rests at n m g / k_n; a pile settles instead of spinning up; the
// stability bounds are refused by name. No timing.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "arches/box2d/grain_field.h"
#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "grain_field_helpers.h"

namespace {

using arches::box2d::ContactPresetDef;
using arches::box2d::GamePresetDef;
using arches::box2d::GrainField;
using arches::box2d::GranularDef;
using arches::box2d::WorldUnits;
using arches::box2d::test::field_def;
using arches::box2d::test::Steps;
using arches::box2d::test::through_the_collision;


}  // namespace

// The simulated (compensated) stiffness is the column's n m g / (eps d), and dt is
// the preset's contact duration over n_c, to rounding.
TEST(GamePreset, DerivedLawMeetsItsChoices) {
    for (const double nc : {8.5, 10.0, 16.0}) {
        GamePresetDef g;
        g.steps_per_contact = nc;
        const ContactPresetDef p = arches::box2d::game_preset_def(g);
        const GranularDef law = arches::box2d::game_preset(g);
        const double z = p.damping_ratio, tc = 1.0 / (2.0 * p.frequency * std::sqrt(1.0 - z * z));  // pi / omega_d
        EXPECT_NEAR(law.contact_law.normal_stiffness, g.column_layers / g.column_overlap,
                    1e-12 * g.column_layers / g.column_overlap)
            << "n_c " << nc;
        EXPECT_NEAR(tc / law.time_step, nc, 1e-12 * nc);
        EXPECT_DOUBLE_EQ(law.contact_law.tangential_damping, g.tangential_damping_ratio * law.contact_law.normal_damping);
    }
    // The defaults in a world of 5 cm grains: dt = 0.656 ms, 25.4 steps a 1/60 s frame.
    const GranularDef si = arches::box2d::to_si(arches::box2d::game_preset(), WorldUnits{});
    std::printf("game preset, 5 cm grains: dt = %.4g s, %.2f steps per 1/60 s\n", si.time_step,
                1.0 / 60.0 / si.time_step);
    EXPECT_NEAR(si.time_step, 6.556e-4, 1e-6);
}

// Two 5 cm grains meet head-on at 1 sqrt(gd), gravity off, entering the contact at
// 12 phases of a step. The compensated recurrence M has the exact flow's
// eigenvalues exp((-zeta omega_0 +- i omega_d) dt), so M^n_c = -exp(-zeta omega_0 t_c)
// I = -e I when n_c = t_c / dt is a whole number: n_c steps after the first
// overlapping sample the state is exactly -e times that sample's (overlap -e
// delta_1 < 0: the contact has ended; velocity -e v_in). At the default n_c = 10
// the restitution and the duration are the preset's to rounding, whatever the
// phase. At a fractional n_c the end is seen at the step after the exact one's,
// so the duration is within a step of t_c and the exit velocity within one step
// of the exit's deceleration (the dashpot alone at zero overlap, v' = -2 zeta
// omega_0 v): e exp(-+2 zeta omega_0 dt) bound it (at 10.5 steps: 0.58 e, 1.72 e).
TEST(GamePreset, HeadOnCollisionWithinTheIntegratorsBounds) {
    const WorldUnits u;
    for (const double nc : {10.0, 10.5}) {
        GamePresetDef g;
        g.steps_per_contact = nc;
        const ContactPresetDef p = arches::box2d::game_preset_def(g);
        const GranularDef law = arches::box2d::to_si(arches::box2d::game_preset(g), u);
        const double z = p.damping_ratio, w0 = 2.0 * M_PI * p.frequency / u.time();  // [1/s]
        const double tc = M_PI / (w0 * std::sqrt(1.0 - z * z)), e = std::exp(-M_PI * z / std::sqrt(1.0 - z * z));
        const double dt = law.time_step, spread = std::exp(2.0 * z * w0 * dt);
        const bool whole = nc == std::floor(nc);
        const double d = u.grain_diameter, v = 0.5 * u.velocity();  // each grain's speed [m/s]
        double e_min = 1.0, e_max = 0.0;
        for (int k = 0; k < 12; ++k) {
            b2World world(b2Vec2(0.0f, 0.0f));
            GrainField f(&world, field_def(law));
            Steps steps;
            f.set_contact_observer(&steps);
            const double gap = (0.3 + k / 12.0) * v * dt;  // each grain's, before its contact begins
            f.add_grain({-0.5 * d - gap, 0.0, v, 0.0});
            f.add_grain({0.5 * d + gap, 0.0, -v, 0.0});
            through_the_collision(f);
            ASSERT_GE(steps.end, 0) << "the collision did not end";
            const double rebound = (f.grain(1).vx - f.grain(0).vx) / (2.0 * v);
            const int64_t n = steps.end - steps.begin;
            e_min = std::min(e_min, rebound);
            e_max = std::max(e_max, rebound);
            if (whole) {
                EXPECT_NEAR(rebound, e, 1e-9 * e) << "phase " << k;
                EXPECT_EQ(static_cast<double>(n), nc) << "phase " << k;
            } else {
                EXPECT_GE(rebound, e / spread) << "n_c " << nc << " phase " << k;
                EXPECT_LE(rebound, e * spread) << "n_c " << nc << " phase " << k;
                EXPECT_LT(std::fabs(static_cast<double>(n) * dt - tc), dt) << "n_c " << nc << " phase " << k;
            }
        }
        std::printf("game head-on, n_c %.1f: e in [%.6f, %.6f] (preset %.6f, band %.4f-%.4f), dt = %.4g s\n", nc,
                    e_min, e_max, e, e / spread, e * spread, dt);
    }
}

// A column of 40 grains of 5 cm on a static box, in metres: at rest the contact
// under grain k carries the n - k grains above it and its own, so its overlap is
// (n - k) m g / k_n (the dashpot is idle at rest), and the bottom grain-grain
// contact's (n - 1) m g / k_n is within the preset's allowed column_overlap d. The
// column stays exactly vertical (equal x: every normal is vertical, no tangential
// force). It runs 20 decay times of its slowest mode, whose amplitude decays at
// (gamma_n / k_n) omega_1^2 / 2 with omega_1 = 2 sqrt(k_n / m) sin(pi / (2 (2 n + 1)))
// (a fixed-free chain; the dashpot and the spring share the mode), so the residual
// is ~exp(-20) ~ 2e-9 of the load.
TEST(GamePreset, ColumnRestsAtItsWeightOverTheStiffness) {
    const WorldUnits u;
    const GamePresetDef g;
    const GranularDef law = arches::box2d::to_si(arches::box2d::game_preset(g), u);
    const int n = static_cast<int>(g.column_layers);
    const double d = u.grain_diameter, m = u.grain_mass, k = law.contact_law.normal_stiffness;
    b2World world(b2Vec2(0.0f, static_cast<float>(-u.gravity)));
    b2BodyDef bd;
    bd.position.Set(0.0f, -0.5f);
    b2Body* ground = world.CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(1.0f, 0.5f);
    ground->CreateFixture(&box, 0.0f);
    const double skin = b2_polygonRadius;  // part of the polygon's surface [m]
    GrainField f(&world, field_def(law));
    for (int i = 0; i < n; ++i) f.add_grain({0.1, skin + (0.5 + i) * d, 0.0, 0.0});
    const double w1 = 2.0 * std::sqrt(k / m) * std::sin(M_PI / (2.0 * (2.0 * n + 1.0)));
    const double rate = 0.5 * law.contact_law.normal_damping / k * w1 * w1;  // [1/s]
    const int64_t steps = static_cast<int64_t>(std::ceil(20.0 / rate / law.time_step));
    f.step(steps);
    const arches::Configuration c = f.configuration();
    ASSERT_EQ(c.contacts.size(), static_cast<size_t>(n));  // n - 1 grain-grain, then the box's
    for (const arches::ContactState& s : c.contacts) {
        if (s.j < 0) continue;
        const int above = n - std::max(s.i, s.j);  // grains on this contact [-]
        EXPECT_NEAR(s.overlap, above * m * u.gravity / k, 1e-6 * n * m * u.gravity / k) << s.i << "-" << s.j;
        EXPECT_EQ(s.nx, 0.0);
    }
    const std::vector<arches::box2d::BodyContact> b = f.body_contacts();
    ASSERT_EQ(b.size(), 1u);
    EXPECT_NEAR(b[0].overlap, n * m * u.gravity / k, 1e-6 * n * m * u.gravity / k);
    const double bottom_pair = (n - 1) * m * u.gravity / k;
    std::printf("game column of %d: bottom grain-grain overlap %.4f d (allowed %.3f d), after %lld steps\n", n,
                bottom_pair / d, g.column_overlap, static_cast<long long>(steps));
    EXPECT_LE(bottom_pair / d, g.column_overlap);
}

// A triangular pile of 300 grains in a static U (reduced units, the preset as it
// is) settles: the velocity-Verlet scheme is stable for its stiffest modes. With
// the paper's tangential dashpot (2/3 of the normal one, which validate(GranularDef)
// alone accepts at this dt) the rotation modes are unstable (36 gamma_s dt / m =
// 5.2 > 2): the grains spin up until Coulomb sliding caps them, near 0.1 m g d a
// grain. Settled, the kinetic energy decays towards 0; 1e-6 m g d a grain is five
// orders below that.
TEST(GamePreset, PileSettlesWithTheLoweredTangentialDashpotAndSpinsWithThePapers) {
    auto settle = [](double tangential_ratio) {
        ContactPresetDef p = arches::box2d::game_preset_def();
        p.tangential_damping_ratio = tangential_ratio;
        const GranularDef law = arches::box2d::granular_from_preset(p);
        b2World world(b2Vec2(0.0f, -1.0f));
        b2BodyDef bd;
        b2Body* ground = world.CreateBody(&bd);
        const float w = 20.0f, h = 40.0f;
        const b2Vec2 v[4] = {{w, h}, {w, 0.0f}, {0.0f, 0.0f}, {0.0f, h}};
        b2ChainShape chain;
        chain.CreateChain(v, 4, b2Vec2(w, h + 1.0f), b2Vec2(0.0f, h + 1.0f));
        ground->CreateFixture(&chain, 0.0f)->GetShape()->m_radius = 0.0f;
        GrainField f(&world, field_def(law));
        const double row = std::sqrt(3.0) / 2.0;
        for (int i = 0; i < 300; ++i) {
            const int r = i / 19, col = i % 19;
            f.add_grain({0.5 + col + (r % 2 ? 0.5 : 0.0), 0.5 + r * row + 0.002 * r});
        }
        f.step(static_cast<int64_t>(100.0 / law.time_step));  // 100 sqrt(d/g)
        return f.stats().kinetic_energy / 300.0;
    };
    const double lowered = settle(GamePresetDef{}.tangential_damping_ratio), papers = settle(2.0 / 3.0);
    std::printf("game pile after 100 time units: kinetic energy %.3g (tangential 0.2), %.3g (2/3) m g d a grain\n",
                lowered, papers);
    EXPECT_LT(lowered, 1e-6);
    EXPECT_GT(papers, 1e-3);
}

TEST(GamePreset, BadChoicesAreRefusedByName) {
    auto refused = [](const GamePresetDef& g, const std::string& name) {
        try {
            (void)arches::box2d::game_preset(g);
        } catch (const arches::InvalidParameter& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
            return;
        }
        ADD_FAILURE() << name << " accepted";
    };
    GamePresetDef g;
    g.steps_per_contact = 6.0;  // the lattice's stiffest mode: omega dt = 0.99 > 2 sqrt(1 - 0.92) = 0.57
    refused(g, "game_preset.steps_per_contact");
    g = {};
    g.tangential_damping_ratio = 2.0 / 3.0;
    refused(g, "game_preset.tangential_damping_ratio");
    g = {};
    g.column_overlap = 0.5;
    refused(g, "game_preset.column_overlap");
    g = {};
    g.damping_ratio = 1.0;
    refused(g, "game_preset.damping_ratio");
}
