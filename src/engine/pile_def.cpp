// validate(PileDef): every field of a pile definition is checked before anything runs.
#include <cmath>
#include <cstdio>

#include "arches/errors.h"
#include "arches/pile.h"

namespace arches {
namespace {

// Steps per grain-grain contact above which dt is refused as uselessly small [-].
constexpr double kMaxStepsPerContact = 1.0e4;

}  // namespace

void validate(const PileDef& def) {
    require_positive("grain_diameter", def.grain_diameter);
    require_positive("grain_mass", def.grain_mass);
    require_positive("time_step", def.time_step);
    require_positive("max_overlap", def.max_overlap);
    require_positive("min_steps_per_contact", def.min_steps_per_contact);
    if (!(std::isfinite(def.box_width) && def.box_width >= def.grain_diameter))
        throw InvalidParameter("box_width", format_value(def.box_width),
                               "a finite width >= the grain diameter " + format_value(def.grain_diameter));
    require_finite("gravity_x", def.gravity_x);
    require_finite("gravity_z", def.gravity_z);
    if (def.reorder_interval < 0)
        throw InvalidParameter("reorder_interval", std::to_string(def.reorder_interval),
                               "a number of steps >= 0 (0: never re-sort the grains in memory)");
    if (def.sign_mask_min_pairs < 0)
        throw InvalidParameter("sign_mask_min_pairs", std::to_string(def.sign_mask_min_pairs),
                               "a number of candidate pairs >= 0 (0: always take the sign of F_s by a mask)");
    validate(def.contact_law);
    validate_time_step(def, def.grain_mass);
}

void validate_time_step(const PileDef& def, double smallest_mass) {
    require_positive("grain mass", smallest_mass);
    const ContactLawDef& law = def.contact_law;
    // The stiffer of the two contacts (grain-grain, m_eff = m/2, grain-wall m_eff = m)
    // must span enough steps; the lightest pair is the stiffest.
    const double m_normal = 0.5 * smallest_mass;
    const HeadOnCollision c = analytic_head_on(law, m_normal);
    const double steps = c.duration / def.time_step;
    if (!(steps >= def.min_steps_per_contact))
        throw InvalidParameter("time_step", format_value(def.time_step),
                               "<= " + format_value(c.duration / def.min_steps_per_contact) +
                                   " so that a grain-grain contact (duration " + format_value(c.duration) +
                                   ") spans at least " + format_value(def.min_steps_per_contact) + " steps");
    // Nor so small that a tap takes for ever: a contact of more than kMaxStepsPerContact
    // steps resolves nothing more, and dt = 1e-25 made the settle's step counts
    // overflow (every tap one step long). An overdamped contact has no duration; its
    // time scale is then the undamped half period pi sqrt(m_eff / k_n).
    const bool overdamped = !std::isfinite(c.duration);
    const double t_contact = overdamped ? M_PI * std::sqrt(m_normal / law.normal_stiffness) : c.duration;
    if (!(t_contact / def.time_step <= kMaxStepsPerContact))
        throw InvalidParameter("time_step", format_value(def.time_step),
                               ">= " + format_value(t_contact / kMaxStepsPerContact) + " so that a grain-grain contact (" +
                                   (overdamped ? "overdamped, undamped half period " : "duration ") +
                                   format_value(t_contact) + ") spans at most " + format_value(kMaxStepsPerContact) +
                                   " steps");
    // The tangential spring of a grain-grain contact, with rotation: dv_t/dt = F_t (2/m +
    // 2 R^2/I) = 6 F_t / m, so its effective mass is m/6; its half period must span as
    // many steps as a normal contact.
    const double m_tangential = smallest_mass / 6.0;
    ContactLawDef spring = law;
    spring.normal = NormalLaw::LinearDashpot;
    spring.normal_stiffness = law.tangential_stiffness;
    spring.normal_damping = law.tangential_damping;
    const HeadOnCollision ct = analytic_head_on(spring, m_tangential);
    if (!(ct.duration / def.time_step >= def.min_steps_per_contact))
        throw InvalidParameter("time_step", format_value(def.time_step),
                               "<= " + format_value(ct.duration / def.min_steps_per_contact) +
                                   " so that the tangential spring's half period (" + format_value(ct.duration) +
                                   ") spans at least " + format_value(def.min_steps_per_contact) + " steps");
    // An overdamped contact has no duration to check, but the explicit dashpot (half-step
    // velocity) multiplies the relative velocity by 1 - gamma dt / m_eff per step: above 1
    // it reverses it, above 2 the integration is unstable.
    auto require_dashpot_resolved = [&](const char* name, double gamma, double m_eff) {
        if (!(gamma * def.time_step <= m_eff))
            throw InvalidParameter(name, format_value(gamma),
                                   "<= " + format_value(m_eff / def.time_step) + " = m_eff/dt (m_eff = " +
                                       format_value(m_eff) + ") so that the dashpot does not reverse the "
                                       "relative velocity within one step of " + format_value(def.time_step));
    };
    require_dashpot_resolved("normal_damping", law.normal_damping, m_normal);
    require_dashpot_resolved("tangential_damping", law.tangential_damping, m_tangential);
}

}  // namespace arches
