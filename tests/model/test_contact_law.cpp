// The contact law as a pure function: no engine, no Box2D.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "arches/contact_law.h"
#include "arches/errors.h"

using namespace arches;

TEST(ContactLaw, NormalForceIsSpringPlusDashpot) {
    ContactLawDef law;
    // xi = 1e-4 d, approaching at 0.01 sqrt(gd): F_n = 1e5*1e-4 + 300*0.01 = 13 mg.
    const ContactForces f = evaluate_contact(law, {1e-4, -0.01, 0.0}, 0.0, 1e-4);
    EXPECT_NEAR(f.normal, 13.0, 1e-12);
    EXPECT_EQ(f.tangential, 0.0);
}

TEST(ContactLaw, NoTensionClampsAttractiveForce) {
    ContactLawDef law;
    const ContactKinematics k{1e-6, 0.1, 0.0};  // separating fast: 0.1 - 30 < 0
    EXPECT_LT(evaluate_contact(law, k, 0.0, 1e-4).normal, 0.0);
    law.normal = NormalLaw::LinearDashpotNoTension;
    EXPECT_EQ(evaluate_contact(law, k, 0.0, 1e-4).normal, 0.0);
}

TEST(ContactLaw, StickBelowTheCapIsSpringPlusDashpot) {
    ContactLawDef law;
    const double dt = 1e-4, vt = 1e-3, zeta0 = 1e-6;
    const ContactForces f = evaluate_contact(law, {1e-3, 0.0, vt}, zeta0, dt);  // F_n = 100 mg, cap 50
    const double zeta = zeta0 + vt * dt;
    EXPECT_DOUBLE_EQ(f.zeta, zeta);
    EXPECT_NEAR(f.tangential, -law.tangential_stiffness * zeta - law.tangential_damping * vt, 1e-12);
    EXPECT_FALSE(f.sliding);
}

TEST(ContactLaw, TruncatedVariantsHoldTheSpringAtTheCap) {
    ContactLawDef law;
    const double dt = 1e-4, vt = 0.5, zeta0 = 3e-3;  // k_s zeta ~ 87 mg, F_s ~ -187 mg, cap 50 mg
    for (TangentialLaw t : {TangentialLaw::TruncatedSpring, TangentialLaw::TruncatedSpringDashpot}) {
        law.tangential = t;
        const ContactForces f = evaluate_contact(law, {1e-3, 0.0, vt}, zeta0, dt);
        EXPECT_TRUE(f.sliding);
        EXPECT_NEAR(f.tangential, -50.0, 1e-12);
        if (t == TangentialLaw::TruncatedSpring)
            EXPECT_NEAR(law.tangential_stiffness * f.zeta, 50.0, 1e-9);
        else
            EXPECT_NEAR(law.tangential_stiffness * f.zeta + law.tangential_damping * vt, 50.0, 1e-9);
    }
}

TEST(ContactLaw, UntruncatedVariantsKeepIntegratingZeta) {
    ContactLawDef law;
    const double dt = 1e-4, vt = 0.5, zeta0 = 1e-3;
    for (TangentialLaw t : {TangentialLaw::PaperLiteral, TangentialLaw::UntruncatedSignFs}) {
        law.tangential = t;
        const ContactForces f = evaluate_contact(law, {1e-3, 0.0, vt}, zeta0, dt);
        EXPECT_DOUBLE_EQ(f.zeta, zeta0 + vt * dt);
        EXPECT_NEAR(std::fabs(f.tangential), 50.0, 1e-12);
    }
}

TEST(ContactLaw, PaperLiteralUsesTheSignOfZeta) {
    // Spring stretched one way (zeta > 0) while the dashpot dominates the other way:
    // F_s = -k_s zeta - gamma_s v_t > 0, yet the literal law pushes along -sign(zeta).
    ContactLawDef law;
    law.tangential = TangentialLaw::PaperLiteral;
    const double zeta0 = 1e-6, vt = -0.01;  // zeta after step = 1e-6 - 1e-6 = 0 -> use dt smaller
    const ContactForces f = evaluate_contact(law, {1e-3, 0.0, vt}, zeta0, 1e-5);
    ASSERT_GT(f.zeta, 0.0);
    const double fs = -law.tangential_stiffness * f.zeta - law.tangential_damping * vt;
    ASSERT_GT(fs, 0.0);
    EXPECT_NEAR(f.tangential, -std::fabs(fs), 1e-12);
    law.tangential = TangentialLaw::UntruncatedSignFs;
    EXPECT_NEAR(evaluate_contact(law, {1e-3, 0.0, vt}, zeta0, 1e-5).tangential, fs, 1e-12);
}

// The branch-free sign must be the ternary it replaces, bit for bit (the pinned state
// hashes depend on it): also for signed zeros, infinities and NaN.
TEST(ContactLaw, BranchFreeSignIsTheTernaryBitForBit) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const double signs[] = {0.0, -0.0, 1e-310, -1e-310, 2.5, -2.5, inf, -inf, nan};
    const double magnitudes[] = {0.0, 1e-310, 1.5, inf};
    for (const double s : signs) {
        for (const double m : magnitudes) {
            const double expected = s >= 0.0 ? m : -m;
            const double got = detail::with_sign_of(m, s);
            EXPECT_EQ(0, std::memcmp(&expected, &got, sizeof got)) << "m = " << m << ", s = " << s;
        }
    }
}

TEST(ContactLaw, NamesRoundTripThroughTheTable) {
    for (const auto& row : normal_law_table()) EXPECT_EQ(to_string(normal_law_from_string(row.name)), row.name);
    for (const auto& row : tangential_law_table()) EXPECT_EQ(to_string(tangential_law_from_string(row.name)), row.name);
    try {
        tangential_law_from_string("coulomb", "/contact_law/tangential_law");
        FAIL();
    } catch (const InvalidParameter& e) {
        EXPECT_NE(std::string(e.what()).find("/contact_law/tangential_law"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("\"coulomb\""), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("truncated_spring_dashpot"), std::string::npos);
    }
}

TEST(ContactLaw, AnalyticHeadOnMatchesThePaperNumbers) {
    ContactLawDef law;
    // Notes section 1: disk-disk e = 0.058, ~95 steps; disk-wall e = 0.18, ~113 steps.
    const HeadOnCollision dd = analytic_head_on(law, 0.5), dw = analytic_head_on(law, 1.0);
    EXPECT_NEAR(dd.restitution, 0.0584, 5e-4);
    EXPECT_NEAR(dd.duration / 1e-4, 94.7, 0.5);
    EXPECT_NEAR(dw.restitution, 0.184, 1e-3);
    EXPECT_NEAR(dw.duration / 1e-4, 112.8, 0.5);
    // Clamping tension raises the wall restitution to ~0.31 (notes section 2.2).
    law.normal = NormalLaw::LinearDashpotNoTension;
    EXPECT_NEAR(analytic_head_on(law, 1.0).restitution, 0.31, 0.01);
}

TEST(ContactLaw, ValidationNamesTheParameter) {
    ContactLawDef law;
    law.friction = -0.1;
    try {
        validate(law);
        FAIL();
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "friction");
    }
    law = {};
    law.normal_damping = NAN;
    EXPECT_THROW(validate(law), InvalidParameter);
}
