// The mouse over the pile: wheel zooms about the cursor, right or middle drag pans,
// left drag pulls the grain or box under the cursor (mouse_drag.h). Nothing happens
// while ImGui wants the mouse (a panel under the cursor, a slider being dragged).
#pragma once

#include <imgui.h>

#include "live_scene.h"
#include "view_transform.h"

namespace arches::viewer {

/// Zoom factor of one wheel notch [-].
constexpr double kWheelZoom = 1.15;

/// Reads this frame's ImGui mouse state (call after ImGui::NewFrame) and updates the
/// camera and the scene's drag; `view` is the transform the frame is drawn with, over
/// the screen rectangle [lo, hi].
void handle_mouse(Camera& camera, LiveScene& scene, const WorldToScreen& view, ImVec2 lo, ImVec2 hi);

}  // namespace arches::viewer
