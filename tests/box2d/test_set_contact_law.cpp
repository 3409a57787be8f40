// GranularPile::set_contact_law: a live pile switched from the paper's law to the
// soft preset (as the viewer's preset sliders do) keeps its contacts, its time and
// its box pulse, settles to the new law's overlap, and refuses a bad law unchanged.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "arches/box2d/granular_pile.h"
#include "arches/box2d/presets.h"
#include "arches/box_motion.h"
#include "arches/configuration.h"
#include "arches/errors.h"

namespace {

using arches::box2d::GranularDef;
using arches::box2d::GranularPile;

// One grain resting on the paper's floor at the paper law's overlap m g / k_n.
struct RestingGrain {
    b2World world{b2Vec2(0.0f, -1.0f)};
    GranularPile pile{&world, arches::box2d::paper_preset()};
    b2Body* box = nullptr;
    RestingGrain() {
        box = pile.add_box({});
        pile.add_grain({6.0, 0.5 - 1.0 / pile.def().contact_law.normal_stiffness});
    }
    double overlap() const { return 0.5 - pile.grain_body(0)->GetPosition().y; }  // [d]
};

TEST(SetContactLaw, SwitchKeepsTimeAndContactAndSettlesToTheNewOverlap) {
    RestingGrain r;
    r.pile.step(1000);  // 0.1 time units of the paper's dt = 1e-4
    ASSERT_EQ(r.pile.stats().contacts, 1);
    const GranularDef soft = arches::box2d::soft_preset();
    r.pile.set_contact_law(soft);
    EXPECT_EQ(r.pile.def().time_step, soft.time_step);
    EXPECT_EQ(r.pile.def().contact_law.normal_stiffness, soft.contact_law.normal_stiffness);
    EXPECT_EQ(r.pile.def().max_overlap, soft.max_overlap);
    EXPECT_NEAR(r.pile.time(), 0.1, 1e-12);  // not 1000 steps of the new dt
    r.pile.step(5000);                       // 5 time units of dt = 1e-3: at rest
    EXPECT_NEAR(r.pile.time(), 5.1, 1e-12);
    EXPECT_EQ(r.pile.step_count(), 6000);
    // The floor contact lived through the switch: one birth, still touching.
    EXPECT_EQ(r.pile.stats().births_total, 1);
    EXPECT_EQ(r.pile.stats().contacts, 1);
    // k_n xi = m g with the soft k_n (~970 mg/d): xi ~ 1e-3 d, 100x the paper's; float
    // spacing at z = 0.5 is 6e-8 d, so 1e-3 relative is far above rounding.
    const double xi = 1.0 / soft.contact_law.normal_stiffness;
    EXPECT_NEAR(r.overlap(), xi, 1e-3 * xi);
}

TEST(SetContactLaw, TapInProgressGoesOnSmoothly) {
    RestingGrain r;
    const arches::BoxPulse pulse = arches::BoxPulse::tap(2.0, r.pile.time());
    r.pile.set_box_pulse(pulse);
    r.pile.step(1000);  // t = 0.1 into a tap of ~1.6
    const double before = r.box->GetPosition().y;
    ASSERT_NEAR(before, pulse.at(0.1).z, 1e-6);
    r.pile.set_contact_law(arches::box2d::soft_preset());
    r.pile.step(1);  // t = 0.101: the box moves by v dt, it does not jump to z(1.001)
    EXPECT_NEAR(r.box->GetPosition().y, pulse.at(0.101).z, 1e-6);
    EXPECT_LT(std::fabs(r.box->GetPosition().y - before), 1e-2);
}

TEST(SetContactLaw, LoadedConfigurationKeepsItsTimeUnderAnotherDt) {
    RestingGrain paper;
    paper.pile.step(1000);  // t = 0.1 at dt = 1e-4
    const arches::Configuration saved = paper.pile.configuration();
    b2World world(b2Vec2(0.0f, -1.0f));
    GranularPile soft(&world, arches::box2d::soft_preset());
    soft.add_box({});
    soft.add_configuration(saved);
    EXPECT_EQ(soft.step_count(), 1000);
    EXPECT_NEAR(soft.time(), 0.1, 1e-12);  // not 1000 soft steps of 1e-3
    soft.step(10);
    EXPECT_NEAR(soft.time(), 0.11, 1e-12);
}

void expect_refused(GranularPile& pile, const GranularDef& law, const std::string& parameter) {
    const GranularDef before = pile.def();
    try {
        pile.set_contact_law(law);
        ADD_FAILURE() << parameter << " accepted";
    } catch (const arches::InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), parameter) << e.what();
    }
    EXPECT_EQ(pile.def().time_step, before.time_step);
    EXPECT_EQ(pile.def().contact_law.normal_stiffness, before.contact_law.normal_stiffness);
}

TEST(SetContactLaw, BadLawIsRefusedAndChangesNothing) {
    RestingGrain r;
    r.pile.step(10);
    GranularDef heavier = arches::box2d::soft_preset();
    heavier.grain_mass = 2.0;
    expect_refused(r.pile, heavier, "set_contact_law grain_mass");
    GranularDef wider = arches::box2d::soft_preset();
    wider.grain_diameter = 2.0;
    expect_refused(r.pile, wider, "set_contact_law grain_diameter");
    GranularDef paper_at_soft_dt = arches::box2d::paper_preset();
    paper_at_soft_dt.time_step = 1e-3;  // 9.5 steps per contact: below the 10 required
    expect_refused(r.pile, paper_at_soft_dt, "time_step");
    r.pile.step(10);  // still the paper's pile
    EXPECT_NEAR(r.pile.time(), 20 * 1e-4, 1e-15);
}

}  // namespace
