// Tap-to-tap statistics with autocorrelation (see arches/tap_series.h).
#include "arches/tap_series.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "arches/errors.h"

namespace arches {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSokalWindowFactor = 5.0;

double mean_of(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

// Mean/sem of a series with a known centre (its mean).
SeriesSummary summarize_about(const std::vector<double>& values, double centre) {
    SeriesSummary s;
    s.taps = static_cast<int64_t>(values.size());
    s.mean = centre;
    if (values.size() < 2) {
        s.sem = kNaN;
        s.std = kNaN;
        return s;
    }
    double ss = 0.0;
    for (double x : values) ss += (x - centre) * (x - centre);
    const double n = static_cast<double>(values.size());
    s.std = std::sqrt(ss / (n - 1.0));
    s.tau_int = integrated_autocorrelation_time(values, &s.window);
    s.sem = std::sqrt(2.0 * s.tau_int * (ss / (n - 1.0)) / n);
    return s;
}

}  // namespace

double integrated_autocorrelation_time(const std::vector<double>& values, int32_t* window) {
    const size_t n = values.size();
    if (window) *window = 0;
    if (n < 3) return 0.5;
    const double m = mean_of(values);
    double c0 = 0.0;
    for (double x : values) c0 += (x - m) * (x - m);
    c0 /= static_cast<double>(n);
    if (!(c0 > 0.0)) return 0.5;
    double tau = 0.5;
    for (size_t t = 1; t < n; ++t) {
        double ct = 0.0;
        for (size_t k = 0; k + t < n; ++k) ct += (values[k] - m) * (values[k + t] - m);
        ct /= static_cast<double>(n);  // biased estimator: smaller variance at large t
        tau += ct / c0;
        if (static_cast<double>(t) >= kSokalWindowFactor * tau) {
            if (window) *window = static_cast<int32_t>(t);
            return std::max(tau, 0.5);
        }
    }
    if (window) *window = static_cast<int32_t>(n - 1);
    return std::max(tau, 0.5);
}

SeriesSummary summarize_series(const std::vector<double>& values) {
    if (values.empty()) {
        SeriesSummary s;
        s.mean = s.sem = s.std = kNaN;
        return s;
    }
    SeriesSummary s = summarize_about(values, mean_of(values));
    s.min = *std::min_element(values.begin(), values.end());
    s.max = *std::max_element(values.begin(), values.end());
    return s;
}

SeriesSummary summarize_ratio(const std::vector<double>& numerators, const std::vector<double>& denominators) {
    if (numerators.size() != denominators.size())
        throw InvalidParameter("summarize_ratio denominators.size()", std::to_string(denominators.size()),
                               std::to_string(numerators.size()) + " (one per numerator)");
    double sn = 0.0, sd = 0.0;
    for (size_t t = 0; t < numerators.size(); ++t) {
        sn += numerators[t];
        sd += denominators[t];
    }
    if (!(sd > 0.0)) {
        SeriesSummary s;
        s.mean = s.sem = s.std = kNaN;
        s.taps = static_cast<int64_t>(numerators.size());
        return s;
    }
    const double ratio = sn / sd;
    std::vector<double> y(numerators.size());
    for (size_t t = 0; t < y.size(); ++t) y[t] = numerators[t] - ratio * denominators[t];
    SeriesSummary s = summarize_about(y, 0.0);
    for (size_t t = 0; t < y.size(); ++t)
        if (denominators[t] != 0.0) {
            const double r = numerators[t] / denominators[t];
            if (!(r >= s.min)) s.min = r;  // also replaces the initial NaN
            if (!(r <= s.max)) s.max = r;
        }
    const double mean_den = sd / static_cast<double>(denominators.size());
    s.mean = ratio;
    s.sem /= mean_den;
    s.std /= mean_den;  // per-tap scatter of the ratio, to first order
    return s;
}

nlohmann::json to_json(const SeriesSummary& s) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j = {{"mean", num(s.mean)}, {"sem", num(s.sem)}, {"tau_int", num(s.tau_int)}, {"taps", s.taps},
                        {"min", num(s.min)}, {"max", num(s.max)}};
    if (s.replicas.count > 0) {
        nlohmann::json means = nlohmann::json::array();
        for (double m : s.replicas.means) means.push_back(num(m));
        j["replicas"] = s.replicas.count;
        j["sem_between"] = num(s.replicas.sem_between);
        j["sd_between"] = num(s.replicas.sd_between);
        j["sem_within"] = num(s.replicas.sem_within);
        j["n_eff"] = num(s.replicas.n_eff);
        j["dof"] = s.replicas.dof;
        j["sem_is_lower_bound"] = s.replicas.sem_is_lower_bound;
        j["replica_means"] = means;
    }
    return j;
}

}  // namespace arches
