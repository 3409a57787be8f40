// Minimum of phi(Gamma) by a local parabola in ln Gamma, from one chain or from
// replicas per Gamma point (see arches/analysis_report.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "arches/analysis_report.h"
#include "arches/errors.h"
#include "arches/normal_distribution.h"
#include "arches/replica_statistics.h"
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

// Half the central 68% range of `values` (sorted here): one standard deviation
// for a normal spread, robust against a few nearly flat replicates whose
// minima lie far away. NaN for fewer than 2 values.
double half_central_68_range(std::vector<double>& values) {
    if (values.size() < 2) return std::nan("");
    std::sort(values.begin(), values.end());
    auto q = [&](double p) { return values[static_cast<size_t>(p * static_cast<double>(values.size() - 1))]; };
    return 0.5 * (q(0.84) - q(0.16));
}

// The grid point `best` of the ascending `sorted_gamma` as the minimum, with half
// the distance to its nearest neighbour (NaN if it has none) as uncertainty.
GammaMin grid_estimate(const std::vector<double>& sorted_gamma, size_t best, int32_t input_index) {
    GammaMin out;
    out.method = "grid";
    out.value = sorted_gamma[best];
    double gap = std::numeric_limits<double>::infinity();
    if (best > 0) gap = std::min(gap, out.value - sorted_gamma[best - 1]);
    if (best + 1 < sorted_gamma.size()) gap = std::min(gap, sorted_gamma[best + 1] - out.value);
    out.uncertainty = std::isfinite(gap) ? 0.5 * gap : std::nan("");
    out.nearest_point = input_index;
    out.points_used = 1;
    return out;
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
        std::vector<double> sorted_gamma;
        for (size_t k : order) sorted_gamma.push_back(points[k].gamma);
        return grid_estimate(sorted_gamma, best, static_cast<int32_t>(order[best]));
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
        out.uncertainty = half_central_68_range(values);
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

namespace {

// One Gamma point of locate_gamma_min_from_replicas, in ascending Gamma.
struct ReplicaPoint {
    double u = 0.0;                   // ln Gamma
    double gamma = 0.0;
    double mean = 0.0;                // equal-weight mean of the replica means
    double sem = 0.0;                 // summarize_replicas' reported sem
    std::vector<double> means;        // the replica means (resampled when there are >= 2)
    int32_t input = -1;               // index into the caller's gamma
    bool parametric() const { return means.size() == 1 && std::isfinite(sem) && sem > 0.0; }
    bool has_spread() const { return means.size() >= 2 || parametric(); }
};

// The curve's points and the steps locate_gamma_min takes on them: lowest point,
// window, weights, fit.
class ReplicaCurve {
public:
    ReplicaCurve(std::vector<ReplicaPoint> points, int32_t half_window)
        : p_(std::move(points)), half_window_(static_cast<size_t>(half_window)) {}
    size_t size() const { return p_.size(); }
    const ReplicaPoint& operator[](size_t k) const { return p_[k]; }

    size_t lowest(const std::vector<double>& y) const {
        size_t best = 0;
        for (size_t k = 1; k < y.size(); ++k)
            if (y[k] < y[best]) best = k;
        return best;
    }
    bool interior(size_t best) const { return p_.size() >= 3 && best > 0 && best + 1 < p_.size(); }
    std::pair<size_t, size_t> window(size_t best) const {
        return {best >= half_window_ ? best - half_window_ : 0, std::min(p_.size() - 1, best + half_window_)};
    }
    // The window's 1/sem^2 weights, or equal weights if some sem is unusable (as locate_gamma_min).
    std::vector<double> weights(size_t lo, size_t hi) const {
        bool have = true;
        for (size_t k = lo; k <= hi; ++k) have = have && std::isfinite(p_[k].sem) && p_[k].sem > 0.0;
        std::vector<double> w;
        for (size_t k = lo; k <= hi; ++k) w.push_back(have ? 1.0 / (p_[k].sem * p_[k].sem) : 1.0);
        return w;
    }
    // Vertex u of the parabola fitted to y[lo..hi]; false if it opens downwards or is singular.
    bool vertex(size_t lo, size_t hi, const std::vector<double>& y, const std::vector<double>& w, double& u_min) const {
        std::vector<double> u, yw;
        for (size_t k = lo; k <= hi; ++k) {
            u.push_back(p_[k].u);
            yw.push_back(y[k]);
        }
        std::array<double, 3> coef{};
        if (!fit_parabola(u, yw, w, coef) || !(coef[2] > 0.0)) return false;
        u_min = -coef[1] / (2.0 * coef[2]);
        return true;
    }
    // The full procedure on the point values y: does it find an interior minimum?
    bool has_interior_minimum(const std::vector<double>& y) const {
        const size_t best = lowest(y);
        if (!interior(best)) return false;
        const auto [lo, hi] = window(best);
        double u_min = 0.0;
        return vertex(lo, hi, y, weights(lo, hi), u_min);
    }

private:
    std::vector<ReplicaPoint> p_;
    size_t half_window_;
};

// A bootstrap value of point p: the mean of its replica means resampled with
// replacement, a N(mean, sem) draw for a single replica, or the mean itself.
double resampled_value(const ReplicaPoint& p, Rng& rng) {
    if (p.means.size() >= 2) {
        double s = 0.0;
        for (size_t i = 0; i < p.means.size(); ++i) s += p.means[static_cast<size_t>(rng.below(p.means.size()))];
        return s / static_cast<double>(p.means.size());
    }
    if (p.parametric()) return p.mean + p.sem * standard_normal_deviate(rng);
    return p.mean;
}

// Seed offset of the stream for the points outside the fitted window (so the
// window's stream is exactly locate_gamma_min's).
constexpr uint64_t kOutsideStream = 0x6a09e667f3bcc909ULL;

}  // namespace

GammaMinReplicas locate_gamma_min_from_replicas(const std::vector<double>& gamma,
                                                const std::vector<std::vector<SeriesSummary>>& phi_replicas,
                                                int32_t half_window, int32_t replicates, uint64_t seed) {
    if (phi_replicas.size() != gamma.size())
        throw InvalidParameter("locate_gamma_min_from_replicas phi_replicas.size()",
                               std::to_string(phi_replicas.size()),
                               std::to_string(gamma.size()) + " (one list of replicas per Gamma)");
    if (half_window < 1)
        throw InvalidParameter("locate_gamma_min_from_replicas half_window", std::to_string(half_window), ">= 1");
    if (replicates < 0)
        throw InvalidParameter("locate_gamma_min_from_replicas replicates", std::to_string(replicates), ">= 0");
    std::vector<ReplicaPoint> points;
    for (size_t k = 0; k < gamma.size(); ++k) {
        if (!(std::isfinite(gamma[k]) && gamma[k] > 0.0))
            throw InvalidParameter("locate_gamma_min_from_replicas gamma[" + std::to_string(k) + "]",
                                   format_value(gamma[k]), "a finite number > 0 [g]");
        const ReplicaSummary rs = summarize_replicas(phi_replicas[k]);
        if (rs.replicas == 0) continue;
        ReplicaPoint p;
        p.u = std::log(gamma[k]);
        p.gamma = gamma[k];
        p.mean = rs.mean;
        p.sem = rs.sem;
        p.input = static_cast<int32_t>(k);
        for (const SeriesSummary& s : phi_replicas[k])
            if (!std::isnan(s.mean)) p.means.push_back(s.mean);
        points.push_back(std::move(p));
    }
    GammaMinReplicas out;
    if (points.empty()) {
        out.estimate.value = out.estimate.uncertainty = std::nan("");
        out.estimate.method = "none";
        out.interior_fraction = std::nan("");
        out.bootstrap = "none";
        return out;
    }
    std::sort(points.begin(), points.end(),
              [](const ReplicaPoint& a, const ReplicaPoint& b) { return a.gamma < b.gamma; });
    const ReplicaCurve curve(std::move(points), half_window);
    const size_t n = curve.size();
    std::vector<double> y(n), sorted_gamma(n);
    for (size_t k = 0; k < n; ++k) {
        y[k] = curve[k].mean;
        sorted_gamma[k] = curve[k].gamma;
    }

    // The estimate, as locate_gamma_min.
    const size_t best = curve.lowest(y);
    const auto [lo, hi] = curve.window(best);
    const std::vector<double> w = curve.weights(lo, hi);
    double u_min = 0.0;
    const bool parabola = curve.interior(best) && curve.vertex(lo, hi, y, w, u_min);
    if (parabola) {
        out.estimate.method = "parabola_ln_gamma";
        out.estimate.value = std::exp(u_min);
        out.estimate.points_used = static_cast<int32_t>(hi - lo + 1);
        double nearest = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < n; ++k)
            if (std::fabs(curve[k].u - u_min) < nearest) {
                nearest = std::fabs(curve[k].u - u_min);
                out.estimate.nearest_point = curve[k].input;
            }
        out.estimate.uncertainty = std::nan("");
    } else {
        out.estimate = grid_estimate(sorted_gamma, best, curve[best].input);
    }

    // The bootstrap.
    size_t resampled = 0, drawn = 0;
    for (size_t k = 0; k < n; ++k) {
        resampled += curve[k].means.size() >= 2;
        drawn += curve[k].parametric();
    }
    out.bootstrap = replicates < 2 || resampled + drawn == 0 ? "none"
                    : resampled == n                         ? "replicas"
                    : drawn == n                             ? "within_chain"
                                                             : "mixed";
    if (out.bootstrap == "none") {
        out.interior_fraction = n < 3 ? 0.0 : std::nan("");
        return out;
    }
    bool window_spread = parabola;
    for (size_t k = lo; k <= hi && parabola; ++k) window_spread = window_spread && curve[k].has_spread();
    Rng window_rng(seed), outside_rng(seed ^ kOutsideStream);
    std::vector<double> yr(n), minima;
    int32_t interior = 0;
    for (int32_t r = 0; r < replicates; ++r) {
        // The window's points first, in order, from their own stream: with one
        // replica at every point these are locate_gamma_min's draws exactly.
        for (size_t k = 0; k < n; ++k)
            if (parabola && k >= lo && k <= hi) yr[k] = resampled_value(curve[k], window_rng);
        for (size_t k = 0; k < n; ++k)
            if (!(parabola && k >= lo && k <= hi)) yr[k] = resampled_value(curve[k], outside_rng);
        double ur = 0.0;
        if (window_spread && curve.vertex(lo, hi, yr, w, ur)) minima.push_back(std::exp(ur));
        interior += curve.has_interior_minimum(yr);
    }
    out.replicates_used = static_cast<int32_t>(minima.size());
    if (window_spread) out.estimate.uncertainty = half_central_68_range(minima);
    out.interior_fraction = static_cast<double>(interior) / static_cast<double>(replicates);
    return out;
}

}  // namespace arches
