// Convergence diagnostic across independent chains of taps: the rank-normalised
// split-R-hat of A. Vehtari, A. Gelman, D. Simpson, B. Carpenter and
// P.-C. Buerkner, "Rank-normalization, folding, and localization: An improved
// R-hat for assessing convergence of MCMC", Bayesian Analysis 16(2), 667 (2021).
// Dimensionless; a chain is one replica's per-tap series of one quantity (e.g. phi).
//
// Input: M >= 1 chains. Chains of unequal length are truncated to the shortest,
// N: each keeps its first N draws, so that every chain contributes the same
// stretch of its own history (taps 1..N after its start) and no chain's late,
// better-settled taps are compared with another's early ones. Every chain is then
// split into a first and a second half of n = floor(N / 2) draws (the middle draw
// dropped if N is odd), which gives m = 2M chains; a trend within one chain
// shows as a difference between its halves, so M = 1 works too.
//
// Classic R-hat of m chains of n draws theta_jt (A. Gelman et al., Bayesian Data
// Analysis, 3rd ed., 2013, ch. 11):
//     B = n/(m-1) sum_j (mean_j - mean)^2,   W = (1/m) sum_j s_j^2  (s_j^2 with n-1),
//     var+ = (n-1)/n W + B/n,                R-hat = sqrt(var+ / W).
// Rank normalisation (Vehtari et al., with Blom's offsets 3/8 and 1/4): all
// S = m n draws are ranked together (tied draws get the mean of their ranks) and
// r -> z = Phi^{-1}((r - 3/8) / (S + 1/4)), which makes R-hat defined for heavy
// tails and invariant under monotone maps of the quantity:
//     bulk   = R-hat of z(theta)                 (location differences)
//     folded = R-hat of z(|theta - median(theta)|) (scale differences)
//     rhat   = max(bulk, folded)
// Vehtari et al. recommend using the chains only if rhat < 1.01.
//
// Degenerate input: if the draws of every split chain are constant (W = 0), R-hat
// is 1 when all chains also share that value (B = 0: nothing distinguishes them)
// and +infinity otherwise (the chains never meet), never NaN.
#pragma once

#include <cstdint>
#include <vector>

namespace arches {

struct RhatDiagnostic {
    double rhat = 0.0;                 ///< max(bulk, folded)
    double bulk = 0.0;                 ///< rank-normalised split-R-hat
    double folded = 0.0;               ///< rank-normalised split-R-hat of |theta - median|
    int32_t split_chains = 0;          ///< m = 2 M
    int64_t draws_per_split_chain = 0; ///< n = floor(N / 2), N the shortest chain's length
    int64_t draws_dropped = 0;         ///< input draws not used (truncation to N, odd middles)
};

/// Rank-normalised split-R-hat of `chains` (M >= 1 chains, the shortest with at
/// least 4 draws, every draw finite). Throws InvalidParameter otherwise.
RhatDiagnostic split_rhat(const std::vector<std::vector<double>>& chains);
/// split_rhat(chains).rhat, or NaN where it is undefined (no chain, a chain
/// shorter than 4 draws, a non-finite draw): what the reports print.
double split_rhat_or_nan(const std::vector<std::vector<double>>& chains);

/// Normal scores z_i = Phi^{-1}((r_i - 3/8) / (S + 1/4)) of the S `draws`, r_i the
/// rank of draw i (1..S, the mean rank for tied draws); in the input order.
std::vector<double> rank_normalized_scores(const std::vector<double>& draws);

}  // namespace arches
