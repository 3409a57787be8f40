// Contact-law presets for the embedded pile: the law set by a contact frequency
// and a damping ratio (as Box2D v3 sets its soft contacts), the paper's law as
// one preset, a soft preset for real-time demos, and the scales of a world in
// metres.
//
// Definitions (normal spring-dashpot of a grain-grain contact, reduced mass
// m_eff = m/2 for two grains of mass m, tension allowed, head-on):
//   omega_0 = 2 pi f = sqrt(k_n / m_eff)         natural (undamped) angular frequency
//   zeta    = gamma_n / (2 sqrt(k_n m_eff))      damping ratio, 0 <= zeta < 1
//   omega_d = omega_0 sqrt(1 - zeta^2)           damped angular frequency
//   contact duration  t_c = pi / omega_d
//   restitution       e   = exp(-pi zeta / sqrt(1 - zeta^2)) = exp(-zeta omega_0 t_c)
// so that, in the continuum (dt -> 0),
//   k_n     = m_eff omega_0^2                      [force / length]
//   gamma_n = 2 zeta m_eff omega_0                 [force / velocity]
// The tangential spring and dashpot keep the paper's ratios to the normal ones:
//   k_s = (2/7) k_n, gamma_s = (2/3) gamma_n (paper: 2/7 * 1e5 and 200 against 1e5 and 300).
//
// Integrator compensation (on by default): Box2D integrates a PreSolve force by
// symplectic Euler, v += F(x_n, v_n)/m dt, x += v dt. For the linear contact this
// recurrence has the step matrix [[1 - w'^2 dt^2, dt (1 - 2 b' dt)], [-w'^2 dt,
// 1 - 2 b' dt]] (w'^2 = k/m_eff, b' = gamma/(2 m_eff)), of determinant 1 - 2 b' dt and
// trace 2 - w'^2 dt^2 - 2 b' dt. Choosing
//   b'   = (1 - exp(-2 b dt)) / (2 dt),   b = zeta omega_0,
//   w'^2 = (2 - 2 b' dt - 2 exp(-b dt) cos(omega_d dt)) / dt^2
// gives it the eigenvalues exp((-b +- i omega_d) dt) of the exact flow, so the
// simulated contact decays and turns at the requested zeta and omega_d (only the
// end of the contact is quantised to a whole step). Uncompensated, the same
// preset loses 9 % of its restitution at 95 steps per contact (zeta = 0.67).
// The paper preset is never compensated: it is the paper's k_n, gamma_n exactly.
//
// Units: every field is in the units of the world the pile lives in, reduced
// (d = m = g = 1: frequencies per sqrt(d/g), dt in sqrt(d/g)) or SI (Hz, s, m, kg)
// with the same formulas; WorldUnits converts between the two.
#pragma once

#include <string>

#include "arches/box2d/granular_def.h"

namespace arches::box2d {

/// A contact law from a frequency and a damping ratio (see the header comment).
struct ContactPresetDef {
    double frequency = 71.176254341718386;  ///< f = omega_0 / 2 pi [1/time], grain-grain; default: the paper's
    double damping_ratio = 0.67082039324993692;  ///< zeta [-], in [0, 1); default: the paper's
    double time_step = 1.0e-4;              ///< dt [time]; must resolve the contact (validate(GranularDef))
    double grain_diameter = 1.0;            ///< d [length]
    double grain_mass = 1.0;                ///< m [mass]
    double friction = 0.5;                  ///< mu [-]
    double tangential_stiffness_ratio = 2.0 / 7.0;  ///< k_s / k_n [-]
    double tangential_damping_ratio = 2.0 / 3.0;    ///< gamma_s / gamma_n [-]
    double max_overlap = 0.1;               ///< overlap that declares a blow-up, in grain diameters [d]
    bool compensate_integrator = true;      ///< match Box2D's symplectic Euler to zeta and omega_d at dt
    /// The fewest steps per contact validate(GranularDef) accepts for dt [-] (GranularDef's
    /// default; the game preset lowers it to its own steps_per_contact).
    double min_steps_per_contact = 10.0;
};

/// Throws InvalidParameter naming the first bad field (value and range).
void validate(const ContactPresetDef& preset);

/// The GranularDef of a preset: k_n, gamma_n, k_s, gamma_s derived as above, the
/// paper's law families (arches::ContactLawDef defaults), dt, d, m and max_overlap
/// (max_overlap * d). Validated with validate(GranularDef) (dt against the contact).
GranularDef granular_from_preset(const ContactPresetDef& preset);

/// The paper's law, bit for bit GranularDef{} (k_n = 1e5 mg/d, gamma_n = 300,
/// k_s = 2e5/7, gamma_s = 200, mu = 0.5, dt = 1e-4): f = 71.18 / sqrt(d/g),
/// zeta = 0.6708, t_c = 9.48e-3 sqrt(d/g) (95 steps), e = 0.0583. Reduced units.
GranularDef paper_preset();

/// The soft preset for real-time demos, reduced units: the paper's zeta (same
/// restitution, e = 0.058) at a tenth of its frequency, f = 7.118 / sqrt(d/g)
/// (k_n ~ 1e3 mg/d, gamma_n ~ 30: the "k_n/100, damping/10"), dt = 1e-3, i.e.
/// the paper's 95 steps per contact for a tenth of the steps per time unit;
/// integrator-compensated. Overlaps are 100x the paper's: 3e-2 d under 30 layers,
/// and ~0.56 v / 31.6 for a grain hitting the floor at v: max_overlap = 0.25 d (the
/// paper's 0.1 would call a fall from ~10 d a blow-up; 0.25 allows ~60 d).
ContactPresetDef soft_preset_def();
GranularDef soft_preset();

/// The game preset: grains in a world of metres at display rates (issue 17), in
/// reduced units (carry it with to_si). The soft preset resolves a contact with 95
/// steps; a game needs the contact resolved just well enough, so this preset is
/// derived from its choices (docs/embedding.md, "The game preset"):
///   - the overlap allowed under a column of n layers: the grain-grain contact at
///     the bottom carries at most n m g, so k_n = n m g / (eps d) sets the stiffness
///     (k_n here is the simulated, integrator-compensated one);
///   - the steps per contact n_c = t_c / dt, which sets dt from the contact;
///   - the damping ratio, which sets the restitution e = exp(-pi zeta / sqrt(1 - zeta^2));
///   - the tangential dashpot, lowered from the paper's 2/3 of the normal one so
///     that a dense pile's rotation modes stay stable at this dt (below).
/// With x = omega_0 dt = pi / (n_c sqrt(1 - zeta^2)) the compensation
/// (ContactPresetDef::compensate_integrator) gives k_n' = c(x) k_n with
///   c(x) = (1 + exp(-2 zeta x) - 2 exp(-zeta x) cos(x sqrt(1 - zeta^2))) / x^2,
/// so k_n = n m g / (eps d c(x)), omega_0 = sqrt(2 k_n / m), dt = x / omega_0.
/// Stability (velocity Verlet with the dashpot at the half-step velocity, a mode of
/// frequency w and damping rate beta is stable while w dt < 2 sqrt(1 - beta dt/2)
/// and beta dt < 2), checked by game_preset_def():
///   - normal: the triangular lattice's stiffest mode (zone boundary, M point) has
///     w^2 = 3 w'^2 and beta = 3 beta' of one pair's (w'^2 = k_n'/m_eff, beta' =
///     gamma_n'/m_eff), which bounds n_c from below (~7.5 at the paper's zeta);
///   - tangential: with rotation a contact's tangential inverse mass is 6/m, and a
///     grain has at most 6 contacts, so (Gershgorin) beta_t <= 36 gamma_s / m; the
///     paper's gamma_s = 2/3 gamma_n gives 5.2 / dt at n_c = 10 (the pile spins up:
///     rotational kinetic energy 0.1 m g d a grain), 0.2 gives 1.56 / dt.
/// Defaults: 40 layers at 5 % of d, 10 steps per contact, the paper's zeta: f = 7.34
/// / sqrt(d/g), dt = 9.18e-3 sqrt(d/g) (0.656 ms for 5 cm grains: 25.4 steps per 1/60
/// s frame against the soft preset's 233). Head-on, a whole n_c costs nothing: the
/// compensated step matrix M has the exact eigenvalues, so M^n_c = -e I and the
/// simulated e and t_c are the preset's to rounding, at any entry phase; a fractional
/// n_c puts them within e exp(+-2 zeta omega_0 dt) and one step. The price is the
/// overlap (eps d under n layers, 5x the soft preset's 1 % at 40), the softer
/// tangential dashpot, and many-contact motion resolved at 10 steps per contact.
struct GamePresetDef {
    double column_layers = 40.0;     ///< n [-]: the deepest column the overlap bound is for
    double column_overlap = 0.05;    ///< eps [d]: allowed overlap n m g / k_n of its bottom contact
    double steps_per_contact = 10.0; ///< n_c = t_c / dt [-]: stability bounds it from below (above)
    double damping_ratio = 0.67082039324993692;  ///< zeta [-], in [0, 1); default: the paper's
    double tangential_damping_ratio = 0.2;       ///< gamma_s / gamma_n [-]: stability bounds it (above)
    double max_overlap = 0.25;       ///< blow-up guard [d], as the soft preset's
};

/// Throws InvalidParameter naming the first bad field (value and range).
void validate(const GamePresetDef& game);
/// The preset (validated, stability included: InvalidParameter names
/// game_preset.steps_per_contact or game_preset.tangential_damping_ratio and its bound).
ContactPresetDef game_preset_def(const GamePresetDef& game = {});
GranularDef game_preset(const GamePresetDef& game = {});

/// What a GranularDef's normal law does in a grain-grain head-on collision.
struct PresetSummary {
    double frequency = 0.0;         ///< f = sqrt(k_n / m_eff) / 2 pi [1/time]
    double damping_ratio = 0.0;     ///< zeta [-]
    double contact_duration = 0.0;  ///< pi / omega_d [time] (infinite if zeta >= 1)
    double restitution = 0.0;       ///< exp(-pi zeta / sqrt(1 - zeta^2)) [-] (0 if zeta >= 1)
    double steps_per_contact = 0.0; ///< contact_duration / time_step [-]
};
/// The continuum values of k_n and gamma_n (not the compensated targets).
PresetSummary summarize(const GranularDef& def);

/// The scales of a world in metres whose grains have diameter d [m], mass m [kg]
/// and gravity g [m/s^2]: a quantity in reduced units times its scale is in SI.
struct WorldUnits {
    double grain_diameter = 0.05;  ///< d [m]
    double grain_mass = 0.01;      ///< m [kg]
    double gravity = 9.81;         ///< g [m/s^2], the magnitude of the world's gravity

    double length() const { return grain_diameter; }                         ///< d [m]
    double time() const;                                                     ///< sqrt(d/g) [s]
    double velocity() const;                                                 ///< sqrt(g d) [m/s]
    double force() const { return grain_mass * gravity; }                    ///< m g [N]
    double stiffness() const { return grain_mass * gravity / grain_diameter; }  ///< m g / d [N/m]
    double damping() const;                                                  ///< m sqrt(g/d) [N s/m]
    double frequency() const { return 1.0 / time(); }                        ///< 1/sqrt(d/g) [Hz]
};

/// Throws InvalidParameter naming the first bad field.
void validate(const WorldUnits& units);

/// A GranularDef in reduced units (d = m = g = 1, as paper_preset() and
/// soft_preset()) carried to the world's SI units: d, m, dt, k_n, gamma_n, k_s,
/// gamma_s and max_overlap scaled; mu and the law families unchanged. The world's
/// gravity must then be (0, -units.gravity) and positions are in metres.
GranularDef to_si(const GranularDef& reduced, const WorldUnits& units);

/// A preset given in SI (f in Hz, dt in s) for the units' grains: the preset
/// with d and m taken from `units`.
ContactPresetDef si_preset(double frequency_hz, double damping_ratio, double time_step_s, const WorldUnits& units);

}  // namespace arches::box2d
