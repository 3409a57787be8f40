// The viewer's world-to-screen transform (view_transform.h): the fit, zoom about the
// cursor, pan and reset, checked as the mouse would drive them.
#include <gtest/gtest.h>

#include "view_transform.h"

namespace {

using arches::viewer::Camera;
using arches::viewer::make_transform;
using arches::viewer::WorldPoint;
using arches::viewer::WorldRect;

const ImVec2 kLo(320.0f, 10.0f), kHi(1190.0f, 790.0f);  // the viewer's pile rectangle at 1200 x 800
const WorldRect kFit{-0.5, 20.5, -0.5, 4.0};              // a box of L = 20

TEST(ViewTransform, FitShowsTheRectangleCentredAndWidthLimited) {
    const auto view = make_transform(kLo, kHi, kFit, Camera{});
    EXPECT_NEAR(view.pixels_per_length(), 870.0 / 21.0, 1e-12);
    const ImVec2 centre = view.to_screen(10.0, 1.75);
    EXPECT_NEAR(centre.x, 755.0f, 1e-3f);
    EXPECT_NEAR(centre.y, 400.0f, 1e-3f);
    EXPECT_LT(view.to_screen(0.0, 3.0).y, view.to_screen(0.0, 1.0).y);  // z up is y down
    const WorldPoint back = view.to_world(view.to_screen(3.25, 1.5));
    EXPECT_NEAR(back.x, 3.25, 1e-4);
    EXPECT_NEAR(back.z, 1.5, 1e-4);
}

TEST(ViewTransform, ZoomKeepsThePointUnderTheCursor) {
    Camera camera;
    const ImVec2 cursor(1000.0f, 450.0f);
    auto view = make_transform(kLo, kHi, kFit, camera);
    const WorldPoint under = view.to_world(cursor);
    for (double factor : {1.15, 1.15, 2.0, 0.5, 1.0 / 1.15}) {
        arches::viewer::zoom_about(camera, view, kLo, kHi, cursor, factor);
        view = make_transform(kLo, kHi, kFit, camera);
        const WorldPoint now = view.to_world(cursor);
        EXPECT_NEAR(now.x, under.x, 1e-4);
        EXPECT_NEAR(now.z, under.z, 1e-4);
    }
    EXPECT_NEAR(camera.zoom, 1.15 * 2.0 * 0.5, 1e-12);
    EXPECT_NEAR(view.pixels_per_length(), camera.zoom * 870.0 / 21.0, 1e-9);
}

TEST(ViewTransform, PanMovesTheWorldWithTheMouseAndResetRestoresTheFit) {
    Camera camera;
    camera.zoom = 3.0;
    auto view = make_transform(kLo, kHi, kFit, camera);
    const ImVec2 grab(700.0f, 300.0f), delta(40.0f, -25.0f);
    const WorldPoint held = view.to_world(grab);
    arches::viewer::pan(camera, view, kLo, kHi, delta);
    view = make_transform(kLo, kHi, kFit, camera);
    const WorldPoint now = view.to_world(ImVec2(grab.x + delta.x, grab.y + delta.y));
    EXPECT_NEAR(now.x, held.x, 1e-4);
    EXPECT_NEAR(now.z, held.z, 1e-4);
    camera.reset();
    EXPECT_FALSE(camera.centred);
    EXPECT_EQ(camera.zoom, 1.0);
    EXPECT_NEAR(make_transform(kLo, kHi, kFit, camera).to_screen(10.0, 1.75).x, 755.0f, 1e-3f);
}

}  // namespace
