// When a Gamma point counts as steady: the convergence rule, chosen by name.
//
// A point is M independent chains of taps (replicas), each from its own
// deposit. Three questions can be asked of them, and they are different physics:
//   - replicas-agree: have the chains forgotten their start, i.e. do they
//     sample one steady state? Rank-normalised split-R-hat below max_rhat for
//     every quantity (Vehtari et al. 2021), and the replica-averaged phi series
//     does not drift. The rule for an ergodic process.
//   - ensemble-stationary (default): has the ensemble over deposits stopped
//     evolving? Per quantity, each replica's change over its recorded window
//     (least-squares slope x (taps - 1)); their mean D over the replicas, with
//     the between-replica standard error s. Steady when, for every quantity,
//     |D| / s is below the two-sided Student-t bound with M - 1 degrees of
//     freedom at the probability of max_drift_sigma for a normal (99.73 % at 3),
//     and |D| is below the point's between-replica sem of that quantity, so that
//     what drift there is moves the mean by less than half its error bar. R-hat
//     is reported, not required. The replicas are independent, so s needs no
//     autocorrelation time; that is what makes this rule hold on short windows.
//   - each-replica-stationary: has every chain stopped evolving? Each
//     replica's own series of every quantity passes the drift test of
//     steady_state_report at max_drift_sigma, whose error rests on the chain's
//     estimated autocorrelation time. On 50 taps with tau ~ 10 that estimate is
//     too small: the N = 512 pilot's replicas drift by 3-6 sigma, in both
//     directions at once, while their average does not (docs/reproduction.md).
//     The rule for long chains.
// Why the default: tapped monodisperse disks crystallize within 7-101 taps and
// then hold their packing, different from deposit to deposit (the pilot), so
// no run of affordable length mixes them: replicas-agree cannot pass, and the
// quantity a study measures is the mean over deposits with the between-replica
// error, which ensemble-stationary tests.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "arches/steady_state.h"

namespace arches {

enum class ConvergenceRule { EnsembleStationary, ReplicasAgree, EachReplicaStationary };

/// The rule's name ("ensemble-stationary", "replicas-agree", "each-replica-stationary").
const char* convergence_rule_name(ConvergenceRule rule);
/// The rule of that name; throws InvalidParameter naming `parameter`, the value and the choices.
ConvergenceRule parse_convergence_rule(const std::string& name, const std::string& parameter = "convergence.rule");

/// When a Gamma point counts as steady (scenario keys /convergence/max_rhat and
/// /convergence/max_drift_sigma; the rule is an analysis option, --convergence).
struct ConvergenceDef {
    ConvergenceRule rule = ConvergenceRule::EnsembleStationary;
    double max_rhat = 1.05;        ///< bound on split-R-hat [-] (Vehtari et al. 2021 recommend 1.01-1.05)
    double max_drift_sigma = 3.0;  ///< bound on |drift_sigma| and |slope_sigma| [-]
};
void validate(const ConvergenceDef& def);

/// Whether a point's replicas have converged (ConvergenceDef).
struct ConvergenceReport {
    /// Rank-normalised split-R-hat over the replicas, per quantity; NaN where undefined.
    std::map<std::string, double> rhat;
    SteadyStateReport drift;  ///< drift test of the replica-averaged phi series
    /// Per quantity, each replica's own drift test (the rule each-replica-stationary reads it).
    std::map<std::string, std::vector<SteadyStateReport>> replica_drift;
    /// Per quantity, the drift of the ensemble over replicas (the rule ensemble-stationary reads it).
    struct EnsembleDrift {
        int replicas = 0;        ///< replicas with >= 3 taps (a slope needs 3)
        double change = 0.0;     ///< D: mean over replicas of slope x (taps - 1) [quantity's unit]
        double change_sem = 0.0; ///< s: between-replica standard error of D
        double t = 0.0;          ///< D / s (0 if D = 0; +-inf if s = 0 and D != 0)
        double t_bound = 0.0;    ///< the Student-t bound with replicas - 1 dof (inf with < 2 replicas)
        double mean_sem = 0.0;   ///< between-replica sem of the quantity's mean
        bool steady = false;     ///< |t| < t_bound and |D| <= mean_sem
    };
    std::map<std::string, EnsembleDrift> ensemble_drift;
    bool steady = false;      ///< the rule's verdict
    std::string reason;       ///< why not steady, with the numbers ("" if steady)
};

/// The convergence of a point from its per-tap series: series[quantity][replica]
/// is one chain's series of recorded taps. "phi" must be present.
ConvergenceReport assess_convergence(const std::map<std::string, std::vector<std::vector<double>>>& series,
                                     const ConvergenceDef& def);

}  // namespace arches
