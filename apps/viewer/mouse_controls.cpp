#include "mouse_controls.h"

#include <cmath>

namespace arches::viewer {

namespace {
b2Vec2 to_b2(WorldPoint p) { return b2Vec2(static_cast<float>(p.x), static_cast<float>(p.z)); }

void drag_bodies(LiveScene& scene, const WorldToScreen& view, const ImGuiIO& io, bool mouse_free) {
    // A drag started over the pile goes on (and ends) even if the cursor crosses a panel.
    if (scene.dragging()) {
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left))
            scene.release();
        else
            scene.drag_to(to_b2(view.to_world(io.MousePos)));
        return;
    }
    if (mouse_free && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) scene.grab(to_b2(view.to_world(io.MousePos)));
}
}  // namespace

void handle_mouse(Camera& camera, LiveScene& scene, const WorldToScreen& view, ImVec2 lo, ImVec2 hi) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool mouse_free = !io.WantCaptureMouse;
    drag_bodies(scene, view, io, mouse_free);
    if (!mouse_free) return;
    if (io.MouseWheel != 0.0f) zoom_about(camera, view, lo, hi, io.MousePos, std::pow(kWheelZoom, io.MouseWheel));
    const bool panning = ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
                         ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f);
    if (panning && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) pan(camera, view, lo, hi, io.MouseDelta);
}

}  // namespace arches::viewer
