// The viewer's law choices (law_controls.h): the presets by name, and the custom law
// of a frequency and a damping ratio at the paper's 95 steps per contact.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "arches/box2d/presets.h"
#include "arches/errors.h"
#include "law_controls.h"

namespace {

using arches::viewer::LawChoice;
using arches::viewer::LawPreset;

TEST(ViewerLaw, PresetsByNameAreTheLibraryPresets) {
    const auto paper = arches::viewer::law_of(arches::viewer::law_choice_named("paper"));
    EXPECT_EQ(paper.contact_law.normal_stiffness, arches::box2d::paper_preset().contact_law.normal_stiffness);
    EXPECT_EQ(paper.time_step, 1e-4);
    const auto soft = arches::viewer::law_of(arches::viewer::law_choice_named("soft"));
    EXPECT_EQ(soft.contact_law.normal_stiffness, arches::box2d::soft_preset().contact_law.normal_stiffness);
    const auto game = arches::viewer::law_of(arches::viewer::law_choice_named("game"));
    EXPECT_EQ(game.contact_law.normal_stiffness, arches::box2d::game_preset().contact_law.normal_stiffness);
    EXPECT_EQ(game.time_step, arches::box2d::game_preset().time_step);
    EXPECT_THROW(arches::viewer::law_choice_named("hard"), arches::InvalidParameter);
}

TEST(ViewerLaw, CustomLawResolvesTheContactIn95Steps) {
    for (const auto& [f, zeta] : {std::pair{7.118f, 0.67f}, std::pair{200.0f, 0.3f}, std::pair{1.0f, 0.95f},
                                 std::pair{71.18f, 0.0f}}) {
        LawChoice c;
        c.preset = LawPreset::Custom;
        c.frequency = f;
        c.damping_ratio = zeta;
        const auto law = arches::viewer::law_of(c);  // validated by granular_from_preset
        // t_c = pi / omega_d of the requested f and zeta (the compensated k_n and gamma_n
        // differ from the continuum ones, so summarize() would not give it back at zeta = 0.95).
        const double t_c = 1.0 / (2.0 * f * std::sqrt(1.0 - static_cast<double>(zeta) * zeta));
        EXPECT_NEAR(law.time_step, t_c / arches::viewer::kCustomStepsPerContact, 1e-12 * t_c) << f << " " << zeta;
        EXPECT_EQ(law.max_overlap, 0.25);
    }
}

}  // namespace
