// Mean and standard error of a quantity over M independent replicas (chains of
// taps from independent depositions at the same Gamma), from one SeriesSummary
// per replica (arches/tap_series.h). Units are those of the quantity.
//
// Why replicas: under tapping, monodisperse disks crystallise at a rate that
// varies from deposit to deposit, so chains at the same Gamma settle at different
// packing fractions (in this project's runs five depositions at one Gamma gave
// phi = 0.825-0.859, while one chain's autocorrelation-corrected sem was 0.0004). The within-chain sem measures the
// noise about that chain's own level only; the spread of the levels is seen
// only between replicas.
//
// With m_r, s_r (sem), tau_r [taps] and n_r [taps] the r-th replica's mean,
// correlation-corrected sem, integrated autocorrelation time and length:
//     mean        = (1/M) sum_r m_r                       (equal weights)
//     sd_between  = sqrt( sum_r (m_r - mean)^2 / (M - 1) )
//     sem_between = sd_between / sqrt(M)                  (M >= 2)
//     sem_within  = sqrt( sum_r s_r^2 ) / M               (the sem of the equal-weight
//                                                          mean if the replicas shared one level)
//     sem         = max(sem_between, sem_within)          (M >= 2)
//                 = sem_within, flagged as a lower bound  (M = 1)
//     n_eff       = sum_r n_r / (2 max(tau_r, 1/2))       (effectively independent taps,
//                                                          never more than the taps)
//     dof         = M - 1                                 (Student-t, for intervals mean +- t sem)
// Equal weights, not 1/s_r^2: when the levels differ between replicas, a
// replica whose chain happens to be quiet is not a better sample of the level.
//
// Why the maximum. If the replicas do share one level, both sems estimate the
// same number; if their levels differ, sem_between is the right one and exceeds
// sem_within. But sem_between rests on M numbers only: its relative standard
// deviation is about 1 / sqrt(2 (M - 1)) (35% for M = 5), so with a few replicas it
// is often much too small by chance, while sem_within averages M chains of many
// taps and is far steadier. Taking the larger never reports less than the
// within-chain noise, at the price of a slight overestimate (E max > either)
// when the levels agree.
//
// Replicas with no data (mean NaN) are skipped and counted in empty_replicas.
// If some used replica has no sem (fewer than 2 taps), sem_within is NaN and, for
// M >= 2, sem = sem_between.
#pragma once

#include <cstdint>
#include <vector>

#include "arches/tap_series.h"
#include "nlohmann/json.hpp"

namespace arches {

struct ReplicaSummary {
    double mean = 0.0;                ///< equal-weight mean of the replica means; NaN if M = 0
    double sem = 0.0;                 ///< the reported sem (see above); NaN if M = 0
    double sem_between = 0.0;         ///< sd_between / sqrt(M); NaN if M < 2
    double sem_within = 0.0;          ///< sqrt(sum s_r^2) / M; NaN if M = 0 or some s_r is NaN
    double sd_between = 0.0;          ///< sample sd of the replica means; NaN if M < 2
    bool sem_is_lower_bound = false;  ///< true if M = 1: sem is the within-chain sem only
    int32_t replicas = 0;             ///< M, the replicas with data
    int32_t empty_replicas = 0;       ///< replicas skipped for having no data
    int32_t dof = 0;                  ///< Student-t degrees of freedom, max(M - 1, 0)
    double n_eff = 0.0;               ///< sum_r taps_r / (2 tau_r) [taps]
    int64_t taps = 0;                 ///< sum_r taps_r over the used replicas
};

/// Between-replica summary of one SeriesSummary per replica. Throws
/// InvalidParameter for an infinite mean, a negative sem, a negative taps or,
/// for a replica with data, a tau_int that is not finite and >= 0 (a constant
/// series has tau_int 0 in the blocked estimate).
ReplicaSummary summarize_replicas(const std::vector<SeriesSummary>& replicas);

/// The same from the raw per-tap series of every replica (series[r][t]), each
/// summarised by summarize_series (an empty series is a replica with no data).
ReplicaSummary summarize_replica_series(const std::vector<std::vector<double>>& series);

/// {"mean", "sem", "sem_between", "sem_within", "sem_is_lower_bound", "replicas",
///  "empty_replicas", "dof", "n_eff", "taps"} (NaN written as null).
nlohmann::json to_json(const ReplicaSummary& s);

/// The replicas of a point pooled into one SeriesSummary (what analysis.json
/// reports): mean and sem of summarize_replicas, std and tau_int the means of
/// the replicas', taps their sum, and SeriesSummary::replicas filled in. One
/// replica gives back its own summary exactly, flagged as a lower bound.
SeriesSummary pool_summaries(const std::vector<SeriesSummary>& replicas);

}  // namespace arches
