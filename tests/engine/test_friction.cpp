// Coulomb friction and the tangential spring, on the floor and on a side wall.
//
// A disk (I = m d^2/8 = m R^2/2) on a plane inclined by theta (here: gravity tilted,
// g = (sin theta, -cos theta) relative to the floor) rolls without slip when the
// friction it needs, F = (1/3) m g sin theta, is below the cap mu m g cos theta, i.e.
// tan theta < 3 mu, and then accelerates at a = (2/3) g sin theta. Above, it slides
// with a = g (sin theta - mu cos theta) while its spin grows at mu m g cos theta R / I.
//
// Both are steady states of the contact: the overlap settles at xi = m g cos/k_n, the
// tangential spring at a constant zeta with v_t = 0 (rolling) or at the cap (sliding).
// Velocity Verlet is exact for constant forces, so once the contact transients have
// decayed the accelerations must be exact to rounding. Slowest transient: the
// tangential mode of the wall contact, s^2 + 2 beta_t s + omega_t^2 = 0 with effective
// mass m/3, beta_t = 3 gamma_s / (2 m) = 300, omega_t^2 = 3 k_s / m = 85714, slow root
// s = -234.5: e^{-234.5 t} < 1e-50 after t = 0.5. The normal mode decays at
// beta_n = 150 (e^{-75}). Rolling therefore holds to rounding: the acceleration is
// measured over one time unit from velocities of size ~1, so 1e-9 relative is
// generous.
#include <gtest/gtest.h>

#include <cmath>

#include "pile_fixture.h"

using namespace arches;
using arches::testing::PileContext;

namespace {

// The inclined plane is the floor, or the left wall with gravity pushing into it.
enum class Surface { Floor, LeftWall };

// Along-surface coordinate u (downhill positive) and normal distance w of the centre.
struct Frame {
    Surface surface;
    double u0;  // where u = 0 lies along the surface [d]
    // Grain centre for (u, w).
    double x(double u, double w) const { return surface == Surface::Floor ? u0 + u : w; }
    double z(double u, double w) const { return surface == Surface::Floor ? w : u0 - u; }
    double du_of(const GrainState& g) const { return surface == Surface::Floor ? g.vx : -g.vz; }
};

PileDef inclined(Surface surface, double theta) {
    PileDef def;
    def.box_width = 200.0;  // room to roll on the floor without reaching the far wall
    if (surface == Surface::Floor) {
        def.gravity_x = std::sin(theta);
        def.gravity_z = -std::cos(theta);
    } else {  // into the left wall (-x), downhill along -z
        def.gravity_x = -std::cos(theta);
        def.gravity_z = -std::sin(theta);
    }
    return def;
}

Frame frame_of(Surface surface) { return {surface, surface == Surface::Floor ? 2.0 : 150.0}; }

struct Motion {
    double acceleration;     // along the surface [g]
    double spin_rate;        // d omega / dt [g/d]
    double slip_velocity;    // v_t at the end [sqrt(gd)]
    bool sliding;            // at the Coulomb cap at the end
    double normal_force;     // [mg]
};

// Releases a disk touching the surface at rest; measures between t = 0.5 and 1.5.
Motion measure_motion(Surface surface, double theta) {
    const PileDef def = inclined(surface, theta);
    const Frame f = frame_of(surface);
    const double R = 0.5 * def.grain_diameter;
    PileContext ctx(def);
    ctx.add(f.x(0.0, R), f.z(0.0, R));
    ctx.run_for(0.5);
    const GrainState a = ctx.pile().grain(0);
    ctx.run_for(1.0);
    const GrainState b = ctx.pile().grain(0);
    Motion m;
    m.acceleration = (f.du_of(b) - f.du_of(a)) / 1.0;
    m.spin_rate = (b.omega - a.omega) / 1.0;
    m.slip_velocity = f.du_of(b) + R * b.omega;  // v_t of the contact in both frames
    const auto contacts = ctx.pile().contacts_in_formation_order(0);
    EXPECT_EQ(contacts.size(), 1u);
    m.sliding = !contacts.empty() && contacts[0].sliding;
    m.normal_force = contacts.empty() ? 0.0 : contacts[0].normal_force;
    return m;
}

}  // namespace

TEST(Friction, DiskRollsBelowTheCoulombAngle) {
    const double mu = PileDef{}.contact_law.friction;
    for (Surface s : {Surface::Floor, Surface::LeftWall}) {
        for (double theta : {0.2, 0.6, 0.95 * std::atan(3.0 * mu)}) {
            SCOPED_TRACE((s == Surface::Floor ? "floor, theta = " : "left wall, theta = ") + std::to_string(theta));
            const Motion m = measure_motion(s, theta);
            const double a = 2.0 / 3.0 * std::sin(theta);
            EXPECT_NEAR(m.acceleration, a, 1e-9 * a);
            // Rolling without slip: spin rate = -a / R, contact below the cap, v_t = 0.
            EXPECT_NEAR(m.spin_rate, -2.0 * a, 1e-9 * a);
            EXPECT_FALSE(m.sliding);
            EXPECT_NEAR(m.slip_velocity, 0.0, 1e-9);
            EXPECT_NEAR(m.normal_force, std::cos(theta), 1e-9);
        }
    }
}

TEST(Friction, DiskSlidesAboveTheCoulombAngle) {
    const double mu = PileDef{}.contact_law.friction;
    for (Surface s : {Surface::Floor, Surface::LeftWall}) {
        for (double theta : {1.05 * std::atan(3.0 * mu), 1.2, 1.4}) {
            SCOPED_TRACE((s == Surface::Floor ? "floor, theta = " : "left wall, theta = ") + std::to_string(theta));
            const Motion m = measure_motion(s, theta);
            const double a = std::sin(theta) - mu * std::cos(theta);
            EXPECT_NEAR(m.acceleration, a, 1e-9);
            // Spin: torque -R mu m g cos over I = m R^2 / 2 gives -2 mu g cos / R = -4 mu cos.
            EXPECT_NEAR(m.spin_rate, -4.0 * mu * std::cos(theta), 1e-9);
            EXPECT_TRUE(m.sliding);
            EXPECT_GT(m.slip_velocity, 0.0);
            EXPECT_NEAR(m.normal_force, std::cos(theta), 1e-9);
        }
    }
}

// Three disks: two side by side on the surface (placed just touching), one resting on
// both (a "pyramid"). The top disk pushes the lower two apart (0.29 mg outward each
// without friction); only friction at the surface and at the top contacts, in a
// torque-balanced pair, holds them. The classic three-cylinder result needs
// mu >= 2 - sqrt(3) = 0.27 there, so with mu = 0.5 every contact must stick: no contact
// at the Coulomb cap, no creep once the contact transients have decayed, and every
// disk within its elastic deflection of where it was placed. With mu = 0 the same
// pyramid collapses, which shows the test can fail.
//
// Under a tilt the pyramid is NOT stuck: with the lower disks apart it can roll as a
// gear train (lower disks spinning one way, the top disk the other, no contact
// slipping) at the single-disk rate (2/3) g sin theta; see PyramidRollsAsAGearTrain.
// Blocked by a wall at the downhill end it sticks again (PyramidInACornerHoldsUnderATilt).
struct Pyramid {
    double u[3], w[3];  // placement in the surface frame
};
Pyramid place_pyramid(PileContext& ctx, const Frame& f) {
    const double R = 0.5 * ctx.def().grain_diameter;
    Pyramid p{{-R, R, 0.0}, {R, R, R + std::sqrt(3.0) * R}};
    for (int k = 0; k < 3; ++k) ctx.add(f.x(p.u[k], p.w[k]), f.z(p.u[k], p.w[k]));
    return p;
}

TEST(Friction, StuckPyramidHoldsBelowTheCoulombCap) {
    for (Surface s : {Surface::Floor, Surface::LeftWall}) {
        SCOPED_TRACE(s == Surface::Floor ? "floor" : "left wall");
        const PileDef def = inclined(s, 0.0);
        const Frame f = frame_of(s);
        PileContext ctx(def);
        const Pyramid p = place_pyramid(ctx, f);
        ctx.run_for(1.0);  // transients decay like e^{-234 t} (see the top of the file)
        GrainState held[3];
        for (int k = 0; k < 3; ++k) held[k] = ctx.pile().grain(k);
        for (int check = 0; check < 40; ++check) {
            ctx.run_for(0.1);
            const PileStats st = ctx.pile().stats();
            // 2 on the surface, 2 to the top disk; the lower disks are pushed apart
            // elastically by the top one and no longer touch.
            ASSERT_EQ(st.contacts, 4);
            EXPECT_EQ(st.sliding_contacts, 0) << "at t = " << ctx.pile().time();
        }
        // The static solution (3 equal disks, lower ones apart): surface contacts carry
        // N = 3/2 mg, the top contacts N = mg/2, and all four the same friction
        // F = (2 - sqrt 3)/2 mg = 0.134 mg (torque balance of a lower disk makes its two
        // frictions equal; the top contacts sit exactly at tan 15 deg = F/N = 0.268).
        // The surface normal forces are exact by symmetry and vertical balance; the
        // rest shift with the contact angles, which the overlaps (~2e-5 d) tilt by
        // O(2e-5) rad, so 5e-5 mg (measured: F off by 1.7e-6 mg).
        const double F = (2.0 - std::sqrt(3.0)) / 2.0;
        for (const ContactState& c : ctx.pile().configuration().contacts) {
            const bool surface = is_wall(c.j);
            EXPECT_NEAR(c.normal_force, surface ? 1.5 : 0.5, surface ? 1e-9 : 5e-5) << c.i << "-" << c.j;
            EXPECT_NEAR(std::fabs(c.tangential_force), F, 5e-5) << c.i << "-" << c.j;
        }
        // Displacement from the placement: a lower disk moves by its surface contact's
        // deflection, at most N/k_n + F/k_s = 1.97e-5 d; the top one adds its own
        // contact's, at most 2.94e-5 d in all (measured 1.53e-5 and 2.25e-5). Without
        // friction the lower disks slide apart by ~1 d (FrictionlessPyramidCollapses).
        const ContactLawDef& law = def.contact_law;
        const double elastic = 2.0 / law.normal_stiffness + 2.0 * F / law.tangential_stiffness;
        for (int k = 0; k < 3; ++k) {
            const GrainState g = ctx.pile().grain(k);
            EXPECT_LT(std::hypot(g.x - f.x(p.u[k], p.w[k]), g.z - f.z(p.u[k], p.w[k])), elastic) << "disk " << k;
            // Stuck, not creeping: between t = 1 and t = 5 a disk moves less than
            // 1e-12 d. A residual force of 1e-10 mg (the rounding floor of k_n times
            // position ulps) would move it (1e-10/2) 4^2 = 8e-10 d, so creep would show.
            EXPECT_LT(std::hypot(g.x - held[k].x, g.z - held[k].z), 1e-12) << "disk " << k;
        }
    }
}

TEST(Friction, FrictionlessPyramidCollapses) {
    PileDef def = inclined(Surface::Floor, 0.0);
    def.contact_law.friction = 0.0;
    PileContext ctx(def);
    const Frame f = frame_of(Surface::Floor);
    place_pyramid(ctx, f);
    ctx.run_for(2.0);
    // The top disk falls between the lower ones: it drops by more than 0.1 d (it ends
    // on the floor, 0.87 d lower, once they have spread by a diameter).
    EXPECT_LT(ctx.pile().grain(2).z, 0.5 + std::sqrt(3.0) * 0.5 - 0.1);
}

TEST(Friction, PyramidRollsAsAGearTrain) {
    const double theta = 0.1;
    const PileDef def = inclined(Surface::Floor, theta);
    PileContext ctx(def);
    place_pyramid(ctx, frame_of(Surface::Floor));
    ctx.run_for(1.0);
    GrainState a[3], b[3];
    for (int k = 0; k < 3; ++k) a[k] = ctx.pile().grain(k);
    ctx.run_for(1.0);
    for (int k = 0; k < 3; ++k) b[k] = ctx.pile().grain(k);
    EXPECT_EQ(ctx.pile().stats().sliding_contacts, 0);
    // Energy: 3 m v^2/2 + 3 (m R^2/2) (v/R)^2 / 2 = (9/4) m v^2 against 3 m g sin theta
    // per unit length: a = (2/3) g sin theta for every disk. Transients have decayed
    // (rates of 150-234 per time unit), so the rate is exact to 1e-6 relative
    // (the contact forces still oscillate at ~1e-7 mg from the start-up).
    const double rate = 2.0 / 3.0 * std::sin(theta);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b[k].vx - a[k].vx, rate, 1e-6 * rate) << "disk " << k;
        // Lower disks spin clockwise (rolling), the top one counter-clockwise at the
        // same rate: no slip at the top contacts, v_t = R (w_i + w_j) = 0.
        const double spin = k < 2 ? -2.0 * rate : 2.0 * rate;
        EXPECT_NEAR(b[k].omega - a[k].omega, spin, 1e-6 * rate) << "disk " << k;
    }
}

// The tilted pyramid sticks once the gear train is blocked: push it into the corner,
// the downhill lower disk against the wall at the end of the slope (the right wall
// for the floor, the floor for the left wall). Every contact, the end wall's included,
// must then hold below the Coulomb cap (measured |F_t| <= 0.51 mu |F_n|), with no creep.
TEST(Friction, PyramidInACornerHoldsUnderATilt) {
    for (Surface s : {Surface::Floor, Surface::LeftWall}) {
        for (double theta : {0.05, 0.1}) {
            SCOPED_TRACE((s == Surface::Floor ? "floor, theta = " : "left wall, theta = ") + std::to_string(theta));
            const PileDef def = inclined(s, theta);
            const Frame f = frame_of(s);
            const double R = 0.5 * def.grain_diameter, mu = def.contact_law.friction;
            // Where the slope ends, in the along-surface coordinate u.
            const double u_end = s == Surface::Floor ? def.box_width - f.u0 : f.u0;
            const double u[3] = {u_end - 3.0 * R, u_end - R, u_end - 2.0 * R};
            const double w[3] = {R, R, R + std::sqrt(3.0) * R};
            PileContext ctx(def);
            for (int k = 0; k < 3; ++k) ctx.add(f.x(u[k], w[k]), f.z(u[k], w[k]));
            ctx.run_for(1.0);  // contact transients decay like e^{-234 t}
            GrainState held[3];
            for (int k = 0; k < 3; ++k) held[k] = ctx.pile().grain(k);
            for (int check = 0; check < 40; ++check) {
                ctx.run_for(0.1);
                EXPECT_EQ(ctx.pile().stats().sliding_contacts, 0) << "at t = " << ctx.pile().time();
            }
            const Configuration c = ctx.pile().configuration();
            bool end_wall_touched = false;
            for (const ContactState& k : c.contacts) {
                EXPECT_LT(std::fabs(k.tangential_force), mu * std::fabs(k.normal_force)) << k.i << "-" << k.j;
                end_wall_touched |= k.j == (s == Surface::Floor ? kRightWall : kFloor);
            }
            EXPECT_TRUE(end_wall_touched);
            // Elastic bound as in StuckPyramidHoldsBelowTheCoulombCap, with loads not
            // known in closed form: two contacts in series, each at most the whole
            // weight 3 mg normally and its cap 3 mu mg tangentially: 1.65e-4 d
            // (measured 1.4-2.4e-5 d). Rolling as a gear train it would have gone
            // (1/3) sin(theta) 5^2 = 0.42 d at theta = 0.05.
            const ContactLawDef& law = def.contact_law;
            const double elastic = 2.0 * (3.0 / law.normal_stiffness + 3.0 * mu / law.tangential_stiffness);
            for (int k = 0; k < 3; ++k) {
                const GrainState g = ctx.pile().grain(k);
                EXPECT_LT(std::hypot(g.x - f.x(u[k], w[k]), g.z - f.z(u[k], w[k])), elastic) << "disk " << k;
                EXPECT_LT(std::hypot(g.x - held[k].x, g.z - held[k].z), 1e-12) << "disk " << k;
            }
        }
    }
}
