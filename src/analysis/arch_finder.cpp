// Arches as connected components of the MSC graph (see arches/arch_finder.h).
#include "arches/arch_finder.h"

#include <algorithm>

namespace arches {

double arch_span(const Configuration& config, const std::vector<int32_t>& grains) {
    if (grains.empty()) return 0.0;
    if (config.diameters.empty()) {  // one diameter: centres' extent + d, the arithmetic of published results
        double lo = config.grains[static_cast<size_t>(grains.front())].x, hi = lo;
        for (int32_t g : grains) {
            lo = std::min(lo, config.grains[static_cast<size_t>(g)].x);
            hi = std::max(hi, config.grains[static_cast<size_t>(g)].x);
        }
        return hi - lo + config.grain_diameter;
    }
    double lo = 1.0e300, hi = -1.0e300;  // each grain's own edges
    for (int32_t g : grains) {
        const double x = config.grains[static_cast<size_t>(g)].x, r = radius_of(config, static_cast<size_t>(g));
        lo = std::min(lo, x - r);
        hi = std::max(hi, x + r);
    }
    return hi - lo;
}

ArchStructure find_arches(const Configuration& config, const Supports& supports, SupportRule rule) {
    const size_t n = config.grains.size();
    ArchStructure out;
    out.is_msc.assign(config.contacts.size(), 0);
    out.arch_of_grain.assign(n, -1);
    std::vector<std::vector<int32_t>> neighbours(n);  // MSC contact indices per grain
    for (size_t k = 0; k < config.contacts.size(); ++k) {
        const ContactState& c = config.contacts[k];
        if (is_wall(c.j)) continue;
        const int32_t kk = static_cast<int32_t>(k);
        if (supports.supports(c.i, kk, rule) && supports.supports(c.j, kk, rule)) {
            out.is_msc[k] = 1;
            ++out.msc_count;
            neighbours[static_cast<size_t>(c.i)].push_back(kk);
            neighbours[static_cast<size_t>(c.j)].push_back(kk);
        }
    }
    // Depth-first search from every unvisited grain that has an MSC; seeds are
    // taken in ascending index so arches come out ordered by their smallest grain.
    std::vector<int32_t> stack;
    for (size_t seed = 0; seed < n; ++seed) {
        if (neighbours[seed].empty() || out.arch_of_grain[seed] >= 0) continue;
        const int32_t id = static_cast<int32_t>(out.arches.size());
        Arch arch;
        out.arch_of_grain[seed] = id;
        stack.assign(1, static_cast<int32_t>(seed));
        while (!stack.empty()) {
            const int32_t g = stack.back();
            stack.pop_back();
            arch.grains.push_back(g);
            for (int32_t k : neighbours[static_cast<size_t>(g)]) {
                const ContactState& c = config.contacts[static_cast<size_t>(k)];
                const int32_t other = c.i == g ? c.j : c.i;
                if (other != g && out.arch_of_grain[static_cast<size_t>(other)] < 0) {
                    out.arch_of_grain[static_cast<size_t>(other)] = id;
                    stack.push_back(other);
                }
                if (c.i == g) arch.msc_contacts.push_back(k);  // each MSC once, from its i side
            }
        }
        std::sort(arch.grains.begin(), arch.grains.end());
        std::sort(arch.msc_contacts.begin(), arch.msc_contacts.end());
        arch.span = arch_span(config, arch.grains);
        out.grains_in_arches += arch.size();
        out.arches.push_back(std::move(arch));
    }
    return out;
}

}  // namespace arches
