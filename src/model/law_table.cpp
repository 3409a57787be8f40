// The checked-in table of contact-law families, their names, validation and
// the analytic head-on collision of a linear spring-dashpot.
#include <cmath>

#include "arches/contact_law.h"
#include "arches/errors.h"

namespace arches {

const std::vector<LawFamilyInfo>& normal_law_table() {
    static const std::vector<LawFamilyInfo> table = {
        {"linear_dashpot", "F_n = k_n xi - gamma_n v_n (paper Eq. 1); may pull at the end of a contact"},
        {"linear_dashpot_no_tension", "Eq. 1 clamped at F_n >= 0: a contact never pulls"},
    };
    return table;
}

const std::vector<LawFamilyInfo>& tangential_law_table() {
    static const std::vector<LawFamilyInfo> table = {
        {"paper_literal", "F_t = -min(mu|F_n|, |F_s|) sign(zeta), zeta = int v_t dt never cut (paper Eq. 2)"},
        {"untruncated_sign_fs", "F_t = min(mu|F_n|, |F_s|) sign(F_s), zeta never cut"},
        {"truncated_spring", "as untruncated_sign_fs; while sliding zeta is cut to |k_s zeta| = mu|F_n|"},
        {"truncated_spring_dashpot",
         "as untruncated_sign_fs; while sliding zeta is cut so |k_s zeta + gamma_s v_t| = mu|F_n| (LAMMPS)"},
    };
    return table;
}

std::string to_string(NormalLaw law) { return normal_law_table()[static_cast<size_t>(law)].name; }
std::string to_string(TangentialLaw law) { return tangential_law_table()[static_cast<size_t>(law)].name; }

namespace {
template <typename E>
E from_table(const std::vector<LawFamilyInfo>& table, const std::string& name, const std::string& parameter) {
    std::string names;
    for (size_t k = 0; k < table.size(); ++k) {
        if (name == table[k].name) return static_cast<E>(k);
        names += (k ? ", " : "") + std::string(table[k].name);
    }
    throw InvalidParameter(parameter, "\"" + name + "\"", "one of " + names);
}
}  // namespace

NormalLaw normal_law_from_string(const std::string& name, const std::string& parameter) {
    return from_table<NormalLaw>(normal_law_table(), name, parameter);
}
TangentialLaw tangential_law_from_string(const std::string& name, const std::string& parameter) {
    return from_table<TangentialLaw>(tangential_law_table(), name, parameter);
}

void validate(const ContactLawDef& law) {
    require_positive("normal_stiffness", law.normal_stiffness);
    require_positive("tangential_stiffness", law.tangential_stiffness);
    require_non_negative("normal_damping", law.normal_damping);
    require_non_negative("tangential_damping", law.tangential_damping);
    require_non_negative("friction", law.friction);
    if (static_cast<size_t>(law.normal) >= normal_law_table().size())
        throw InvalidParameter("normal_law", std::to_string(static_cast<int>(law.normal)), "a known family");
    if (static_cast<size_t>(law.tangential) >= tangential_law_table().size())
        throw InvalidParameter("tangential_law", std::to_string(static_cast<int>(law.tangential)), "a known family");
}

HeadOnCollision analytic_head_on(const ContactLawDef& law, double m) {
    // m xi'' + gamma xi' + k xi = 0, xi(0) = 0, xi'(0) = v0 (per unit v0).
    const double k = law.normal_stiffness, g = law.normal_damping;
    const double w0sq = k / m, beta = g / (2.0 * m);
    if (beta * beta >= w0sq) return {INFINITY, 0.0};  // overdamped: the grains never separate
    const double w = std::sqrt(w0sq - beta * beta);
    if (law.normal == NormalLaw::LinearDashpot) {
        const double tc = M_PI / w;
        return {tc, std::exp(-beta * tc)};
    }
    // No tension: the force k xi + gamma xi' vanishes first at t* in (pi/2w, pi/w):
    //   xi = e^{-bt} sin(wt)/w,  xi' = e^{-bt}(cos wt - (b/w) sin wt)
    //   k sin/w + g (cos - (b/w) sin) = 0  =>  tan(w t*) = -g w / (k - g b)
    double ph = std::atan2(-g * w, k - g * beta);  // in (-pi, 0] or so; bring to (0, pi)
    if (ph <= 0.0) ph += M_PI;
    const double ts = ph / w;
    const double xi = std::exp(-beta * ts) * std::sin(ph) / w;
    const double xid = std::exp(-beta * ts) * (std::cos(ph) - beta / w * std::sin(ph));
    // After t* the grains fly apart freely at -xid until the overlap is gone.
    return {ts + xi / (-xid), -xid};
}

}  // namespace arches
