// Head-on collisions simulated with the engine against the analytic linear
// spring-dashpot (analytic_head_on), and the order at which the error shrinks.
//
// Why the expected orders are what they are (see also src/engine/pile.cpp, docs/model.md):
// velocity Verlet evaluates the forces at x_{n+1} with the half-step velocity
// v_{n+1/2}. For the spring (position only) the scheme is the second-order,
// time-reversible Stoermer-Verlet. The dashpot -gamma v sees a velocity that lags by
// dt/2: for a pure damper the half-step velocities obey v_{n+1/2} = (1 - gamma dt/m)
// v_{n-1/2}, an explicit Euler step for exp(-gamma dt/m), so the damped collision is
// first order. With gamma_n = 0 it is second order.
//
// The contact switches on and off only at step boundaries. The resulting error
// depends on where inside a step the grains first touch (the "entry phase") and on
// where the contact ends; for the undamped spring the force is continuous but kinked,
// and the trapezoidal velocity update over the kinked step is off by
// (omega dt)^2 phi (1 - phi) / 2 relative, at most (omega dt)^2 / 8 per kink. That
// scatter has the scheme's own order but a coefficient that jumps with dt, so each
// measurement below averages over kEntryPhases evenly spaced entry phases. The crossing
// times are interpolated linearly, which is exact for Verlet's drift at constant
// velocity inside a step, so the measurement does not limit the order.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arches/scene.h"
#include "pile_fixture.h"

using namespace arches;
using arches::testing::fitted_order;

namespace {

constexpr int kEntryPhases = 32;
const std::vector<double> kTimeSteps = {4e-4, 2e-4, 1e-4, 5e-5};

struct Averaged {
    double duration = 0.0, restitution = 0.0;
};

Averaged phase_averaged(const PileDef& def, CollisionTarget target) {
    Averaged a;
    for (int k = 0; k < kEntryPhases; ++k) {
        const MeasuredCollision m = simulate_head_on(def, target, 1.0, (k + 0.5) / kEntryPhases);
        a.duration += m.duration / kEntryPhases;
        a.restitution += m.restitution / kEntryPhases;
    }
    return a;
}

double effective_mass(CollisionTarget target) { return target == CollisionTarget::Grain ? 0.5 : 1.0; }

struct Convergence {
    std::vector<double> duration_error, restitution_error;
    double duration_order, restitution_order;
    double finest_duration_order, finest_restitution_order;  // local order of the two smallest dt
};

Convergence measure_convergence(PileDef def, CollisionTarget target) {
    const HeadOnCollision exact = analytic_head_on(def.contact_law, effective_mass(target));
    Convergence c;
    for (double dt : kTimeSteps) {
        def.time_step = dt;
        const Averaged a = phase_averaged(def, target);
        c.duration_error.push_back(a.duration - exact.duration);
        c.restitution_error.push_back(a.restitution - exact.restitution);
    }
    c.duration_order = fitted_order(kTimeSteps, c.duration_error);
    c.restitution_order = fitted_order(kTimeSteps, c.restitution_error);
    const size_t n = kTimeSteps.size();
    c.finest_duration_order = std::log2(c.duration_error[n - 2] / c.duration_error[n - 1]);
    c.finest_restitution_order = std::log2(c.restitution_error[n - 2] / c.restitution_error[n - 1]);
    return c;
}

struct Case {
    const char* name;
    CollisionTarget target;
    NormalLaw normal;
};
const Case kDampedCases[] = {
    {"grain-grain, linear_dashpot", CollisionTarget::Grain, NormalLaw::LinearDashpot},
    {"grain-wall, linear_dashpot", CollisionTarget::Wall, NormalLaw::LinearDashpot},
    {"grain-grain, no tension", CollisionTarget::Grain, NormalLaw::LinearDashpotNoTension},
    {"grain-wall, no tension", CollisionTarget::Wall, NormalLaw::LinearDashpotNoTension},
};

}  // namespace

// The paper's system at its dt = 1e-4: close to analytic, within the first-order
// error bounds of the half-step dashpot.
TEST(Collisions, PaperParametersMatchTheAnalyticCollision) {
    for (const Case& c : kDampedCases) {
        SCOPED_TRACE(c.name);
        PileDef def;
        def.contact_law.normal = c.normal;
        const double m = effective_mass(c.target), beta = def.contact_law.normal_damping / (2.0 * m);
        const HeadOnCollision exact = analytic_head_on(def.contact_law, m);
        const Averaged a = phase_averaged(def, c.target);
        // ln e = -beta t_c. Per step the half-step damper multiplies the velocity by
        // 1 - 2 beta dt instead of exp(-2 beta dt): an error 2 (beta dt)^2 in the log per
        // step, 2 beta^2 dt t_c over the contact. The spring shares part of the damping
        // work, so this pure-damper estimate bounds the error (measured: 0.08 and 0.017
        // of the 0.17 and 0.05 allowed).
        EXPECT_LT(std::fabs(std::log(a.restitution / exact.restitution)),
                  2.0 * beta * beta * def.time_step * exact.duration);
        // The contact switches at step boundaries and the scheme is first order in the
        // dashpot: the duration is off by less than one step (measured 0.25-0.98 dt).
        EXPECT_LT(std::fabs(a.duration - exact.duration), def.time_step);
    }
}

// First order with the dashpot. Band: the error is c1 dt + c2 dt^2 + ...; at the
// coarsest dt the second-order remainder is O(omega dt) ~ 0.13 of the first, which
// tilts the least-squares slope over 4e-4..5e-5 by up to ~0.15 (measured 0.85 for the
// grain-grain duration); between the two finest steps the remainder is 8x smaller,
// so their local order must lie within 0.1 of 1 (measured 0.96-1.03).
TEST(Collisions, DampedCollisionConvergesAtFirstOrder) {
    for (const Case& c : kDampedCases) {
        SCOPED_TRACE(c.name);
        PileDef def;
        def.contact_law.normal = c.normal;
        const Convergence k = measure_convergence(def, c.target);
        EXPECT_NEAR(k.duration_order, 1.0, 0.25);
        EXPECT_NEAR(k.restitution_order, 1.0, 0.25);
        EXPECT_NEAR(k.finest_duration_order, 1.0, 0.1);
        EXPECT_NEAR(k.finest_restitution_order, 1.0, 0.1);
        // The error shrinks monotonically with dt.
        for (size_t n = 1; n < kTimeSteps.size(); ++n) {
            EXPECT_LT(std::fabs(k.duration_error[n]), std::fabs(k.duration_error[n - 1]));
            EXPECT_LT(std::fabs(k.restitution_error[n]), std::fabs(k.restitution_error[n - 1]));
        }
    }
}

// Second order without the dashpot: Stoermer-Verlet on a kinked linear spring.
// Band: no first-order term exists, the next one is O(dt^4), so the slope is 2 to
// within the O((omega dt)^2) ~ 0.03 curvature (measured 2.000-2.003).
TEST(Collisions, UndampedCollisionConvergesAtSecondOrder) {
    for (CollisionTarget target : {CollisionTarget::Grain, CollisionTarget::Wall}) {
        SCOPED_TRACE(target == CollisionTarget::Grain ? "grain-grain" : "grain-wall");
        PileDef def;
        def.contact_law.normal_damping = 0.0;
        const Convergence k = measure_convergence(def, target);
        EXPECT_NEAR(k.duration_order, 2.0, 0.05);
        EXPECT_NEAR(k.finest_duration_order, 2.0, 0.05);
        // Elastic: e = 1. Each of the two kinks (entry and exit) perturbs the velocity by
        // at most (omega dt)^2 / 8 relative, for every entry phase (measured max 0.12).
        const double omega2 = def.contact_law.normal_stiffness / effective_mass(target);
        for (double dt : kTimeSteps) {
            def.time_step = dt;
            for (int p = 0; p < kEntryPhases; ++p) {
                const MeasuredCollision m = simulate_head_on(def, target, 1.0, (p + 0.5) / kEntryPhases);
                EXPECT_LT(std::fabs(m.restitution - 1.0), 0.25 * omega2 * dt * dt) << "dt " << dt << " phase " << p;
            }
        }
    }
}

// Restitution and duration do not depend on the approach speed for a linear contact
// (the equation of motion is linear in the overlap): checked at 10x and 0.1x the speed.
TEST(Collisions, LinearContactIsIndependentOfApproachSpeed) {
    PileDef def;
    for (CollisionTarget target : {CollisionTarget::Grain, CollisionTarget::Wall}) {
        const MeasuredCollision ref = simulate_head_on(def, target, 1.0, 0.5);
        for (double v : {0.1, 10.0}) {
            const MeasuredCollision m = simulate_head_on(def, target, v, 0.5);
            // Same entry phase, same number of steps: the trajectories are the same up to
            // a scale factor v, so only rounding differs (relative 1e-9 is ~1e7 ulps of
            // slack for the ~100 steps of accumulated rounding).
            EXPECT_EQ(m.steps, ref.steps);
            EXPECT_NEAR(m.duration, ref.duration, 1e-9 * ref.duration);
            EXPECT_NEAR(m.restitution, ref.restitution, 1e-9);
        }
    }
}
