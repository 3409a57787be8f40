// Block drift and autocorrelation time of a per-tap series.
#include "arches/steady_state.h"

#include <algorithm>
#include <cmath>

#include "arches/errors.h"

namespace arches {

namespace {

// Integrated autocorrelation time of x around its mean m with variance var,
// summed until the autocorrelation first turns negative (0.5 = uncorrelated).
double autocorrelation_time(const std::vector<double>& x, double m, double var) {
    const int n = static_cast<int>(x.size());
    double tau = 0.5;
    if (!(var > 0.0)) return tau;
    for (int lag = 1; lag < n / 2; ++lag) {
        double c = 0.0;
        for (int k = 0; k + lag < n; ++k) c += (x[k] - m) * (x[k + lag] - m);
        const double rho = c / ((n - lag) * var);
        if (rho <= 0.0) break;
        tau += rho;
    }
    return tau;
}

}  // namespace

SteadyStateReport steady_state_report(const std::vector<double>& x, int blocks, double max_sigma) {
    SteadyStateReport r;
    r.n = static_cast<int>(x.size());
    if (r.n == 0) return r;
    for (double v : x) r.mean += v;
    r.mean /= r.n;
    double var = 0.0;
    for (double v : x) var += (v - r.mean) * (v - r.mean);
    var /= r.n;
    r.std_dev = std::sqrt(var);
    r.tau = autocorrelation_time(x, r.mean, var);
    r.std_error = std::sqrt(2.0 * r.tau * var / r.n);
    blocks = std::max(1, std::min(blocks, r.n));
    const int size = r.n / blocks;
    for (int b = 0; b < blocks; ++b) {
        double m = 0.0;
        for (int k = b * size; k < (b + 1) * size; ++k) m += x[k];
        r.block_means.push_back(m / size);
    }
    double tau_resid = r.tau;
    if (r.n >= 3) {
        const double t_mean = 0.5 * (r.n - 1);
        double stt = 0.0, stx = 0.0;
        for (int k = 0; k < r.n; ++k) {
            stt += (k - t_mean) * (k - t_mean);
            stx += (k - t_mean) * (x[k] - r.mean);
        }
        r.slope = stx / stt;
        std::vector<double> resid(x.size());
        double rvar = 0.0;
        for (int k = 0; k < r.n; ++k) {
            resid[k] = x[k] - r.mean - r.slope * (k - t_mean);
            rvar += resid[k] * resid[k];
        }
        rvar /= (r.n - 2);
        tau_resid = autocorrelation_time(resid, 0.0, rvar);
        const double se = std::sqrt(2.0 * tau_resid * rvar / stt);
        r.slope_sigma = se > 0.0 ? r.slope / se : 0.0;
    }
    // Each block's mean has standard error sqrt(2 tau var / size); two blocks differ by
    // sqrt(2) of that. tau comes from the detrended series: a trend would inflate it
    // and hide itself.
    const double se = std::sqrt(2.0 * (2.0 * tau_resid * var / size));
    r.drift_sigma = se > 0.0 ? (r.block_means.back() - r.block_means.front()) / se : 0.0;
    r.steady = blocks >= 2 && std::fabs(r.drift_sigma) < max_sigma && std::fabs(r.slope_sigma) < max_sigma;
    return r;
}

}  // namespace arches
