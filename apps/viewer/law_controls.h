// The contact-law controls of the viewer: the paper's law, the soft preset, the
// game preset (10 steps per contact, the fast path's default), or a law set by a
// contact frequency and a damping ratio (arches/box2d/presets.h), applied to the
// live scene with set_contact_law (GranularPile's or GrainField's).
#pragma once

#include <string>

#include "arches/box2d/granular_def.h"

namespace arches::viewer {

/// The values are the radio buttons' indices.
enum class LawPreset { Paper = 0, Soft = 1, Custom = 2, Game = 3 };

struct LawChoice {
    LawPreset preset = LawPreset::Paper;
    float frequency = 7.118f;     ///< f of the custom law [1/sqrt(d/g)]
    float damping_ratio = 0.67f;  ///< zeta of the custom law [-]
};

/// The paper's 95 steps per grain-grain contact: the custom law's dt is t_c / 95.
constexpr double kCustomStepsPerContact = 95.0;

/// The GranularDef of a choice (paper_preset(), soft_preset(), game_preset(), or
/// granular_from_preset at dt = t_c / kCustomStepsPerContact, max_overlap 0.25 d).
/// Throws InvalidParameter for a custom law the presets refuse.
box2d::GranularDef law_of(const LawChoice& choice);

/// "paper", "soft" or "game" (the --preset option) to a choice; throws InvalidParameter.
LawChoice law_choice_named(const std::string& name);

/// "paper", "soft", "game" or "f = F, zeta = Z" (the read-out).
std::string law_name(const LawChoice& choice);

/// ImGui widgets: preset radio buttons, f and zeta sliders, an apply button, and a
/// read-out of `current` (f, zeta, dt, steps per contact, e). Returns true when the
/// user asked to apply `choice`.
bool law_controls(LawChoice& choice, const box2d::GranularDef& current);

}  // namespace arches::viewer
