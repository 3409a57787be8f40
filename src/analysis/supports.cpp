// Supports of every grain from the contact chronology (see arches/supports.h).
#include "arches/supports.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/errors.h"

namespace arches {

bool is_directly_below(double x, double z, double cx, double cz, double tolerance) {
    return std::fabs(cx - x) <= tolerance && cz < z;
}

bool is_stable_pair(double x, double z, double ax, double az, double bx, double bz, double tolerance,
                    double margin) {
    const bool a_below = is_directly_below(x, z, ax, az, tolerance);
    const bool b_below = is_directly_below(x, z, bx, bz, tolerance);
    if (a_below || b_below)
        return (a_below || az < z - tolerance - margin) && (b_below || bz < z - tolerance - margin);
    if (!(std::min(ax, bx) + margin <= x && x <= std::max(ax, bx) - margin)) return false;
    // Both points are off the vertical, on opposite sides (or one on it above the
    // centre, which makes the crossing that point itself).
    const double dx = bx - ax;
    const double crossing = std::fabs(dx) > 0.0 ? az + (bz - az) * (x - ax) / dx : std::min(az, bz);
    return crossing + margin <= z + tolerance;
}

Supports find_supports(const Configuration& config, const SupportDef& def) {
    const int32_t n = static_cast<int32_t>(config.grains.size());
    // Contacts of every grain (indices into config.contacts).
    std::vector<std::vector<int32_t>> of_grain(static_cast<size_t>(n));
    for (size_t k = 0; k < config.contacts.size(); ++k) {
        const ContactState& c = config.contacts[k];
        if (c.i < 0 || c.i >= n || c.j >= n || (c.j < kRightWall && !is_body_contact(c.j)))
            throw InvalidParameter("contacts[" + std::to_string(k) + "]",
                                   "(" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")",
                                   "a grain index in [0, " + std::to_string(n) +
                                       ") and a grain index, a wall id or a body id (<= kFirstBodyContact)");
        of_grain[static_cast<size_t>(c.i)].push_back(static_cast<int32_t>(k));
        if (c.j >= 0) of_grain[static_cast<size_t>(c.j)].push_back(static_cast<int32_t>(k));
    }

    Supports out;
    out.grains.resize(static_cast<size_t>(n));
    for (int32_t g = 0; g < n; ++g) {
        std::vector<int32_t>& list = of_grain[static_cast<size_t>(g)];
        std::sort(list.begin(), list.end(), [&](int32_t a, int32_t b) {
            return config.contacts[static_cast<size_t>(a)].formed_order <
                   config.contacts[static_cast<size_t>(b)].formed_order;
        });
        for (size_t k = 1; k < list.size(); ++k)
            if (config.contacts[static_cast<size_t>(list[k])].formed_order ==
                config.contacts[static_cast<size_t>(list[k - 1])].formed_order)
                throw InvalidParameter("contacts of grain " + std::to_string(g) + ": formed_order",
                                       std::to_string(config.contacts[static_cast<size_t>(list[k])].formed_order),
                                       "a strict order (each contact born at a distinct sequence number)");
        const GrainState& gs = config.grains[static_cast<size_t>(g)];
        GrainSupport& s = out.grains[static_cast<size_t>(g)];
        int32_t free_a = -1, free_b = -1;   // history-free choice (positions in list)
        double free_height = 0.0;
        for (size_t b = 1; b < list.size(); ++b) {
            const ContactState& cb = config.contacts[static_cast<size_t>(list[b])];
            for (size_t a = 0; a < b; ++a) {
                const ContactState& ca = config.contacts[static_cast<size_t>(list[a])];
                if (!is_stable_pair(gs.x, gs.z, ca.px, ca.pz, cb.px, cb.pz, def.tolerance, def.margin)) continue;
                ++s.stable_pairs;
                if (!s.stable) {
                    s.stable = true;
                    s.contact[0] = list[a];
                    s.contact[1] = list[b];
                }
                const double height = ca.pz + cb.pz;
                if (free_a < 0 || height < free_height) {
                    free_a = static_cast<int32_t>(a);
                    free_b = static_cast<int32_t>(b);
                    free_height = height;
                }
            }
        }
        if (!s.stable) {
            // No stable pair: held by a single contact directly below, if any (the earliest such).
            for (int32_t k : list) {
                const ContactState& c = config.contacts[static_cast<size_t>(k)];
                if (is_directly_below(gs.x, gs.z, c.px, c.pz, def.tolerance)) {
                    s.stable = true;
                    s.count = 1;
                    s.contact[0] = s.history_free_contact[0] = k;
                    s.other[0] = c.i == g ? c.j : c.i;
                    ++out.single_supported;
                    break;
                }
            }
            if (!s.stable) ++out.rattlers;
            continue;
        }
        s.count = 2;
        for (int q = 0; q < 2; ++q) {
            const ContactState& c = config.contacts[static_cast<size_t>(s.contact[q])];
            s.other[q] = c.i == g ? c.j : c.i;
        }
        if (s.stable_pairs > 1) ++out.ambiguous;
        s.history_free_contact[0] = list[static_cast<size_t>(free_a)];
        s.history_free_contact[1] = list[static_cast<size_t>(free_b)];
        s.differs_from_history_free = !(list[static_cast<size_t>(free_a)] == s.contact[0] &&
                                        list[static_cast<size_t>(free_b)] == s.contact[1]);
        if (s.differs_from_history_free) ++out.differs_from_history_free;
    }
    return out;
}

}  // namespace arches
