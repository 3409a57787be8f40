#include "law_controls.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "arches/box2d/presets.h"
#include "arches/errors.h"

namespace arches::viewer {

box2d::GranularDef law_of(const LawChoice& choice) {
    if (choice.preset == LawPreset::Paper) return box2d::paper_preset();
    if (choice.preset == LawPreset::Soft) return box2d::soft_preset();
    if (choice.preset == LawPreset::Game) return box2d::game_preset();
    box2d::ContactPresetDef p;
    p.frequency = choice.frequency;
    p.damping_ratio = choice.damping_ratio;
    // t_c = pi / omega_d = 1 / (2 f sqrt(1 - zeta^2)); a zeta the preset refuses is
    // reported by granular_from_preset, not by a NaN here.
    const double zeta = std::fmin(std::fabs(p.damping_ratio), 0.999);
    p.time_step = 1.0 / (2.0 * p.frequency * std::sqrt(1.0 - zeta * zeta)) / kCustomStepsPerContact;
    p.max_overlap = 0.25;  // the soft preset's guard: soft laws overlap more (presets.h)
    return box2d::granular_from_preset(p);
}

LawChoice law_choice_named(const std::string& name) {
    LawChoice c;
    if (name == "paper")
        c.preset = LawPreset::Paper;
    else if (name == "soft")
        c.preset = LawPreset::Soft;
    else if (name == "game")
        c.preset = LawPreset::Game;
    else
        throw InvalidParameter("--preset", name, "paper, soft or game");
    return c;
}

std::string law_name(const LawChoice& choice) {
    switch (choice.preset) {
        case LawPreset::Paper: return "paper";
        case LawPreset::Soft: return "soft";
        case LawPreset::Game: return "game";
        case LawPreset::Custom: break;
    }
    char text[64];
    std::snprintf(text, sizeof text, "f = %.3g, zeta = %.3g", choice.frequency, choice.damping_ratio);
    return text;
}

bool law_controls(LawChoice& choice, const box2d::GranularDef& current) {
    int preset = static_cast<int>(choice.preset);
    ImGui::RadioButton("paper law", &preset, 0);
    ImGui::SameLine();
    ImGui::RadioButton("soft", &preset, 1);
    ImGui::SameLine();
    ImGui::RadioButton("game", &preset, 3);
    ImGui::SameLine();
    ImGui::RadioButton("f, zeta", &preset, 2);
    choice.preset = static_cast<LawPreset>(preset);
    if (choice.preset == LawPreset::Custom) {
        ImGui::SliderFloat("f [1/sqrt(d/g)]", &choice.frequency, 1.0f, 200.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("damping ratio", &choice.damping_ratio, 0.0f, 0.95f, "%.3f");
    }
    const bool apply = ImGui::Button("apply law");
    const box2d::PresetSummary s = box2d::summarize(current);
    ImGui::Text("now: f %.3g, zeta %.3f, e %.3f", s.frequency, s.damping_ratio, s.restitution);
    ImGui::Text("     dt %.3g, %.0f steps/contact", current.time_step, s.steps_per_contact);
    return apply;
}

}  // namespace arches::viewer
