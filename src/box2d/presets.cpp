// Contact-law presets from a frequency and a damping ratio, and SI scales.
#include "arches/box2d/presets.h"

#include <algorithm>
#include <cmath>

#include "arches/errors.h"

namespace arches::box2d {

void validate(const ContactPresetDef& p) {
    require_positive("preset.frequency", p.frequency);
    if (!(p.damping_ratio >= 0.0 && p.damping_ratio < 1.0))
        throw InvalidParameter("preset.damping_ratio", format_value(p.damping_ratio),
                               "a ratio in [0, 1) (an overdamped contact has no duration or restitution)");
    require_positive("preset.time_step", p.time_step);
    require_positive("preset.grain_diameter", p.grain_diameter);
    require_positive("preset.grain_mass", p.grain_mass);
    require_non_negative("preset.friction", p.friction);
    require_non_negative("preset.tangential_stiffness_ratio", p.tangential_stiffness_ratio);
    require_non_negative("preset.tangential_damping_ratio", p.tangential_damping_ratio);
    require_positive("preset.max_overlap", p.max_overlap);
    require_positive("preset.min_steps_per_contact", p.min_steps_per_contact);
    if (p.compensate_integrator) {
        // exp(-2 b dt) > 0 always; w'^2 > 0 needs the step to sample the oscillation
        // (omega_d dt < pi): validate(GranularDef) asks for far more (10 steps per contact).
        const double w0 = 2.0 * M_PI * p.frequency;
        const double wd = w0 * std::sqrt(1.0 - p.damping_ratio * p.damping_ratio);
        if (!(wd * p.time_step < M_PI))
            throw InvalidParameter("preset.time_step", format_value(p.time_step),
                                   "< " + format_value(M_PI / wd) + " = pi/omega_d (one contact per step at most)");
    }
}

GranularDef granular_from_preset(const ContactPresetDef& p) {
    validate(p);
    const double m_eff = 0.5 * p.grain_mass;
    const double w0 = 2.0 * M_PI * p.frequency, z = p.damping_ratio;
    double w2 = w0 * w0, b = z * w0;  // continuum: k = m_eff w0^2, gamma = 2 m_eff b
    if (p.compensate_integrator) {
        const double dt = p.time_step, wd = w0 * std::sqrt(1.0 - z * z);
        const double bp = -std::expm1(-2.0 * b * dt) / (2.0 * dt);
        w2 = (2.0 - 2.0 * bp * dt - 2.0 * std::exp(-b * dt) * std::cos(wd * dt)) / (dt * dt);
        b = bp;
    }
    GranularDef g;
    g.contact_law.normal_stiffness = m_eff * w2;
    g.contact_law.normal_damping = 2.0 * m_eff * b;
    g.contact_law.tangential_stiffness = p.tangential_stiffness_ratio * g.contact_law.normal_stiffness;
    g.contact_law.tangential_damping = p.tangential_damping_ratio * g.contact_law.normal_damping;
    g.contact_law.friction = p.friction;
    g.grain_diameter = p.grain_diameter;
    g.grain_mass = p.grain_mass;
    g.time_step = p.time_step;
    g.max_overlap = p.max_overlap * p.grain_diameter;
    g.min_steps_per_contact = p.min_steps_per_contact;
    validate(g);
    return g;
}

GranularDef paper_preset() { return GranularDef{}; }

ContactPresetDef soft_preset_def() {
    ContactPresetDef p;
    p.frequency = ContactPresetDef{}.frequency / 10.0;
    p.time_step = 1.0e-3;
    // A fall of h onto the floor peaks at an overlap ~0.56 sqrt(2 g h) / omega_0(wall),
    // omega_0(wall) = 31.6 here: 0.1 d (the paper's guard) is reached from h ~ 10 d,
    // 0.25 d from ~60 d. A game drops grains from higher than a settled pile does.
    p.max_overlap = 0.25;
    return p;
}

GranularDef soft_preset() { return granular_from_preset(soft_preset_def()); }

void validate(const GamePresetDef& g) {
    require_positive("game_preset.column_layers", g.column_layers);
    if (!(g.column_overlap > 0.0 && g.column_overlap <= 0.2))
        throw InvalidParameter("game_preset.column_overlap", format_value(g.column_overlap),
                               "in (0, 0.2] grain diameters (the law is linear in the overlap: far above a tenth "
                               "of d the grains' geometry no longer holds)");
    if (!(g.steps_per_contact > 1.0 && std::isfinite(g.steps_per_contact)))
        throw InvalidParameter("game_preset.steps_per_contact", format_value(g.steps_per_contact), "> 1 (finite)");
    if (!(g.damping_ratio >= 0.0 && g.damping_ratio < 1.0))
        throw InvalidParameter("game_preset.damping_ratio", format_value(g.damping_ratio), "a ratio in [0, 1)");
    require_non_negative("game_preset.tangential_damping_ratio", g.tangential_damping_ratio);
    if (!(g.max_overlap > g.column_overlap && g.max_overlap < 1.0))
        throw InvalidParameter("game_preset.max_overlap", format_value(g.max_overlap),
                               "in (column_overlap, 1) grain diameters");
}

ContactPresetDef game_preset_def(const GamePresetDef& g) {
    validate(g);
    const double z = g.damping_ratio, s = std::sqrt(1.0 - z * z);
    const double x = M_PI / (g.steps_per_contact * s);  // omega_0 dt
    // k_n' / k_n of the compensated law at this omega_0 dt (granular_from_preset's).
    const double c = (1.0 + std::exp(-2.0 * z * x) - 2.0 * std::exp(-z * x) * std::cos(x * s)) / (x * x);
    const double k = g.column_layers / (g.column_overlap * c);  // continuum k_n [m g / d]
    const double w0 = std::sqrt(k / 0.5);                       // m_eff = m / 2
    // The compensated pair's w' dt and beta' dt = gamma_n' dt / m_eff = 1 - exp(-2 zeta x).
    const double wdt = std::sqrt(c) * x, bdt = -std::expm1(-2.0 * z * x);
    // Normal: the lattice's stiffest mode, w = sqrt(3) w', beta = 3 beta' (presets.h).
    if (!(3.0 * bdt < 2.0 && std::sqrt(3.0) * wdt < 2.0 * std::sqrt(1.0 - 1.5 * bdt)))
        throw InvalidParameter("game_preset.steps_per_contact", format_value(g.steps_per_contact),
                               "more steps per contact: the stiffest mode of a triangular pile (omega = sqrt(3) "
                               "omega', beta = 3 beta') is unstable at this dt (omega dt = " +
                                   format_value(std::sqrt(3.0) * wdt) + ", beta dt = " + format_value(3.0 * bdt) +
                                   ")");
    // Tangential: Gershgorin over 6 contacts of inverse mass 6/m, beta_t <= 36 gamma_s / m,
    // gamma_s dt / m = ratio * gamma_n' dt / m = ratio * bdt / 2.
    const double tdt = 36.0 * g.tangential_damping_ratio * 0.5 * bdt;
    if (!(tdt < 2.0))
        throw InvalidParameter("game_preset.tangential_damping_ratio", format_value(g.tangential_damping_ratio),
                               "< " + format_value(2.0 / (18.0 * bdt)) +
                                   " at this dt (36 gamma_s dt / m < 2: the rotation modes of a pile of 6 "
                                   "contacts a grain stay stable)");
    ContactPresetDef p;
    p.frequency = w0 / (2.0 * M_PI);
    p.damping_ratio = z;
    p.time_step = x / w0;
    p.tangential_damping_ratio = g.tangential_damping_ratio;
    p.max_overlap = g.max_overlap;
    // validate(GranularDef) asks for min_steps_per_contact (10 by default) of the
    // compensated law's duration, which is longer than t_c: a game preset of fewer
    // steps per contact must pass, at its own n_c.
    p.min_steps_per_contact = std::min(p.min_steps_per_contact, g.steps_per_contact);
    return p;
}

GranularDef game_preset(const GamePresetDef& g) {
    return granular_from_preset(game_preset_def(g));
}

PresetSummary summarize(const GranularDef& def) {
    const double m_eff = 0.5 * def.grain_mass, k = def.contact_law.normal_stiffness;
    const double w0 = std::sqrt(k / m_eff);
    PresetSummary s;
    s.frequency = w0 / (2.0 * M_PI);
    s.damping_ratio = def.contact_law.normal_damping / (2.0 * std::sqrt(k * m_eff));
    const double z = s.damping_ratio;
    if (z < 1.0) {
        s.contact_duration = M_PI / (w0 * std::sqrt(1.0 - z * z));
        s.restitution = std::exp(-M_PI * z / std::sqrt(1.0 - z * z));
    } else {
        s.contact_duration = INFINITY;
    }
    s.steps_per_contact = s.contact_duration / def.time_step;
    return s;
}

double WorldUnits::time() const { return std::sqrt(grain_diameter / gravity); }
double WorldUnits::velocity() const { return std::sqrt(gravity * grain_diameter); }
double WorldUnits::damping() const { return grain_mass * std::sqrt(gravity / grain_diameter); }

void validate(const WorldUnits& u) {
    require_positive("units.grain_diameter", u.grain_diameter);
    require_positive("units.grain_mass", u.grain_mass);
    require_positive("units.gravity", u.gravity);
}

GranularDef to_si(const GranularDef& r, const WorldUnits& u) {
    validate(u);
    if (r.grain_diameter != 1.0 || r.grain_mass != 1.0)
        throw InvalidParameter("granular.grain_diameter, grain_mass",
                               format_value(r.grain_diameter) + ", " + format_value(r.grain_mass),
                               "1, 1 (a definition in reduced units)");
    GranularDef s = r;
    s.grain_diameter = u.length();
    s.grain_mass = u.grain_mass;
    s.time_step = r.time_step * u.time();
    s.max_overlap = r.max_overlap * u.length();
    s.contact_law.normal_stiffness = r.contact_law.normal_stiffness * u.stiffness();
    s.contact_law.tangential_stiffness = r.contact_law.tangential_stiffness * u.stiffness();
    s.contact_law.normal_damping = r.contact_law.normal_damping * u.damping();
    s.contact_law.tangential_damping = r.contact_law.tangential_damping * u.damping();
    validate(s);
    return s;
}

ContactPresetDef si_preset(double frequency_hz, double damping_ratio, double time_step_s, const WorldUnits& u) {
    validate(u);
    ContactPresetDef p;
    p.frequency = frequency_hz;
    p.damping_ratio = damping_ratio;
    p.time_step = time_step_s;
    p.grain_diameter = u.grain_diameter;
    p.grain_mass = u.grain_mass;
    return p;
}

}  // namespace arches::box2d
