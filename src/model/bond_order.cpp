// Bond-orientational order psi6 on a cell grid (see arches/bond_order.h).
#include "arches/bond_order.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/errors.h"

namespace arches {
namespace {

// The cells of a uniform grid over the grains' bounding box, as a compressed
// list: grains of cell c are items[start[c] .. start[c + 1]), in increasing index.
struct CellGrid {
    double x0 = 0.0, z0 = 0.0, cell = 1.0;
    int64_t nx = 1, nz = 1;
    std::vector<int64_t> start;
    std::vector<int32_t> items;

    int64_t column(double x) const { return std::clamp<int64_t>(static_cast<int64_t>((x - x0) / cell), 0, nx - 1); }
    int64_t row(double z) const { return std::clamp<int64_t>(static_cast<int64_t>((z - z0) / cell), 0, nz - 1); }
};

// Cells at least `cutoff` wide, so that all neighbours of a grain lie in its own
// cell or the eight around it. The cell is widened if needed so that the grid has
// at most ~3N cells whatever the spread of the grains (a far-flung grain would
// otherwise ask for a huge, nearly empty grid): then the area, the width and the
// height of the box are each at most N cells.
CellGrid build_grid(const std::vector<GrainState>& grains, double cutoff) {
    CellGrid g;
    double x1 = grains.front().x, z1 = grains.front().z;
    g.x0 = x1;
    g.z0 = z1;
    for (const GrainState& s : grains) {
        g.x0 = std::min(g.x0, s.x);
        g.z0 = std::min(g.z0, s.z);
        x1 = std::max(x1, s.x);
        z1 = std::max(z1, s.z);
    }
    const double w = x1 - g.x0, h = z1 - g.z0, n = static_cast<double>(grains.size());
    g.cell = std::max({cutoff, std::sqrt(w * h / n), std::max(w, h) / n});
    g.nx = static_cast<int64_t>(w / g.cell) + 1;
    g.nz = static_cast<int64_t>(h / g.cell) + 1;
    const size_t cells = static_cast<size_t>(g.nx * g.nz);
    g.start.assign(cells + 1, 0);
    std::vector<int64_t> cell_of(grains.size());
    for (size_t i = 0; i < grains.size(); ++i) {
        cell_of[i] = g.row(grains[i].z) * g.nx + g.column(grains[i].x);
        ++g.start[static_cast<size_t>(cell_of[i]) + 1];
    }
    for (size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
    g.items.resize(grains.size());
    std::vector<int64_t> fill(g.start.begin(), g.start.end() - 1);
    for (size_t i = 0; i < grains.size(); ++i)
        g.items[static_cast<size_t>(fill[static_cast<size_t>(cell_of[i])]++)] = static_cast<int32_t>(i);
    return g;
}

// Calls f(i, near) for every grain i, `near` its neighbours in increasing index.
// One diameter: |r_ij| < cutoff. Per-grain diameters: |r_ij| < cutoff (d_i + d_j) / 2
// (the cutoff in units of the pair's contact distance), on cells of cutoff x the
// largest diameter.
template <class F>
void for_each_neighbourhood(const Configuration& config, const BondOrderDef& def, F&& f) {
    validate(def);
    validate_sizes(config);
    const std::vector<GrainState>& grains = config.grains;
    if (grains.empty()) return;
    for (size_t i = 0; i < grains.size(); ++i) {
        if (!std::isfinite(grains[i].x))
            throw InvalidParameter("configuration.grains[" + std::to_string(i) + "].x", format_value(grains[i].x),
                                   "a finite number");
        if (!std::isfinite(grains[i].z))
            throw InvalidParameter("configuration.grains[" + std::to_string(i) + "].z", format_value(grains[i].z),
                                   "a finite number");
    }
    const bool sized = !config.diameters.empty();
    const double cut2 = def.neighbour_cutoff * def.neighbour_cutoff;
    const CellGrid grid = build_grid(grains, def.neighbour_cutoff * (sized ? largest_diameter(config) : 1.0));
    std::vector<int32_t> near;
    for (size_t i = 0; i < grains.size(); ++i) {
        const GrainState& a = grains[i];
        const int64_t cx = grid.column(a.x), cz = grid.row(a.z);
        near.clear();
        for (int64_t rz = std::max<int64_t>(cz - 1, 0); rz <= std::min(cz + 1, grid.nz - 1); ++rz)
            for (int64_t rx = std::max<int64_t>(cx - 1, 0); rx <= std::min(cx + 1, grid.nx - 1); ++rx) {
                const size_t c = static_cast<size_t>(rz * grid.nx + rx);
                for (int64_t k = grid.start[c]; k < grid.start[c + 1]; ++k) {
                    const int32_t j = grid.items[static_cast<size_t>(k)];
                    if (static_cast<size_t>(j) == i) continue;
                    const double dx = grains[static_cast<size_t>(j)].x - a.x;
                    const double dz = grains[static_cast<size_t>(j)].z - a.z;
                    if (!sized) {
                        if (dx * dx + dz * dz < cut2) near.push_back(j);
                    } else {
                        const double contact = 0.5 * (config.diameters[i] + config.diameters[static_cast<size_t>(j)]);
                        if (dx * dx + dz * dz < cut2 * contact * contact) near.push_back(j);
                    }
                }
            }
        // Increasing j: the same sum, in the same order, whatever the grid.
        std::sort(near.begin(), near.end());
        f(i, near);
    }
}

}  // namespace

void validate(const BondOrderDef& def) {
    require_positive("bond_order.neighbour_cutoff", def.neighbour_cutoff);
    if (!(def.crystalline_threshold >= 0.0 && def.crystalline_threshold < 1.0))
        throw InvalidParameter("bond_order.crystalline_threshold", format_value(def.crystalline_threshold),
                               "0 <= t < 1 (|psi6| <= 1)");
}

std::vector<GrainBondOrder> grain_bond_order(const Configuration& config, const BondOrderDef& def) {
    const std::vector<GrainState>& grains = config.grains;
    std::vector<GrainBondOrder> out(grains.size());
    const std::vector<uint8_t> large = large_species(config);  // empty if monodisperse
    for_each_neighbourhood(config, def, [&](size_t i, const std::vector<int32_t>& near) {
        const GrainState& a = grains[i];
        std::complex<double> sum(0.0, 0.0);
        for (const int32_t j : near) {
            const double dx = grains[static_cast<size_t>(j)].x - a.x;
            const double dz = grains[static_cast<size_t>(j)].z - a.z;
            // exp(6 i theta) = u^6 with u = (dx + i dz) / r: no trigonometry.
            const std::complex<double> u = std::complex<double>(dx, dz) / std::sqrt(dx * dx + dz * dz);
            const std::complex<double> u3 = u * u * u;
            sum += u3 * u3;
        }
        GrainBondOrder& g = out[i];
        g.neighbours = static_cast<int32_t>(near.size());
        if (!large.empty())
            for (const int32_t j : near) g.unlike_neighbours += large[i] != large[static_cast<size_t>(j)];
        g.psi6 = sum / static_cast<double>(std::max<size_t>(near.size(), 6));
    });
    return out;
}

std::vector<uint8_t> large_species(const Configuration& config) {
    validate_sizes(config);
    if (config.diameters.empty()) return {};
    double mean = 0.0;
    for (double d : config.diameters) mean += d / static_cast<double>(config.diameters.size());
    std::vector<uint8_t> large(config.diameters.size());
    for (size_t i = 0; i < large.size(); ++i) large[i] = config.diameters[i] > mean ? 1 : 0;
    return large;
}

NeighbourMixing neighbour_mixing(const std::vector<GrainBondOrder>& per_grain, const std::vector<uint8_t>& large) {
    NeighbourMixing m;
    if (large.empty()) return m;
    if (large.size() != per_grain.size())
        throw InvalidParameter("species", std::to_string(large.size()) + " grains",
                               "one per grain of the bond order (" + std::to_string(per_grain.size()) + ")");
    // The neighbour relation is symmetric: each bond is counted from both ends.
    int64_t ends = 0, unlike_ends = 0, n_large = 0;
    for (size_t i = 0; i < large.size(); ++i) {
        ends += per_grain[i].neighbours;
        unlike_ends += per_grain[i].unlike_neighbours;
        n_large += large[i];
    }
    const double x = static_cast<double>(n_large) / static_cast<double>(large.size());
    m.large_fraction = x;
    if (ends > 0) m.unlike_fraction = static_cast<double>(unlike_ends) / static_cast<double>(ends);
    m.random_unlike_fraction = 2.0 * x * (1.0 - x);
    if (m.random_unlike_fraction > 0.0) m.mixing_index = m.unlike_fraction / m.random_unlike_fraction;
    return m;
}

NeighbourMixing neighbour_mixing(const Configuration& config, const BondOrderDef& def) {
    const std::vector<uint8_t> large = large_species(config);
    if (large.empty()) return {};
    return neighbour_mixing(grain_bond_order(config, def), large);
}

BondOrderSummary summarize_bond_order(const std::vector<GrainBondOrder>& per_grain,
                                      const std::vector<int32_t>& grains, const BondOrderDef& def) {
    validate(def);
    BondOrderSummary s;
    if (grains.empty()) return s;
    double modulus = 0.0, neighbours = 0.0;
    int64_t crystalline = 0;
    std::complex<double> mean(0.0, 0.0);
    for (const int32_t i : grains) {
        if (i < 0 || static_cast<size_t>(i) >= per_grain.size())
            throw InvalidParameter("bond_order grain index", std::to_string(i),
                                   "0 <= i < " + std::to_string(per_grain.size()));
        const GrainBondOrder& g = per_grain[static_cast<size_t>(i)];
        const double m = g.modulus();
        modulus += m;
        crystalline += m > def.crystalline_threshold ? 1 : 0;
        mean += g.psi6;
        neighbours += g.neighbours;
    }
    const double n = static_cast<double>(grains.size());
    s.grains = static_cast<int32_t>(grains.size());
    s.mean_modulus = modulus / n;
    s.crystalline_fraction = static_cast<double>(crystalline) / n;
    s.global_order = std::abs(mean / n);
    s.mean_neighbours = neighbours / n;
    return s;
}

BondOrderSummary measure_bond_order(const Configuration& config, const BondOrderDef& def, double z_lo, double z_hi) {
    const std::vector<GrainBondOrder> per_grain = grain_bond_order(config, def);
    std::vector<int32_t> band;
    for (size_t i = 0; i < config.grains.size(); ++i)
        if (config.grains[i].z >= z_lo && config.grains[i].z <= z_hi) band.push_back(static_cast<int32_t>(i));
    return summarize_bond_order(per_grain, band, def);
}

}  // namespace arches
