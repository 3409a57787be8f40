// The fast path's scene (field_scene.h) without a window: a fresh pile's grains
// inside the container without overlap, the container kinematic and following its
// tap, the pile thrown up by the tap, a sleeping pile woken by its tap, a grain
// dragged through its stand-in disk, and the options' errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "arches/box_motion.h"
#include "arches/errors.h"
#include "field_scene.h"
#include "view_transform.h"

namespace {

using arches::viewer::FieldDef;
using arches::viewer::FieldScene;

FieldDef small_pile(double presettle) {
    FieldDef def;
    def.grains = 600;
    def.presettle_time = presettle;
    return def;
}

TEST(ViewerFieldScene, FreshPileIsInsideTheBoxWithoutOverlap) {
    const FieldScene scene(small_pile(0.0));
    ASSERT_EQ(scene.field().grain_count(), 600);
    EXPECT_NEAR(scene.box_width(), 12.39 * 600 / 512.0, 1e-12);  // the paper's depth kept
    const std::vector<float>& xz = scene.positions();
    double closest = 1e9;
    for (int i = 0; i < 600; ++i) {
        EXPECT_GE(xz[2 * i], 0.5f);
        EXPECT_LE(xz[2 * i], scene.box_width() - 0.5);
        EXPECT_GE(xz[2 * i + 1], 0.5f);
        for (int j = 0; j < i; ++j)
            closest = std::min<double>(closest, std::hypot(xz[2 * i] - xz[2 * j], xz[2 * i + 1] - xz[2 * j + 1]));
    }
    EXPECT_GE(closest, 1.0);  // no two grains overlap, far below max_overlap
    EXPECT_EQ(scene.field().stats().max_overlap, 0.0);
    EXPECT_EQ(scene.container()->GetType(), b2_kinematicBody);
    EXPECT_EQ(std::string(scene.path()), "field");
}

TEST(ViewerFieldScene, PresettledPileRestsWithinTheGamePresetsOverlap) {
    const FieldScene scene(small_pile(10.0));
    const auto stats = scene.field().stats();
    EXPECT_LT(stats.kinetic_energy / 600, 1e-2);  // [m g d] a grain
    EXPECT_LT(stats.max_overlap, scene.law().max_overlap);  // the game preset's guard, 0.25 d (measured 0.1)
    EXPECT_GT(stats.contacts, 2 * 600);
}

TEST(ViewerFieldScene, TheContainerFollowsItsTapAndLiftsThePile) {
    // Twin piles from the same start, one tapped: the settled pile still breathes
    // (its mean z swings by ~0.015 d over ~2 time units), so the tap's lift is read
    // against the untapped twin at the same time.
    FieldScene tapped(small_pile(10.0)), still(small_pile(10.0));
    const double t0 = tapped.time();
    tapped.tap(4.0);
    EXPECT_TRUE(tapped.tapping());
    const arches::BoxPulse pulse = arches::BoxPulse::tap(4.0, t0);
    while (tapped.time() < t0 + 0.5) {
        tapped.step(1);
        still.step(1);
        if (tapped.time() < pulse.end_time()) {  // float positions: 1e-5 d
            EXPECT_NEAR(tapped.container()->GetPosition().y, pulse.at(tapped.time()).z, 1e-4) << tapped.time();
        }
    }
    EXPECT_FALSE(tapped.tapping());
    EXPECT_NEAR(tapped.container()->GetPosition().y, 0.0, 1e-4);  // held at rest after the pulse
    EXPECT_EQ(still.container()->GetPosition().y, 0.0f);
    // A soft pile 37 d deep is not thrown up as a rigid block: the floor's kick of
    // A w = 0.4 sqrt(gd) travels up at ~28 d per time unit (game preset) while the
    // pulse lasts 0.32. Measured lift of the mean z at t0 + 0.5: +0.015 d.
    EXPECT_GT(tapped.counts().mean_z - still.counts().mean_z, 0.005);
}

// --sleep: the presettled pile falls asleep; a tap moves the container under it at
// up to A w = 0.4 sqrt(gd), 20 times the wake speed, so the grains on its floor and
// walls wake and pass the shock on, and the pile is lifted as the awake one is.
TEST(ViewerFieldScene, ASleepingPileWakesWhenItsContainerIsTapped) {
    FieldDef def = small_pile(10.0);
    def.sleep.enabled = true;
    FieldScene scene(def);
    for (int k = 0; k < 400 && scene.field().asleep_count() < 600; ++k) scene.step(100);
    ASSERT_EQ(scene.field().asleep_count(), 600);
    const double z0 = scene.counts().mean_z;
    const int64_t wakes = scene.field().wakes_total();
    const double t0 = scene.time();
    scene.tap(4.0);
    while (scene.time() < t0 + 0.5) scene.step(1);
    EXPECT_GT(scene.field().wakes_total() - wakes, 300);  // at least half the pile
    EXPECT_GT(scene.counts().mean_z - z0, 0.005);          // the awake pile's lift (test above): +0.015 d
}

// The draw: one round point a grain and pass (a rim pass when the disks are 3 px
// wide or more, then the fills), and the arch segments and force lines of the
// configuration only when the options ask: each is a quad of 6 vertices.
TEST(ViewerFieldScene, GrainsAreRoundPointsAndTheOverlaysAreDrawnWhenAsked) {
    FieldScene scene(small_pile(10.0));
    const arches::viewer::WorldToScreen view = arches::viewer::make_transform(
        ImVec2(0.0f, 0.0f), ImVec2(400.0f, 800.0f), scene.extent(), arches::viewer::Camera{});
    ASSERT_GE(0.5 * view.pixels_per_length(), 3.0);  // rims drawn
    arches::viewer::ViewOptions o;
    arches::viewer::ColourScale scale;
    o.show_arches = o.show_forces = false;
    arches::viewer::TriangleBatch plain, overlays;
    scene.draw(plain, view, 0.0, o, scale);
    EXPECT_EQ(plain.points(), 2u * 600u);
    o.show_arches = o.show_forces = true;
    scene.draw(overlays, view, 0.0, o, scale);
    EXPECT_EQ(overlays.points(), 2u * 600u);
    // A settled pile of 600 has ~1400 contacts carrying force: hundreds of force lines
    // at least (lines thinner than 0.3 px are skipped), each 6 vertices.
    EXPECT_GT(overlays.vertices(), plain.vertices() + 6u * 300u);
}

TEST(ViewerFieldScene, AGrainIsDraggedThroughItsStandInDisk) {
    FieldScene scene(small_pile(5.0));
    const std::vector<float> xz = scene.positions();
    int top = 0;
    for (int i = 0; i < 600; ++i)
        if (xz[2 * i + 1] > xz[2 * top + 1]) top = i;
    const b2Vec2 grabbed(xz[2 * top], xz[2 * top + 1]);
    ASSERT_TRUE(scene.grab(grabbed));
    EXPECT_TRUE(scene.dragging());
    EXPECT_EQ(scene.field().grain_count(), 599);  // the grain is a b2Body while held
    const b2Vec2 goal(grabbed.x, grabbed.y + 4.0f);
    scene.drag_to(goal);
    for (int k = 0; k < 40; ++k) scene.step(25);  // 9 time units
    scene.release();
    EXPECT_FALSE(scene.dragging());
    ASSERT_EQ(scene.field().grain_count(), 600);  // back in the field, at the end of the list
    const arches::GrainState g = scene.field().grain(599);
    EXPECT_NEAR(g.x, goal.x, 0.3);
    EXPECT_NEAR(g.z, goal.y, 0.3);
    EXPECT_FALSE(scene.grab(b2Vec2(-5.0f, -5.0f)));  // nothing there
}

// A loaded frame of two sizes (FieldDef::start, the viewer's --load): each grain is
// drawn and grabbed at its own size, and a dragged large grain goes back into the
// field with its diameter and mass.
TEST(ViewerFieldScene, ALoadedFrameOfTwoSizesIsDrawnAndDraggedAtEachGrainsSize) {
    auto frame = std::make_shared<arches::Configuration>();
    frame->box_width = 10.0;
    frame->grains = {{3.0, 0.5, 0.0, 0.0, 0.0, 0.0}, {6.0, 0.7, 0.0, 0.0, 0.0, 0.0}};
    frame->diameters = {1.0, 1.4};
    frame->masses = {1.0, 1.96};  // by area
    FieldDef def;
    def.start = frame;
    def.presettle_time = 0.0;
    FieldScene scene(def);
    std::vector<float> d(2);
    scene.field().fill_diameters(d.data());
    EXPECT_FLOAT_EQ(d[1], 1.4f);
    // 0.6 d from the large grain's centre: inside it (r = 0.7), outside a grain of d.
    ASSERT_TRUE(scene.grab(b2Vec2(6.6f, 0.7f)));
    for (int k = 0; k < 4; ++k) scene.step(25);
    scene.release();
    ASSERT_EQ(scene.field().grain_count(), 2);
    scene.field().fill_diameters(d.data());
    EXPECT_FLOAT_EQ(d[1], 1.4f);  // it went back as itself (at the end of the list)
    EXPECT_DOUBLE_EQ(scene.field().grain_mass(1), 1.96);
}

// A run's frame names the paper's floor and walls: loaded (--load), a grain resting in
// the corner keeps its floor and wall contacts with their springs, now against the
// container's edges in their place (GrainField::add_configuration).
TEST(ViewerFieldScene, ALoadedFramesWallContactsKeepTheirSprings) {
    auto frame = std::make_shared<arches::Configuration>();
    frame->box_width = 10.0;
    frame->box_z = 2.0;  // the floor put at z = 0
    const double ov = 1e-4;
    frame->grains = {{0.5 - ov, 2.5 - ov, 0.0, 0.0, 0.0, 0.0}};
    // i, j, normal (grain -> wall), point, overlap, zeta, F_n, F_t, sliding, formed step and order
    frame->contacts = {{0, arches::kFloor, 0.0, -1.0, 0.5 - ov, 2.0 - ov / 2, ov, 2e-3, 1.0, 0.2, false, 5, 0},
                       {0, arches::kLeftWall, -1.0, 0.0, -ov / 2, 2.5 - ov, ov, -1e-3, 1.0, -0.1, false, 7, 1}};
    FieldDef def;
    def.start = frame;
    def.presettle_time = 0.0;
    const FieldScene scene(def);
    const std::vector<arches::box2d::BodyContact> c = scene.field().body_contacts();
    ASSERT_EQ(c.size(), 2u);
    for (const arches::box2d::BodyContact& k : c) {
        const bool floor = k.formed_order == 0;
        EXPECT_EQ(k.zeta, floor ? 2e-3 : -1e-3);
        EXPECT_NEAR(k.overlap, ov, 1e-6);  // float positions of the container's edges
        EXPECT_NEAR(floor ? k.nz : k.nx, -1.0, 1e-9);
    }
}

TEST(ViewerFieldScene, OptionsOutOfRangeNameTheOption) {
    FieldDef def = small_pile(0.0);
    def.grains = 0;
    try {
        FieldScene scene(def);
        FAIL() << "N = 0 accepted";
    } catch (const arches::InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "--grains");
    }
    def = small_pile(0.0);
    def.box_width = 2.0;
    EXPECT_THROW(FieldScene{def}, arches::InvalidParameter);
    def = small_pile(-1.0);
    EXPECT_THROW(FieldScene{def}, arches::InvalidParameter);
}

}  // namespace
