// Contact-law presets from a frequency and a damping ratio, and SI scales.
#include "arches/box2d/presets.h"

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
