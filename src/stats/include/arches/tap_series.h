// Mean and standard error of a quantity measured once per recorded tap, with
// the correlation between successive taps taken into account.
//
// Successive taps are not independent (the pile keeps memory of the previous
// configuration), so the naive sem = std / sqrt(n) is too small. We use the
// integrated autocorrelation time
//     tau_int = 1/2 + sum_{t=1}^{W} rho(t)                       [taps]
// with Sokal's automatic window (the smallest W with W >= c tau_int(W), c = 5),
// and sem = sqrt(2 tau_int var / n). For uncorrelated taps tau_int = 1/2 and
// this is the usual std / sqrt(n).
//
// Ratios (e.g. the mean normal force of the MSCs in a slab, whose number
// changes from tap to tap) are pooled, R = sum num_t / sum den_t, with the sem
// from the linearised series y_t = num_t - R den_t: sem(R) = sem(y) / mean(den).
//
// These functions take the full per-tap series. The analysis keeps its series
// in bounded memory (arches/bounded_series.h): up to its capacity (1024 taps by
// default) it calls these on the exact per-tap series; beyond, the series are
// block sums of L consecutive taps and the sem is the blocking-method estimate
// sem = sem_b sqrt(M L / n) from the Sokal summary of the M block means (for a
// ratio, of Y_k / L with Y_k = NUM_k - R DEN_k), with
// tau_int = n sem^2 / (2 var) and the exact pooled mean.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "nlohmann/json.hpp"

namespace arches {

struct SeriesSummary {
    double mean = 0.0;     ///< NaN if there are no data
    double sem = 0.0;      ///< standard error of the mean, correlation-corrected; NaN if n < 2
    double std = 0.0;      ///< sample standard deviation of the per-tap values
    double tau_int = 0.5;  ///< integrated autocorrelation time [taps]
    int32_t window = 0;    ///< Sokal window W [taps]
    int64_t taps = 0;      ///< number of taps that contributed
    /// Extremes of the per-tap values (for a ratio, of num_t / den_t over taps with
    /// den_t != 0): what "in all packings" is judged on. NaN if there are no data.
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
    /// Set when the summary pools the replicas of a point (arches/replica_statistics.h):
    /// replicas > 0, mean = the mean of the replica means, sem from their spread.
    struct Replicas {
        int32_t count = 0;                 ///< M replicas with data (0: a single chain's summary)
        double sem_between = 0.0;          ///< sd of the replica means / sqrt(M); NaN for M = 1
        double sd_between = 0.0;           ///< sample sd of the replica means; NaN for M = 1
        double sem_within = 0.0;           ///< sqrt(sum of the replicas' own sems^2) / M
        double n_eff = 0.0;                ///< sum over replicas of taps / (2 tau_int)
        int32_t dof = 0;                   ///< Student-t degrees of freedom of sem, M - 1
        bool sem_is_lower_bound = false;   ///< M = 1: the within-chain sem misses the deposit-to-deposit spread
        std::vector<double> means;         ///< the replica means, in replica order
    } replicas;
};

/// Integrated autocorrelation time of `values` (Sokal window with c = 5);
/// 0.5 for fewer than 3 values or a constant series.
double integrated_autocorrelation_time(const std::vector<double>& values, int32_t* window = nullptr);

/// Mean and correlation-corrected sem of one value per tap.
SeriesSummary summarize_series(const std::vector<double>& values);

/// Pooled ratio sum(num) / sum(den) with the linearised sem; taps with den = 0
/// still count (they carry information on the denominator).
SeriesSummary summarize_ratio(const std::vector<double>& numerators, const std::vector<double>& denominators);

/// {"mean", "sem", "tau_int", "taps", "min", "max"} (NaN written as null), and for a pooled
/// summary "replicas", "sem_between", "sem_within", "n_eff", "sem_is_lower_bound",
/// "replica_means".
nlohmann::json to_json(const SeriesSummary& s);

}  // namespace arches
