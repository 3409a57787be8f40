// Student-t CDF and quantile (arches/student_t.h).
#include "arches/student_t.h"

#include <cmath>
#include <map>
#include <mutex>
#include <utility>

#include "arches/errors.h"

namespace arches {

namespace {

constexpr int kIntervals = 4000;  // even: Simpson's rule

// The t density times dx/du at x = tan(u).
double density_in_u(double u, double dof, double log_c) {
    const double x = std::tan(u);
    return std::exp(log_c - 0.5 * (dof + 1.0) * std::log1p(x * x / dof)) * (1.0 + x * x);
}

}  // namespace

double student_t_cdf(double x, double dof) {
    if (!(dof >= 1.0)) throw InvalidParameter("student_t dof", format_value(dof), ">= 1");
    if (std::isnan(x)) return x;
    if (x < 0.0) return 1.0 - student_t_cdf(-x, dof);
    const double log_c = std::lgamma(0.5 * (dof + 1.0)) - std::lgamma(0.5 * dof) - 0.5 * std::log(dof * M_PI);
    const double top = std::atan(x);  // pi / 2 for x = inf, where the density in u vanishes
    const double h = top / kIntervals;
    double sum = density_in_u(0.0, dof, log_c) + (std::isinf(x) ? 0.0 : density_in_u(top, dof, log_c));
    for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * density_in_u(k * h, dof, log_c);
    return 0.5 + h / 3.0 * sum;
}

namespace {
// Bisection on the CDF, for p >= 0.5: ~65 CDF integrals, tens of ms.
double quantile_by_bisection(double p, double dof) {
    double lo = 0.0, hi = 1.0;
    while (student_t_cdf(hi, dof) < p) hi *= 2.0;
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

double student_t_quantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0)) throw InvalidParameter("student_t p", format_value(p), "0 < p < 1");
    if (!(dof >= 1.0)) throw InvalidParameter("student_t dof", format_value(dof), ">= 1");
    if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
    // Kept: an analysis asks for the same few (p, M - 1) at every point and
    // quantity, and each costs tens of ms (the value is a fixed function of both).
    static std::mutex lock;
    static std::map<std::pair<double, double>, double> known;
    const std::lock_guard<std::mutex> hold(lock);
    const auto [it, fresh] = known.try_emplace({p, dof}, 0.0);
    if (fresh) it->second = quantile_by_bisection(p, dof);
    return it->second;
}

}  // namespace arches
