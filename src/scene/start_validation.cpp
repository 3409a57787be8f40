// validate_start_configuration(): an external start checked against the pile it
// seeds (arches/start_validation.h).
#include "arches/start_validation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "arches/errors.h"

namespace arches {
namespace {

constexpr double kSameTolerance = 1e-12;  // relative, for the diameter and the box width

std::string grain_name(size_t i) {
    return "grain " + std::to_string(i) + " (atom id " + std::to_string(i + 1) + ")";
}

void require_same(const std::string& source, const char* what, double found, double expected, const char* why) {
    if (!(std::fabs(found - expected) <= kSameTolerance * std::fabs(expected)))
        throw InvalidParameter(source + ": " + what, format_value(found),
                               "the pile's " + format_value(expected) + " (within 1e-12 relative; " + why + ")");
}

// The pair of grains that overlap most beyond max_overlap, on a cell grid of the
// largest diameter (a pair closer than R_i + R_j shares a cell or sits in
// neighbouring cells).
void check_overlaps(const Configuration& c, double max_overlap, const std::string& source) {
    const size_t n = c.grains.size();
    if (n < 2) return;
    const double d = largest_diameter(c);
    double x0 = c.grains[0].x, z0 = c.grains[0].z;
    for (const GrainState& g : c.grains) x0 = std::min(x0, g.x), z0 = std::min(z0, g.z);
    // Cell coordinates as integers; heights beyond 2^40 cells share the top row
    // (still compared exactly, only no longer spread out).
    auto cell = [d](double v, double v0) { return static_cast<int64_t>(std::min(std::floor((v - v0) / d), 1099511627776.0)); };
    struct Entry {
        int64_t cz, cx;
        int32_t i;
    };
    std::vector<Entry> cells(n);
    for (size_t i = 0; i < n; ++i)
        cells[i] = {cell(c.grains[i].z, z0), cell(c.grains[i].x, x0), static_cast<int32_t>(i)};
    auto key = [](const Entry& e) { return std::tie(e.cz, e.cx, e.i); };
    std::sort(cells.begin(), cells.end(), [&](const Entry& a, const Entry& b) { return key(a) < key(b); });
    double worst = -1.0, worst_distance = 0.0;
    int32_t wi = -1, wj = -1;
    int64_t pairs = 0;
    for (const Entry& e : cells) {
        const GrainState& a = c.grains[static_cast<size_t>(e.i)];
        for (int64_t dz = -1; dz <= 1; ++dz)
            for (int64_t dx = -1; dx <= 1; ++dx) {
                const Entry probe{e.cz + dz, e.cx + dx, -1};
                auto it = std::lower_bound(cells.begin(), cells.end(), probe,
                                           [&](const Entry& p, const Entry& q) { return key(p) < key(q); });
                for (; it != cells.end() && it->cz == probe.cz && it->cx == probe.cx; ++it) {
                    if (it->i <= e.i) continue;  // each pair once, from its lower index
                    const GrainState& b = c.grains[static_cast<size_t>(it->i)];
                    const double distance = std::hypot(b.x - a.x, b.z - a.z);
                    const double overlap = radius_of(c, static_cast<size_t>(e.i)) + radius_of(c, static_cast<size_t>(it->i)) - distance;
                    if (!(overlap > max_overlap)) continue;
                    ++pairs;
                    const bool worse = overlap > worst || (overlap == worst && std::tie(e.i, it->i) < std::tie(wi, wj));
                    if (worse) worst = overlap, worst_distance = distance, wi = e.i, wj = it->i;
                }
            }
    }
    if (pairs == 0) return;
    throw InvalidParameter(source + ": grains " + std::to_string(wi) + " and " + std::to_string(wj) + " (atom ids " +
                               std::to_string(wi + 1) + " and " + std::to_string(wj + 1) + ") overlap",
                           format_value(worst),
                           "at most max_overlap = " + format_value(max_overlap) + " d (their centres are " +
                               format_value(worst_distance) + " d apart, their radii " + format_value(radius_of(c, static_cast<size_t>(wi))) +
                               " and " + format_value(radius_of(c, static_cast<size_t>(wj))) + " d; " + std::to_string(pairs) +
                               (pairs == 1 ? " pair overlaps" : " pairs overlap") + " more than max_overlap)");
}

}  // namespace

void validate_start_configuration(const Configuration& c, const PileDef& pile, int32_t grain_count,
                                  const std::string& source) {
    const size_t n = c.grains.size();
    if (n != static_cast<size_t>(std::max(grain_count, 0)))
        throw InvalidParameter(source + ": grain count", std::to_string(n),
                               std::to_string(grain_count) + " (the grains of the pile it starts)");
    require_same(source, "grain diameter", c.grain_diameter, pile.grain_diameter, "the pile's grain diameter");
    // Per-grain sizes (a polydisperse start): one diameter and one mass per grain,
    // and the lightest grain's contact must be resolved by the pile's time step.
    try {
        validate_sizes(c);
    } catch (const InvalidParameter& e) {
        throw InvalidParameter(source + ": " + e.parameter(), e.value(), e.expected());
    }
    if (!c.masses.empty()) {
        const size_t k = static_cast<size_t>(std::min_element(c.masses.begin(), c.masses.end()) - c.masses.begin());
        try {
            validate_time_step(pile, c.masses[k]);
        } catch (const InvalidParameter& e) {
            throw InvalidParameter(source + ": " + e.parameter(), e.value(),
                                   e.expected() + ", for its lightest grain, " + grain_name(k) + " of mass " +
                                       format_value(c.masses[k]) + " m");
        }
    }
    require_same(source, "box width", c.box_width, pile.box_width, "the pile's side walls");
    require_finite(source + ": floor height box_z", c.box_z);
    for (size_t i = 0; i < n; ++i) {
        const GrainState& g = c.grains[i];
        for (const auto& [v, name] : {std::pair{g.x, "x"}, {g.z, "z"}, {g.theta, "theta"}, {g.vx, "vx"}, {g.vz, "vz"},
                                      {g.omega, "omega"}})
            require_finite(source + ": " + grain_name(i) + " " + name, v);
    }
    const double L = pile.box_width;
    int64_t outside = 0;
    size_t first = n;
    std::string bound;
    for (size_t i = 0; i < n; ++i) {
        const GrainState& g = c.grains[i];
        const double reach = radius_of(c, i) - pile.max_overlap;
        const char* why = g.x < reach                ? "the left wall x = 0"
                          : g.x > L - reach          ? "the right wall x = L"
                          : g.z - c.box_z < reach    ? "the floor z = box_z"
                                                     : nullptr;
        if (why == nullptr) continue;
        if (outside++ == 0) first = i, bound = why;
    }
    if (outside > 0) {
        const GrainState& g = c.grains[first];
        const double reach = radius_of(c, first) - pile.max_overlap;
        throw InvalidParameter(
            source + ": " + grain_name(first) + " centre (x, z)", "(" + format_value(g.x) + ", " + format_value(g.z) + ")",
            "at least its radius - max_overlap = " + format_value(reach) + " d from " + bound + " (inside " +
                format_value(reach) + " <= x <= " + format_value(L - reach) + ", z >= " + format_value(c.box_z + reach) +
                "; " + std::to_string(outside) + (outside == 1 ? " grain is" : " grains are") + " outside)");
    }
    check_overlaps(c, pile.max_overlap, source);
}

}  // namespace arches
