// When a Gamma point counts as steady: the convergence rule, chosen by name.
//
// A point is M independent chains of taps (replicas), each from its own
// deposit. Three questions can be asked of them, and they are different physics:
//   - replicas-agree: have the chains forgotten their start, i.e. do they
//     sample one steady state? Rank-normalised split-R-hat below max_rhat for
//     every quantity (Vehtari et al. 2021), and the replica-averaged phi series
//     does not drift. The rule for an ergodic process.
//   - ensemble-no-resolved-drift (default): has the ensemble over deposits
//     stopped evolving? Per quantity, each replica's change over its recorded
//     window (least-squares slope x (taps - 1)); their mean D over the
//     replicas, with the between-replica standard error s, t = D / s. Not
//     steady when, for some quantity, the drift is significant (|t| at or above
//     the two-sided Student-t bound with M - 1 degrees of freedom at the
//     probability of max_drift_sigma for a normal, 99.73 % at 3), or resolved
//     and relevant: its 95 % interval excludes 0 (|t| >= t_{0.975, M-1}) and
//     |D| exceeds the point's between-replica sem of that quantity, so that the
//     drift would move the mean by more than half its error bar. R-hat is
//     reported, not required. The replicas are independent, so s needs no
//     autocorrelation time; that is what makes this rule hold on short windows.
//     Calibration (tests/stats/test_convergence.cpp, synthetic AR(1) chains of
//     50 taps, tau_int = 4.5, four quantities): stationary chains are called
//     steady in 82-99 % of points, and chains drifting by 10 window-mean
//     errors in none.
//   - ensemble-stationary: the same, but "relevant" on the point estimate
//     alone, |D| <= the mean's sem, with no resolution required. The rule of
//     the monodisperse N = 512 study's first publication. D's own noise is
//     sqrt(12) times the window mean's, so when the deposits differ by less than
//     ~10 times that noise (chains that mix: a bidisperse pile) this test fails
//     stationary points: 0.2 % of them are called steady in the calibration,
//     against 83-98 % when deposits differ by 10-30 times the noise.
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
// error, which the ensemble rules test; of those, ensemble-no-resolved-drift is
// calibrated whether the chains mix (a bidisperse pile) or not.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "arches/steady_state.h"

namespace arches {

enum class ConvergenceRule { EnsembleNoResolvedDrift, EnsembleStationary, ReplicasAgree, EachReplicaStationary };

/// The rule's name ("ensemble-no-resolved-drift", "ensemble-stationary", "replicas-agree",
/// "each-replica-stationary").
const char* convergence_rule_name(ConvergenceRule rule);
/// The rule of that name; throws InvalidParameter naming `parameter`, the value and the choices.
ConvergenceRule parse_convergence_rule(const std::string& name, const std::string& parameter = "convergence.rule");

/// When a Gamma point counts as steady (scenario keys /convergence/max_rhat and
/// /convergence/max_drift_sigma; the rule is an analysis option, --convergence).
struct ConvergenceDef {
    ConvergenceRule rule = ConvergenceRule::EnsembleNoResolvedDrift;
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
    /// Per quantity, the drift of the ensemble over replicas (the ensemble rules read it).
    struct EnsembleDrift {
        int replicas = 0;        ///< replicas with >= 3 taps (a slope needs 3)
        double change = 0.0;     ///< D: mean over replicas of slope x (taps - 1) [quantity's unit]
        double change_sem = 0.0; ///< s: between-replica standard error of D
        double t = 0.0;          ///< D / s (0 if D = 0; +-inf if s = 0 and D != 0)
        double t_bound = 0.0;    ///< the Student-t bound with replicas - 1 dof (inf with < 2 replicas)
        double t_resolved = 0.0; ///< t_{0.975, replicas - 1}: |t| beyond it, D's 95 % interval excludes 0
        double mean_sem = 0.0;   ///< between-replica sem of the quantity's mean
        bool steady = false;     ///< ensemble-stationary's test: |t| < t_bound and |D| <= mean_sem
        /// ensemble-no-resolved-drift's: |t| < t_bound, and not (|t| >= t_resolved and |D| > mean_sem)
        bool no_resolved_drift = false;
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
