// Minimum of phi(Gamma) by a local parabola in ln Gamma (see arches/analysis_report.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "arches/analysis_report.h"
#include "arches/normal_distribution.h"
#include "arches/rng.h"

namespace arches {
namespace {

// Weighted least squares for phi = a + b u + c u^2; returns false if singular.
bool fit_parabola(const std::vector<double>& u, const std::vector<double>& y, const std::vector<double>& w,
                  std::array<double, 3>& coef) {
    double m[3][4] = {};
    for (size_t k = 0; k < u.size(); ++k) {
        const double p[3] = {1.0, u[k], u[k] * u[k]};
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) m[r][c] += w[k] * p[r] * p[c];
            m[r][3] += w[k] * p[r] * y[k];
        }
    }
    for (int col = 0; col < 3; ++col) {  // Gaussian elimination with partial pivoting
        int piv = col;
        for (int r = col + 1; r < 3; ++r)
            if (std::fabs(m[r][col]) > std::fabs(m[piv][col])) piv = r;
        if (std::fabs(m[piv][col]) < 1e-300) return false;
        for (int c = 0; c < 4; ++c) std::swap(m[col][c], m[piv][c]);
        for (int r = 0; r < 3; ++r) {
            if (r == col) continue;
            const double f = m[r][col] / m[col][col];
            for (int c = col; c < 4; ++c) m[r][c] -= f * m[col][c];
        }
    }
    for (int r = 0; r < 3; ++r) coef[static_cast<size_t>(r)] = m[r][3] / m[r][r];
    return std::isfinite(coef[0]) && std::isfinite(coef[1]) && std::isfinite(coef[2]);
}

}  // namespace

GammaMin locate_gamma_min(const std::vector<PointResult>& points, int32_t half_window, int32_t replicates,
                          uint64_t seed) {
    GammaMin out;
    std::vector<size_t> order;
    for (size_t k = 0; k < points.size(); ++k)
        if (std::isfinite(points[k].phi.mean) && points[k].gamma > 0.0) order.push_back(k);
    if (order.empty()) {
        out.value = out.uncertainty = std::nan("");
        out.method = "none";
        return out;
    }
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return points[a].gamma < points[b].gamma; });
    size_t best = 0;
    for (size_t k = 1; k < order.size(); ++k)
        if (points[order[k]].phi.mean < points[order[best]].phi.mean) best = k;
    auto grid = [&]() {
        out.method = "grid";
        out.value = points[order[best]].gamma;
        double gap = std::numeric_limits<double>::infinity();
        if (best > 0) gap = std::min(gap, out.value - points[order[best - 1]].gamma);
        if (best + 1 < order.size()) gap = std::min(gap, points[order[best + 1]].gamma - out.value);
        out.uncertainty = std::isfinite(gap) ? 0.5 * gap : std::nan("");
        out.nearest_point = static_cast<int32_t>(order[best]);
        out.points_used = 1;
        return out;
    };
    if (order.size() < 3 || best == 0 || best + 1 == order.size()) return grid();
    const size_t lo = best >= static_cast<size_t>(half_window) ? best - half_window : 0;
    const size_t hi = std::min(order.size() - 1, best + static_cast<size_t>(half_window));
    std::vector<double> u, y, sem, w;
    bool have_sems = true;
    for (size_t k = lo; k <= hi; ++k) {
        const PointResult& p = points[order[k]];
        u.push_back(std::log(p.gamma));
        y.push_back(p.phi.mean);
        sem.push_back(p.phi.sem);
        have_sems = have_sems && std::isfinite(p.phi.sem) && p.phi.sem > 0.0;
    }
    for (double s : sem) w.push_back(have_sems ? 1.0 / (s * s) : 1.0);
    std::array<double, 3> coef{};
    if (!fit_parabola(u, y, w, coef) || !(coef[2] > 0.0)) return grid();
    const double u_min = -coef[1] / (2.0 * coef[2]);
    out.method = "parabola_ln_gamma";
    out.value = std::exp(u_min);
    out.points_used = static_cast<int32_t>(u.size());
    // Parametric bootstrap of the fitted minimum; replicates whose parabola opens
    // downwards have no minimum and are dropped.
    if (have_sems && replicates > 1) {
        Rng rng(seed);
        std::vector<double> values;
        std::vector<double> yr(y.size());
        std::array<double, 3> cr{};
        for (int32_t r = 0; r < replicates; ++r) {
            for (size_t k = 0; k < y.size(); ++k) yr[k] = y[k] + sem[k] * standard_normal_deviate(rng);
            if (fit_parabola(u, yr, w, cr) && cr[2] > 0.0) values.push_back(std::exp(-cr[1] / (2.0 * cr[2])));
        }
        if (values.size() > 1) {
            // Robust spread (half the central 68% range) so that a few nearly flat
            // replicates with far-away minima do not dominate.
            std::sort(values.begin(), values.end());
            auto q = [&](double p) { return values[static_cast<size_t>(p * static_cast<double>(values.size() - 1))]; };
            out.uncertainty = 0.5 * (q(0.84) - q(0.16));
        } else {
            out.uncertainty = std::nan("");
        }
    } else {
        out.uncertainty = std::nan("");
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t k : order)
        if (std::fabs(std::log(points[k].gamma) - u_min) < nearest) {
            nearest = std::fabs(std::log(points[k].gamma) - u_min);
            out.nearest_point = static_cast<int32_t>(k);
        }
    return out;
}

}  // namespace arches
