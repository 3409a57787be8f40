// The contact law of Carlevaro & Pugnaloni, Eqs. (1)-(2), as a pure function.
//
// Units are reduced: length d (grain diameter), mass m (grain mass), time sqrt(d/g).
// Forces are in mg, stiffnesses in mg/d, damping coefficients in m sqrt(g/d).
//
// One law serves disk-disk and disk-wall contacts: a wall is an infinite-radius,
// infinite-mass disk, so only the kinematics (relative velocities) differ, and
// those are computed by the caller. The law itself sees overlap, relative normal
// velocity, relative tangential velocity and the contact's tangential history.
//
// The law is split into two families chosen by name (see law_table in
// src/model/law_table.cpp and docs/model.md):
//   normal:     "linear_dashpot"            F_n = k_n xi - gamma_n v_n (paper; may turn tensile)
//               "linear_dashpot_no_tension" same, clamped at F_n >= 0
//   tangential: "paper_literal"             F_t = -min(mu|F_n|, |F_s|) sign(zeta), zeta never cut
//               "untruncated_sign_fs"       F_t = min(mu|F_n|, |F_s|) sign(F_s), zeta never cut
//               "truncated_spring"          as sign_fs; while sliding zeta is cut to |k_s zeta| = mu|F_n|
//               "truncated_spring_dashpot"  as sign_fs; while sliding zeta is cut so that
//                                           |k_s zeta + gamma_s v_t| = mu|F_n| (LAMMPS' history rule)
#pragma once

#include <cmath>
#include <string>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <vector>

namespace arches {

enum class NormalLaw {
    LinearDashpot,          // paper, Eq. (1): tension allowed at the end of a contact
    LinearDashpotNoTension  // Eq. (1) clamped at zero: a contact never pulls
};

enum class TangentialLaw {
    PaperLiteral,            // Eq. (2) as printed
    UntruncatedSignFs,       // direction of F_s, spring never cut
    TruncatedSpring,         // spring cut to the Coulomb limit while sliding
    TruncatedSpringDashpot   // spring + dashpot cut to the Coulomb limit (LAMMPS)
};

/// Definition of the contact law. Defaults are the paper's parameters and the
/// default variants chosen in docs/model.md.
struct ContactLawDef {
    double normal_stiffness = 1.0e5;                 ///< k_n [mg/d]
    double normal_damping = 300.0;                   ///< gamma_n [m sqrt(g/d)], absolute (force per velocity)
    double tangential_stiffness = 2.0 / 7.0 * 1.0e5; ///< k_s [mg/d]
    double tangential_damping = 200.0;               ///< gamma_s [m sqrt(g/d)], absolute
    double friction = 0.5;                           ///< mu [-], Coulomb coefficient
    NormalLaw normal = NormalLaw::LinearDashpot;
    TangentialLaw tangential = TangentialLaw::TruncatedSpringDashpot;
};

/// Kinematics of one contact at one instant (immutable input of the law).
struct ContactKinematics {
    double overlap;             ///< xi = (R_i + R_j) - |r_ij| [d], > 0 when touching
    double normal_velocity;     ///< v_n = d|r_ij|/dt [sqrt(gd)], > 0 when separating
    double tangential_velocity; ///< v_t = (v_i - v_j).t + R_i w_i + R_j w_j [sqrt(gd)]
};

/// Output of the law for one contact and one time step.
struct ContactForces {
    double normal;      ///< F_n [mg], > 0 repulsive; acts on i along -n, on j along +n
    double tangential;  ///< F_t [mg] along t = (-n_z, n_x) on i, along -t on j
    double zeta;        ///< tangential spring elongation after this step [d]
    bool sliding;       ///< true when the Coulomb cap was active this step
};

namespace detail {
/// `s >= 0 ? m : -m` for m >= 0, bit for bit, without a branch where SSE2 exists (all
/// x86-64): the sign bit of m is flipped by a mask from one compare.
inline double with_sign_of(double m, double s) {
#if defined(__SSE2__)
    const __m128d non_negative = _mm_cmple_sd(_mm_setzero_pd(), _mm_set_sd(s));  // all ones iff 0 <= s
    const __m128d flip = _mm_andnot_pd(non_negative, _mm_set_sd(-0.0));
    return _mm_cvtsd_f64(_mm_xor_pd(_mm_set_sd(m), flip));
#else
    return s >= 0.0 ? m : -m;
#endif
}
}  // namespace detail

/// How evaluate_contact takes the sign of F_s. Both give the same bits (the mask
/// selects between the same two values the branch would); which is faster depends
/// on whether the CPU can predict the sign: a branch costs nothing while it is
/// predicted and ~15 cycles when it is not, the mask costs a few instructions always.
enum class SignSelect {
    Branch,  // predicted well in small piles (N <= 2048), at rest or tapped
    Mask     // a coin flip the predictor cannot learn in large moving piles
};

/// Evaluates Eqs. (1)-(2) for one contact.
/// `zeta_before` is the tangential history at the end of the previous step (0 at
/// contact birth); the law integrates zeta += v_t dt first, as the paper's
/// zeta(t) = int_{t0}^{t} v_t dt' does, then computes the forces.
template <SignSelect kSign = SignSelect::Mask>
inline ContactForces evaluate_contact(const ContactLawDef& law, const ContactKinematics& k,
                                      double zeta_before, double dt) {
    ContactForces out{};
    double fn = law.normal_stiffness * k.overlap - law.normal_damping * k.normal_velocity;
    if (law.normal == NormalLaw::LinearDashpotNoTension && fn < 0.0) fn = 0.0;
    out.normal = fn;

    double zeta = zeta_before + k.tangential_velocity * dt;
    const double fs = -law.tangential_stiffness * zeta - law.tangential_damping * k.tangential_velocity;
    const double cap = law.friction * std::fabs(fn);
    const double afs = std::fabs(fs);
    out.sliding = afs > cap;
    const double mag = cap < afs ? cap : afs;
    // sign(F_s), + for F_s = +-0 (see SignSelect).
    const double signed_mag = kSign == SignSelect::Mask ? detail::with_sign_of(mag, fs) : (fs >= 0.0 ? mag : -mag);

    switch (law.tangential) {
        case TangentialLaw::PaperLiteral:
            // sign(0) = 0: a fresh contact with zeta = 0 exerts no tangential force.
            out.tangential = zeta > 0.0 ? -mag : (zeta < 0.0 ? mag : 0.0);
            break;
        case TangentialLaw::UntruncatedSignFs:
            out.tangential = signed_mag;
            break;
        case TangentialLaw::TruncatedSpring:
            out.tangential = signed_mag;
            if (out.sliding) {
                const double zcap = cap / law.tangential_stiffness;
                zeta = zeta > zcap ? zcap : (zeta < -zcap ? -zcap : zeta);
            }
            break;
        case TangentialLaw::TruncatedSpringDashpot:
            out.tangential = signed_mag;
            // While sliding, k_s zeta + gamma_s v_t = -F_t: the spring keeps exactly the
            // cap. A branch: few contacts slide, and the division it skips costs more
            // than the rare misprediction.
            if (out.sliding)
                zeta = -(out.tangential + law.tangential_damping * k.tangential_velocity) / law.tangential_stiffness;
            break;
    }
    out.zeta = zeta;
    return out;
}

// ---- names, validation and derived quantities (src/model/law_table.cpp) ----

/// One row of the checked-in table of law families.
struct LawFamilyInfo {
    const char* name;
    const char* description;
};
const std::vector<LawFamilyInfo>& normal_law_table();
const std::vector<LawFamilyInfo>& tangential_law_table();

std::string to_string(NormalLaw law);
std::string to_string(TangentialLaw law);
/// Parses a family name; throws InvalidParameter naming `parameter` on an unknown name.
NormalLaw normal_law_from_string(const std::string& name, const std::string& parameter = "normal_law");
TangentialLaw tangential_law_from_string(const std::string& name,
                                         const std::string& parameter = "tangential_law");

/// Throws InvalidParameter for a negative or non-finite coefficient.
void validate(const ContactLawDef& law);

/// Analytic head-on collision of a linear spring-dashpot with effective mass
/// m_eff [m]: contact duration [sqrt(d/g)] and coefficient of restitution [-].
/// With LinearDashpot the contact ends when the overlap returns to zero; with
/// LinearDashpotNoTension it ends when the force first returns to zero.
struct HeadOnCollision {
    double duration;
    double restitution;
};
HeadOnCollision analytic_head_on(const ContactLawDef& law, double effective_mass);

}  // namespace arches
