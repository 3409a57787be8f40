// A small test context for engine tests (in the spirit of Jolt's PhysicsTestContext):
// build a pile from a PileDef (+ DepositionDef), settle it, and read back the
// forces the walls carry. Header-only; every helper is a thin, documented layer on
// the public API so a test failure points at the engine, not at the fixture.
//
//   arches::testing::PileContext ctx;            // paper defaults
//   ctx.deposit({});                             // N = 512 dilute start, seed 1
//   const arches::RestResult r = ctx.settle();   // run_until_rest
//   const auto w = arches::testing::sum_wall_forces(ctx.pile().configuration());
//   EXPECT_NEAR(w.vertical(), ctx.weight(), 1e-6 * ctx.weight());
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "arches/configuration.h"
#include "arches/errors.h"
#include "arches/pile.h"
#include "arches/scene.h"

namespace arches::testing {

/// A pile plus the few operations the engine tests repeat.
class PileContext {
public:
    explicit PileContext(const PileDef& def = {}) : pile_(def) {}

    Pile& pile() { return pile_; }
    const Pile& pile() const { return pile_; }
    const PileDef& def() const { return pile_.def(); }

    /// Dilute random start (arches::deposit_dilute); the pile must be empty.
    void deposit(const DepositionDef& dep) { deposit_dilute(pile_, dep); }

    /// Adds a grain at rest at (x, z) [d], optionally moving at (vx, vz) [sqrt(gd)].
    int32_t add(double x, double z, double vx = 0.0, double vz = 0.0, double omega = 0.0) {
        GrainInit g;
        g.x = x;
        g.z = z;
        g.vx = vx;
        g.vz = vz;
        g.omega = omega;
        return pile_.add_grain(g);
    }

    /// Runs until arches::run_until_rest says the pile is at rest (or gives up).
    RestResult settle(const RestCriterion& criterion = {}) { return run_until_rest(pile_, criterion); }

    /// Advances by `duration` [sqrt(d/g)], rounded to whole steps.
    void run_for(double duration) { pile_.step(steps_in(duration)); }
    int64_t steps_in(double duration) const {
        return static_cast<int64_t>(std::llround(duration / def().time_step));
    }

    /// Total weight N m |g| [mg].
    double weight() const {
        return pile_.grain_count() * def().grain_mass * std::hypot(def().gravity_x, def().gravity_z);
    }

private:
    Pile pile_;
};

/// Force the walls exert on the grains [mg], summed per wall, from a snapshot's
/// contact list and the documented sign convention (configuration.h): the force on
/// grain i is -F_n n + F_t t with t = (-n_z, n_x).
struct WallForceSum {
    double floor_x = 0.0, floor_z = 0.0;
    double left_x = 0.0, left_z = 0.0;
    double right_x = 0.0, right_z = 0.0;
    /// What the box carries vertically: floor plus side-wall friction [mg].
    double vertical() const { return floor_z + left_z + right_z; }
};

/// Force on grain c.i from contact c [mg] (Configuration sign convention).
inline void contact_force_on_i(const ContactState& c, double& fx, double& fz) {
    fx = -c.normal_force * c.nx - c.tangential_force * c.nz;
    fz = -c.normal_force * c.nz + c.tangential_force * c.nx;
}

inline WallForceSum sum_wall_forces(const Configuration& config) {
    WallForceSum s;
    for (const ContactState& c : config.contacts) {
        if (!is_wall(c.j)) continue;
        double fx, fz;
        contact_force_on_i(c, fx, fz);
        double* dst_x = c.j == kFloor ? &s.floor_x : (c.j == kLeftWall ? &s.left_x : &s.right_x);
        double* dst_z = c.j == kFloor ? &s.floor_z : (c.j == kLeftWall ? &s.left_z : &s.right_z);
        *dst_x += fx;
        *dst_z += fz;
    }
    return s;
}

/// Observed order of convergence: least-squares slope of log|error| against
/// log(dt). Errors must be non-zero.
inline double fitted_order(const std::vector<double>& dts, const std::vector<double>& errors) {
    const size_t n = dts.size();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t k = 0; k < n; ++k) {
        const double lx = std::log(dts[k]), ly = std::log(std::fabs(errors[k]));
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// The message with which `Pile(def)` refuses `def`, or "" if it accepts it.
inline std::string refusal_of(const PileDef& def) {
    try {
        Pile p(def);
    } catch (const InvalidParameter& e) {
        return e.what();
    }
    return "";
}

}  // namespace arches::testing
