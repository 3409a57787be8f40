// The integrator on smooth problems, where its order can be read off cleanly.
//
// 1. Free flight under gravity: velocity Verlet is exact for a constant force, so a
//    parabola is reproduced to rounding at any dt.
// 2. A disk released at first touch onto the floor spring (xi = 0, v = 0, gravity on):
//    m xi'' + gamma_n xi' + k_n xi = m g. The force grows like t^2 from zero, so the
//    problem is smooth until the undamped disk grazes the floor again after one full
//    period 2 pi/omega = 0.0199; we compare at t = 0.016, before that. Expected
//    orders (see the top of src/engine/pile.cpp): 2 for gamma_n = 0 (Stoermer-Verlet),
//    1 for gamma_n > 0 (the dashpot sees the half-step velocity, lagging dt/2).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pile_fixture.h"

using namespace arches;
using arches::testing::fitted_order;
using arches::testing::PileContext;

namespace {

const std::vector<double> kTimeSteps = {4e-4, 2e-4, 1e-4, 5e-5};
constexpr double kEndTime = 0.016;  // an integer number of steps for every dt above

// Overlap xi(t) and rate xi'(t) of m xi'' + gamma xi' + k xi = m g, xi(0) = xi'(0) = 0.
void floor_spring_exact(double k, double gamma, double m, double g, double t, double& xi, double& xid) {
    const double xi0 = m * g / k, beta = gamma / (2.0 * m), w = std::sqrt(k / m - beta * beta);
    const double e = std::exp(-beta * t), c = std::cos(w * t), s = std::sin(w * t);
    xi = xi0 * (1.0 - e * (c + beta / w * s));
    xid = xi0 * e * (w + beta * beta / w) * s;
}

struct FloorSpringErrors {
    std::vector<double> position, velocity;
};

FloorSpringErrors floor_spring_errors(double gamma_n) {
    FloorSpringErrors out;
    for (double dt : kTimeSteps) {
        PileDef def;
        def.time_step = dt;
        def.contact_law.normal_damping = gamma_n;
        PileContext ctx(def);
        ctx.add(0.5 * def.box_width, 0.5 * def.grain_diameter);  // touching the floor, xi = 0
        ctx.run_for(kEndTime);
        EXPECT_EQ(ctx.pile().step_count() * dt, kEndTime);  // landed exactly on kEndTime
        double xi, xid;
        floor_spring_exact(def.contact_law.normal_stiffness, gamma_n, def.grain_mass, 1.0, kEndTime, xi, xid);
        const GrainState g = ctx.pile().grain(0);
        out.position.push_back((0.5 - g.z) - xi);  // overlap = R - z with the floor at 0
        out.velocity.push_back(-g.vz - xid);
    }
    return out;
}

}  // namespace

TEST(Integrator, FreeFlightIsExact) {
    PileDef def;
    def.gravity_x = 0.3;  // a tilted field: both components constant
    PileContext ctx(def);
    const double x0 = 2.0, z0 = 30.0, vx0 = 1.5, vz0 = 4.0;
    ctx.add(x0, z0, vx0, vz0, 0.7);
    const double t = 1.0;  // rises 8 d, travels 1.65 d sideways: no contact
    ctx.run_for(t);
    const GrainState g = ctx.pile().grain(0);
    // Verlet with constant acceleration reproduces the parabola exactly, up to
    // rounding: 2e4 half kicks of at most ulp(4)/2 = 4.4e-16 each give <= 9e-12 in v,
    // and 1e4 drifts of at most ulp(34)/2 = 3.6e-15 each <= 4e-11 in z.
    EXPECT_NEAR(g.x, x0 + vx0 * t + 0.5 * def.gravity_x * t * t, 5e-11);
    EXPECT_NEAR(g.z, z0 + vz0 * t + 0.5 * def.gravity_z * t * t, 5e-11);
    EXPECT_NEAR(g.vz, vz0 + def.gravity_z * t, 1e-11);
    EXPECT_NEAR(g.omega, 0.7, 1e-15);               // no torque: spin is constant
    EXPECT_NEAR(g.theta, 0.7 * t, 1e-12);
}

// Band +-0.05: with no first-order term the remainder is O(dt^4) / O(dt^2) =
// O((omega dt)^2) <= 0.016 at the coarsest dt.
TEST(Integrator, UndampedFloorSpringIsSecondOrder) {
    const FloorSpringErrors e = floor_spring_errors(0.0);
    EXPECT_NEAR(fitted_order(kTimeSteps, e.position), 2.0, 0.05);
    EXPECT_NEAR(fitted_order(kTimeSteps, e.velocity), 2.0, 0.05);
    // Size: Verlet's oscillator runs fast by (omega dt)^2 / 24 relative, so at
    // dt = 1e-4 the phase is off by omega t (omega dt)^2 / 24 = 2.1e-4 rad after
    // omega t = 5.06 rad, and the overlap by at most xi0 times that.
    const double omega = std::sqrt(PileDef{}.contact_law.normal_stiffness), dt = kTimeSteps[2];
    const double xi0 = 1.0 / PileDef{}.contact_law.normal_stiffness;
    EXPECT_LT(std::fabs(e.position[2]), xi0 * omega * kEndTime * omega * omega * dt * dt / 24.0);
}

// Band +-0.1: the second-order remainder relative to the first-order term is
// O(beta dt) + O(omega dt) ~ 0.1 at the coarsest dt.
TEST(Integrator, DampedFloorSpringIsFirstOrder) {
    const FloorSpringErrors e = floor_spring_errors(PileDef{}.contact_law.normal_damping);
    EXPECT_NEAR(fitted_order(kTimeSteps, e.position), 1.0, 0.1);
    EXPECT_NEAR(fitted_order(kTimeSteps, e.velocity), 1.0, 0.1);
}
