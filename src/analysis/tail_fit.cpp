// Maximum-likelihood tail fits of binned samples with a tap-block bootstrap (see arches/tail_fit.h).
#include "arches/tail_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "arches/errors.h"
#include "arches/rng.h"
#include "arches/tap_series.h"

namespace arches {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A tail as ln x with weights: the form the profile likelihood sums over.
struct LogTail {
    std::vector<double> log_x, weight;
    double total = 0.0;
};

LogTail logs_of(const WeightedTail& tail) {
    LogTail out;
    out.log_x.reserve(tail.x.size());
    for (size_t i = 0; i < tail.x.size(); ++i) {
        out.log_x.push_back(std::log(tail.x[i]));
        out.weight.push_back(tail.weight[i]);
        out.total += tail.weight[i];
    }
    return out;
}

// Sufficient statistic of a tail for one alpha: sum of w x^alpha.
double sum_of_powers(const LogTail& tail, double alpha) {
    double s = 0.0;
    for (size_t i = 0; i < tail.log_x.size(); ++i) s += tail.weight[i] * std::exp(alpha * tail.log_x[i]);
    return s;
}

// ML rate and ln L of exp(-c x^alpha) on (m, inf), given n and S = sum x^alpha.
TailModelFit fit_rate(double n, double sum_pow, double m, double alpha) {
    TailModelFit fit;
    fit.alpha = alpha;
    const double k = 1.0 / alpha;
    const double y0 = std::pow(m, alpha);
    const double ybar = sum_pow / n;
    // E_c[y] for y = x^alpha with density ~ y^(k-1) exp(-c y) on (y0, inf):
    // Gamma(k+1, c y0) / (c Gamma(k, c y0)), and Gamma(k+1, u) = k Gamma(k, u) + u^k e^-u.
    // It falls monotonically from infinity (c -> 0) to y0 (c -> infinity), so the
    // likelihood equation E_c[y] = ybar has one root, found by bisection in ln c.
    auto mean_y = [&](double c) {
        const double u = c * y0;
        const double extra = u > 0.0 ? std::exp(k * std::log(u) - u - log_upper_incomplete_gamma(k, u)) : 0.0;
        return (k + extra) / c;
    };
    double lo = std::log(k / ybar) - 40.0, hi = std::log(k / ybar) + 40.0;
    for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mean_y(std::exp(mid)) > ybar) lo = mid; else hi = mid;
    }
    fit.c = std::exp(0.5 * (lo + hi));
    const double log_z = -std::log(alpha) - k * std::log(fit.c) + log_upper_incomplete_gamma(k, fit.c * y0);
    fit.log_likelihood = -fit.c * sum_pow - n * log_z;
    return fit;
}

void finish(TailModelFit& fit, int32_t parameters) {
    fit.parameters = parameters;
    fit.aic = 2.0 * parameters - 2.0 * fit.log_likelihood;
}

TailModelFit stretched_from_logs(const LogTail& tail, double m, const TailFitDef& def) {
    auto profile = [&](double alpha) { return fit_rate(tail.total, sum_of_powers(tail, alpha), m, alpha); };
    // Golden-section search of the profile likelihood in alpha (unimodal in practice).
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = def.alpha_min, b = def.alpha_max;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    TailModelFit f1 = profile(x1), f2 = profile(x2);
    while (b - a > 1e-5) {
        if (f1.log_likelihood > f2.log_likelihood) {
            b = x2; x2 = x1; f2 = f1;
            x1 = b - g * (b - a); f1 = profile(x1);
        } else {
            a = x1; x1 = x2; f1 = f2;
            x2 = a + g * (b - a); f2 = profile(x2);
        }
    }
    TailModelFit best = f1.log_likelihood > f2.log_likelihood ? f1 : f2;
    finish(best, 2);
    return best;
}

// The tail of binned values in units of `mean`: every bin above the cut
// x = threshold at its centre, weighted by its count. The one bin that
// straddles the cut contributes the fraction of its width (in ln x) above the
// cut, at the log-middle of that part, as if its values were spread uniformly
// in ln x: this makes the cut exact to first order in h.
template <typename Count>
WeightedTail tail_of(const BinnedSamples& samples, const DenseBins<Count>& bins, double mean, double threshold) {
    WeightedTail tail;
    const double log_r = std::log1p(samples.def().relative_bin_width);
    for (size_t i = 0; i < bins.counts.size(); ++i) {
        if (bins.counts[i] == 0) continue;
        const int32_t k = bins.lo + static_cast<int32_t>(i);
        const double upper = samples.centre(k) * std::exp(0.5 * log_r) / mean;  // upper edge in x
        if (!(upper > threshold)) continue;
        const double lower = upper / std::exp(log_r);
        const double count = static_cast<double>(bins.counts[i]);
        if (lower >= threshold) {
            tail.add(samples.centre(k) / mean, count);
        } else {
            const double above = std::log(upper / threshold) / log_r;  // fraction of the bin above the cut
            tail.add(std::sqrt(threshold * upper), count * above);
        }
    }
    return tail;
}

}  // namespace

double log_upper_incomplete_gamma(double a, double x) {
    if (!(a > 0.0) || !(x >= 0.0))
        throw InvalidParameter("log_upper_incomplete_gamma(a, x)", format_value(a) + ", " + format_value(x),
                               "a > 0 and x >= 0");
    if (x == 0.0) return std::lgamma(a);
    if (x < a + 1.0) {
        // Series of the lower function: gamma(a, x) = e^-x x^a sum_n x^n / (a (a+1) ... (a+n)).
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 10000; ++n) {
            term *= x / (a + n);
            sum += term;
            if (term < sum * 1e-17) break;
        }
        const double lower_regularised = std::exp(-x + a * std::log(x) + std::log(sum) - std::lgamma(a));
        return std::lgamma(a) + std::log1p(-std::min(lower_regularised, 1.0));
    }
    // Continued fraction of the upper function, evaluated by the modified Lentz method:
    // Gamma(a, x) = e^-x x^a / (x+1-a - 1(1-a)/(x+3-a - 2(2-a)/(x+5-a - ...))).
    const double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::fabs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1.0) < 1e-16) break;
    }
    return -x + a * std::log(x) + std::log(h);
}

double WeightedTail::total() const {
    double t = 0.0;
    for (double w : weight) t += w;
    return t;
}

TailModelFit fit_tail_fixed_alpha(const WeightedTail& tail, double m, double alpha) {
    double s = 0.0;
    for (size_t i = 0; i < tail.x.size(); ++i) s += tail.weight[i] * std::pow(tail.x[i], alpha);
    TailModelFit fit = fit_rate(tail.total(), s, m, alpha);
    finish(fit, 1);
    return fit;
}

TailModelFit fit_tail_stretched(const WeightedTail& tail, double m, const TailFitDef& def) {
    return stretched_from_logs(logs_of(tail), m, def);
}

TailFit fit_tail(const BinnedSamples& samples, const TailFitDef& def) {
    if (!(def.threshold > 0.0))
        throw InvalidParameter("tail_fit.threshold", format_value(def.threshold), "> 0 (in units of the mean)");
    if (!(def.alpha_min > 0.0 && def.alpha_max > def.alpha_min))
        throw InvalidParameter("tail_fit.alpha_min/alpha_max",
                               format_value(def.alpha_min) + "/" + format_value(def.alpha_max), "0 < alpha_min < alpha_max");
    if (!(def.confidence > 0.0 && def.confidence < 1.0))
        throw InvalidParameter("tail_fit.confidence", format_value(def.confidence), "0 < confidence < 1");
    TailFit out;
    out.alpha_low = out.alpha_high = kNaN;
    out.samples = samples.count();
    if (out.samples == 0 || !(samples.sum() > 0.0)) return out;
    out.mean = samples.mean();
    const WeightedTail tail = tail_of(samples, samples.positive_bins(), out.mean, def.threshold);
    out.tail_samples = static_cast<int64_t>(std::llround(tail.total()));
    if (out.tail_samples < def.min_tail_samples) return out;
    out.valid = true;
    out.exponential = fit_tail_fixed_alpha(tail, def.threshold, 1.0);
    out.gaussian = fit_tail_fixed_alpha(tail, def.threshold, 2.0);
    out.stretched = fit_tail_stretched(tail, def.threshold, def);
    out.best_by_aic = "exponential";
    double best = out.exponential.aic;
    if (out.gaussian.aic < best) { best = out.gaussian.aic; out.best_by_aic = "gaussian"; }
    if (out.stretched.aic < best) out.best_by_aic = "stretched_exponential";

    // Moving-block bootstrap over the tap blocks.
    const std::vector<BinnedSamples::Block>& blocks = samples.blocks();
    if (def.bootstrap_replicates <= 0 || samples.taps() < 2 || blocks.empty()) return out;
    const int64_t per_block = samples.taps_per_block();
    int64_t wanted = def.block_length;  // [taps]
    if (wanted <= 0) wanted = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(2.0 * samples.tap_mean_summary().tau_int)));
    const size_t n_blocks = blocks.size();
    const size_t unit = std::min<size_t>(static_cast<size_t>((wanted + per_block - 1) / per_block), n_blocks);
    out.block_length = static_cast<int32_t>(static_cast<int64_t>(unit) * per_block);
    const size_t units = (n_blocks + unit - 1) / unit;
    Rng rng(def.seed);
    std::vector<double> alphas;
    DenseBins<uint64_t> resampled;  // spans every block's bins
    for (const BinnedSamples::Block& b : blocks)
        if (!b.bins.empty()) {
            resampled.add(b.bins.lo, 0);
            resampled.add(b.bins.end() - 1, 0);
        }
    for (int32_t r = 0; r < def.bootstrap_replicates; ++r) {
        std::fill(resampled.counts.begin(), resampled.counts.end(), 0);
        int64_t count = 0;
        double sum = 0.0;
        int32_t floor_bin = std::numeric_limits<int32_t>::min();
        for (size_t u = 0; u < units; ++u) {
            const size_t start = rng.below(n_blocks - unit + 1);
            for (size_t k = start; k < start + unit; ++k) {
                const BinnedSamples::Block& b = blocks[k];
                count += b.count;
                sum += b.sum;
                floor_bin = std::max(floor_bin, b.floor_bin);
                for (size_t i = 0; i < b.bins.counts.size(); ++i)
                    resampled.counts[static_cast<size_t>(b.bins.lo - resampled.lo) + i] += b.bins.counts[i];
            }
        }
        if (count == 0 || !(sum > 0.0)) continue;
        const double mean = sum / static_cast<double>(count);
        // No bin of this replicate's tail may have been dropped by a block: the
        // highest dropped bin, floor_bin - 1, must end at or below the cut.
        if (floor_bin > std::numeric_limits<int32_t>::min() &&
            samples.centre(floor_bin - 1) * std::sqrt(1.0 + samples.def().relative_bin_width) / mean > def.threshold)
            continue;
        const WeightedTail t = tail_of(samples, resampled, mean, def.threshold);
        if (t.total() < def.min_tail_samples) continue;
        alphas.push_back(stretched_from_logs(logs_of(t), def.threshold, def).alpha);
    }
    out.bootstrap_replicates = static_cast<int32_t>(alphas.size());
    if (alphas.size() < 2) return out;
    std::sort(alphas.begin(), alphas.end());
    auto quantile = [&](double q) {
        const double pos = q * static_cast<double>(alphas.size() - 1);
        const size_t i = static_cast<size_t>(std::floor(pos));
        const size_t j = std::min(i + 1, alphas.size() - 1);
        return alphas[i] + (pos - static_cast<double>(i)) * (alphas[j] - alphas[i]);
    };
    out.alpha_low = quantile(0.5 * (1.0 - def.confidence));
    out.alpha_high = quantile(0.5 * (1.0 + def.confidence));
    return out;
}

nlohmann::json to_json(const TailFit& fit) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    auto model = [&](const TailModelFit& m) {
        return nlohmann::json{{"c", num(m.c)}, {"alpha", num(m.alpha)}, {"log_likelihood", num(m.log_likelihood)},
                              {"parameters", m.parameters}, {"aic", num(m.aic)}};
    };
    nlohmann::json j{{"valid", fit.valid}, {"samples", fit.samples}, {"tail_samples", fit.tail_samples},
                     {"mean", num(fit.mean)}};
    if (!fit.valid) return j;
    j["exponential"] = model(fit.exponential);
    j["gaussian"] = model(fit.gaussian);
    j["stretched_exponential"] = model(fit.stretched);
    j["best_by_aic"] = fit.best_by_aic;
    j["alpha_interval"] = {num(fit.alpha_low), num(fit.alpha_high)};
    j["bootstrap_replicates"] = fit.bootstrap_replicates;
    j["block_length"] = fit.block_length;
    if (fit.alpha_replicas.replicas.count > 0) j["alpha_replicas"] = to_json(fit.alpha_replicas);
    return j;
}

}  // namespace arches
