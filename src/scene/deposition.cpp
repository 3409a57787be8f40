// Dilute, overlap-free random start by random sequential addition.
#include <algorithm>
#include <cmath>
#include <vector>

#include "arches/errors.h"
#include "arches/rng.h"
#include "arches/scene.h"

namespace arches {

namespace {
// Xored into the deposition's seed for the stream of the diameters [-].
constexpr uint64_t kSizeStream = 0x73697a6573747265ULL;  // "sizestre"
}  // namespace

void validate(const DepositionDef& def) {
    if (def.grain_count <= 0)
        throw InvalidParameter("grain_count", std::to_string(def.grain_count), "an integer >= 1");
    if (!(def.packing_fraction > 0.0 && def.packing_fraction <= 0.5))
        throw InvalidParameter("deposition.packing_fraction", format_value(def.packing_fraction),
                               "0 < phi <= 0.5 (random sequential addition jams near 0.547)");
    if (!(def.min_gap >= 0.0 && def.min_gap < 1.0))
        throw InvalidParameter("deposition.min_gap", format_value(def.min_gap), "0 <= gap < 1 grain diameter");
    if (!(def.max_speed >= 0.0 && std::isfinite(def.max_speed)))
        throw InvalidParameter("deposition.max_speed", format_value(def.max_speed), "a finite speed >= 0");
    validate(def.sizes);
}

void deposit_dilute(Pile& pile, const DepositionDef& def) {
    validate(def);
    if (pile.grain_count() != 0)
        throw InvalidParameter("pile", std::to_string(pile.grain_count()) + " grains", "an empty pile to deposit into");
    const double d = pile.def().grain_diameter, L = pile.def().box_width;
    const bool sized = def.sizes.kind != SizeDistributionKind::Monodisperse;
    Rng size_rng(def.seed ^ kSizeStream);
    const std::vector<double> D = sized ? draw_diameters(def.sizes, def.grain_count, d, size_rng)
                                        : std::vector<double>(static_cast<size_t>(def.grain_count), d);
    const std::vector<double> M = grain_masses(D, d, pile.def().grain_mass, def.mass_rule);
    // Monodisperse: R_k = R, so every expression below is the one-size arithmetic (R + R == d exactly).
    const double d_max = *std::max_element(D.begin(), D.end()), R_max = 0.5 * d_max;
    const double gap = def.min_gap * d;
    if (L - R_max - gap < R_max + gap)
        throw InvalidParameter("box_width", format_value(L), "at least one grain diameter plus twice min_gap");
    double area;
    if (sized) {
        area = 0.0;
        for (const double dk : D) area += M_PI * (0.5 * dk) * (0.5 * dk);
    } else {
        const double R = 0.5 * d;
        area = def.grain_count * M_PI * R * R;
    }
    const double height = area / (def.packing_fraction * L);
    const double z_hi = R_max + gap + std::max(height, d_max);

    // Cell grid of side >= the largest contact distance plus the gap: a new grain is
    // checked against 3x3 cells.
    const double cell = d_max + gap;
    const int nx = std::max(1, static_cast<int>(std::floor(L / cell)));
    const int nz = std::max(1, static_cast<int>(std::floor((z_hi + d) / cell)));
    const double cw = L / nx, ch = (z_hi + d) / nz;
    std::vector<std::vector<int32_t>> cells(static_cast<size_t>(nx) * nz);
    std::vector<double> px, pz;
    Rng rng(def.seed);
    const int64_t max_attempts = 10000LL * def.grain_count + 100000;
    int64_t attempts = 0;
    while (static_cast<int32_t>(px.size()) < def.grain_count) {
        if (++attempts > max_attempts)
            throw InvalidParameter("deposition.packing_fraction", format_value(def.packing_fraction),
                                   "a dilute enough start: random sequential addition found no free spot");
        const double R = 0.5 * D[px.size()];
        const double x = rng.uniform(R + gap, L - R - gap), z = rng.uniform(R + gap, z_hi);
        const int cx = std::min(nx - 1, static_cast<int>(x / cw)), cz = std::min(nz - 1, static_cast<int>(z / ch));
        bool free = true;
        for (int a = std::max(0, cx - 1); a <= std::min(nx - 1, cx + 1) && free; ++a)
            for (int b = std::max(0, cz - 1); b <= std::min(nz - 1, cz + 1) && free; ++b)
                for (int32_t k : cells[static_cast<size_t>(b) * nx + a]) {
                    const double dx = px[k] - x, dz = pz[k] - z;
                    const double min_dist = (0.5 * D[k] + R) + gap;
                    if (dx * dx + dz * dz < min_dist * min_dist) {
                        free = false;
                        break;
                    }
                }
        if (!free) continue;
        cells[static_cast<size_t>(cz) * nx + cx].push_back(static_cast<int32_t>(px.size()));
        px.push_back(x);
        pz.push_back(z);
    }
    for (size_t k = 0; k < px.size(); ++k) {
        GrainInit g;
        g.x = px[k];
        g.z = pz[k];
        g.vx = rng.uniform(-def.max_speed, def.max_speed);
        g.vz = rng.uniform(-def.max_speed, def.max_speed);
        if (sized) {
            g.diameter = D[k];
            g.mass = M[k];
        }
        pile.add_grain(g);
    }
}

}  // namespace arches
