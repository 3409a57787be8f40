// Maximum-likelihood fits of the tail of a force distribution.
//
// Forces are first divided by the mean of the whole sample, x = f / <f>, and
// the tail is x > threshold (1: "above the mean"). Three models of the tail
// density, each normalised on (threshold, infinity):
//     exponential             p(x) ~ exp(-c x)          (alpha = 1, 1 parameter)
//     Gaussian                p(x) ~ exp(-c x^2)        (alpha = 2, 1 parameter)
//     stretched exponential   p(x) ~ exp(-c x^alpha)    (2 parameters)
// The models are nested (the Gaussian is the one centred at zero, as in the
// force-ensemble predictions), so their log-likelihoods compare directly;
// AIC = 2 k - 2 ln L. With y = x^alpha the normalisation is
//     Z = c^(-1/alpha) Gamma(1/alpha, c m^alpha) / alpha,   m = threshold.
//
// The samples are binned (arches/binned_samples.h, relative bin width h): the
// likelihood is that of every value placed at its bin's centre, i.e. a
// weighted MLE with the bin counts as weights; the mean is exact. Placing a
// value at the centre moves ln x by at most h/2 (nearly uniformly, so it adds
// a variance ~h^2/12 to ln x: a relative change of alpha of order h^2 / var(ln x)).
// The one bin that straddles the cut contributes the part of its width above
// the cut (its values taken as uniform in ln x), so the cut is exact to first
// order. What remains is the scatter of that bin's values about the even spread
// (it dominates: ~0.003 in alpha for 8500 tail values, at h = 1e-4 to 0.1), small against the
// statistical error of alpha
// (tests/analysis/test_binned_samples.cpp bounds it on synthetic draws; docs/performance.md
// gives the change on a real run).
//
// The interval of alpha comes from a moving-block bootstrap over the sample's
// tap blocks (L consecutive taps each, L = 1 while there are at most
// `max_blocks` taps, so then it is the bootstrap over taps): units of b
// consecutive blocks, b = max(1, ceil(block_length / L)) with block_length =
// max(1, ceil(2 tau_int)) of the per-tap mean force unless set, are drawn with
// replacement until they cover the blocks, the mean is recomputed, the tail
// re-cut and alpha refitted; the interval is the central `confidence`
// percentile range of the replicates. A replicate whose tail would reach below
// what a block kept (BinnedSamples::Block::floor_bin, i.e. its mean fell below
// block_floor / threshold of the pooled mean) is not used.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arches/binned_samples.h"
#include "arches/tap_series.h"
#include "nlohmann/json.hpp"

namespace arches {

struct TailFitDef {
    double threshold = 1.0;            ///< tail is f / <f> > threshold [-]
    int32_t min_tail_samples = 20;     ///< fewer tail values: no fit (valid = false)
    int32_t bootstrap_replicates = 100;///< 0: no interval
    int32_t block_length = 0;          ///< taps per bootstrap unit; 0: max(1, ceil(2 tau_int))
    double confidence = 0.95;          ///< central probability of the alpha interval [-]
    double alpha_min = 0.2;            ///< search range of alpha [-]
    double alpha_max = 6.0;
    uint64_t seed = 1;                 ///< bootstrap stream
};

struct TailModelFit {
    double c = 0.0;               ///< rate in units of <f>^-alpha [-]
    double alpha = 1.0;           ///< [-]
    double log_likelihood = 0.0;  ///< ln L of the tail values (in x units)
    int32_t parameters = 1;
    double aic = 0.0;
};

struct TailFit {
    bool valid = false;
    int64_t samples = 0;          ///< all values
    int64_t tail_samples = 0;     ///< values above the threshold
    double mean = 0.0;            ///< <f> of the whole sample (the unit of x) [force unit of the input]
    TailModelFit exponential, gaussian, stretched;
    std::string best_by_aic;      ///< "exponential", "gaussian" or "stretched_exponential"
    double alpha_low = 0.0, alpha_high = 0.0;  ///< bootstrap interval of alpha (NaN if none)
    int32_t bootstrap_replicates = 0;          ///< replicates that gave a fit
    int32_t block_length = 0;                  ///< taps per bootstrap unit (a multiple of the sample's L) [taps]
    /// Pooled over replicas: the stretched-exponential alpha fitted to each
    /// replica's own tail (no bootstrap), their mean and between-replica error
    /// (replicas.count = 0 when not computed or fewer than 1 replica had a fit).
    SeriesSummary alpha_replicas;
};

/// Tail values with multiplicities: x[i] occurs weight[i] times (bin centres
/// and counts of a binned sample; weight 1 for raw values).
struct WeightedTail {
    std::vector<double> x, weight;
    void add(double value, double w = 1.0) { x.push_back(value); weight.push_back(w); }
    double total() const;
};

/// ln Gamma(a, x), the upper incomplete gamma function, for a > 0, x >= 0.
double log_upper_incomplete_gamma(double a, double x);

/// Maximum-likelihood rate c of exp(-c x^alpha) on (m, inf) for the given tail
/// values (all > m > 0) and fixed alpha; returns the fit with its ln L.
TailModelFit fit_tail_fixed_alpha(const WeightedTail& tail, double m, double alpha);

/// Maximum likelihood over c and alpha.
TailModelFit fit_tail_stretched(const WeightedTail& tail, double m, const TailFitDef& def = {});

/// Normalises by the exact mean, cuts the tail, fits the three models and
/// bootstraps alpha over the sample's tap blocks.
TailFit fit_tail(const BinnedSamples& samples, const TailFitDef& def = {});

nlohmann::json to_json(const TailFit& fit);

}  // namespace arches
