// Rank-normalised split-R-hat (Vehtari et al. 2021) on synthetic chains.
//
// Sampling spread used below: for m split chains of n draws that do sample one
// distribution, B / W is ~ F(m - 1, m (n - 1)) ~ chi^2_{m-1} / (m - 1) times
// var(chain mean) n / var, so R-hat - 1 ~ (F - 1) / (2 n) for independent draws
// and ~ F / (2 n_eff) with n_eff = n / (2 tau_int) for correlated ones: of order
// 1 / (chain length), with a relative spread sqrt(2 / (m - 1)).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "arches/errors.h"
#include "arches/rng.h"
#include "arches/split_rhat.h"
#include "random_draws.h"

namespace arches {
namespace {

using test::standard_normal;

std::vector<std::vector<double>> normal_chains(Rng& rng, int chains, int length, const std::vector<double>& mean,
                                               const std::vector<double>& sd) {
    std::vector<std::vector<double>> out(static_cast<size_t>(chains));
    for (int j = 0; j < chains; ++j)
        for (int t = 0; t < length; ++t)
            out[static_cast<size_t>(j)].push_back(mean[static_cast<size_t>(j)] +
                                                  sd[static_cast<size_t>(j)] * standard_normal(rng));
    return out;
}

// AR(1) x_t = phi x_{t-1} + e_t, e_t ~ N(0, 1), started from the stationary law.
std::vector<double> ar1_chain(Rng& rng, int length, double phi) {
    std::vector<double> v;
    double x = standard_normal(rng) / std::sqrt(1.0 - phi * phi);
    for (int t = 0; t < length; ++t) {
        v.push_back(x);
        x = phi * x + standard_normal(rng);
    }
    return v;
}

TEST(SplitRhat, HandComputedFourDraws) {
    // One chain {1, 2, 3, 4}: halves {1, 2}, {3, 4}; S = 4, ranks 1..4, so
    // z = (-a, -b, b, a) with a = Phi^{-1}(3.625 / 4.25), b = Phi^{-1}(2.625 / 4.25),
    // W = (a - b)^2 / 2, B = (a + b)^2, R-hat = sqrt(1/2 + ((a + b) / (a - b))^2).
    // Folded about the median 2.5: {1.5, 0.5 | 0.5, 1.5}, ties ranked 1.5 and 3.5,
    // z = (c, -c | -c, c) with c = Phi^{-1}(3.125 / 4.25): B = 0, so R-hat = sqrt(1/2).
    // Reference digits from an independent quantile (AS241); 1e-12 is round-off.
    const RhatDiagnostic d = split_rhat({{1.0, 2.0, 3.0, 4.0}});
    const double a = 1.0491313979639711, b = 0.29930691046566704;
    EXPECT_NEAR(d.bulk, std::sqrt(0.5 + std::pow((a + b) / (a - b), 2)), 1e-12);
    EXPECT_NEAR(d.bulk, 1.9323616817508809, 1e-12);
    EXPECT_NEAR(d.folded, std::sqrt(0.5), 1e-12);
    EXPECT_EQ(d.rhat, d.bulk);
    EXPECT_EQ(d.split_chains, 2);
    EXPECT_EQ(d.draws_per_split_chain, 2);
    EXPECT_EQ(d.draws_dropped, 0);
}

TEST(SplitRhat, RankNormalisationAveragesTies) {
    // {3, 1, 2, 2}: ranks {4, 1, 2.5, 2.5}; (r - 3/8) / (4 + 1/4) = 0.8529..., 0.1470..., 0.5, 0.5.
    // Phi^{-1}(0.8529411764705882) = 1.0491313979639711 (AS241); 1e-12 is round-off.
    const std::vector<double> z = rank_normalized_scores({3.0, 1.0, 2.0, 2.0});
    ASSERT_EQ(z.size(), 4u);
    EXPECT_NEAR(z[0], 1.0491313979639711, 1e-12);
    EXPECT_NEAR(z[1], -1.0491313979639711, 1e-12);
    EXPECT_NEAR(z[2], 0.0, 1e-15);
    EXPECT_NEAR(z[3], 0.0, 1e-15);
}

TEST(SplitRhat, SameDistributionIsNearOne) {
    // 4 chains of 2000 iid N(0, 1): m = 8 split chains of n = 1000, so
    // R-hat - 1 ~ (F - 1) / 2000 with F ~ chi^2_7 / 7: sd sqrt(2/7) / 2000 = 2.7e-4,
    // and even F = 6 (a 1e-6 tail) gives 2.5e-3. Both parts within 3e-3 of 1
    // (11 sd), hence below Vehtari et al.'s 1.01 threshold with room to spare.
    Rng rng(21);
    const RhatDiagnostic d = split_rhat(normal_chains(rng, 4, 2000, {0, 0, 0, 0}, {1, 1, 1, 1}));
    EXPECT_NEAR(d.bulk, 1.0, 3e-3);
    EXPECT_NEAR(d.folded, 1.0, 3e-3);
    EXPECT_LT(d.rhat, 1.005);
}

TEST(SplitRhat, ShiftedMeansAreFlagged) {
    // Chains N(0, 1), N(0, 1), N(1, 1), N(1, 1): on the rank scale the pooled mixture
    // (variance 5/4) becomes N(0, 1), the chain means +-0.5 / sqrt(5/4) = +-0.447,
    // W = 1 - 0.2 = 0.8, B / n = 8 * 0.2 / 7, so R-hat^2 = 1 + 0.2286 / 0.8 and
    // R-hat = 1.134. Each chain mean is uncertain by 1/sqrt(1000) = 0.03 of the shift,
    // B by ~9%, R-hat by ~0.012 (200 seeds: 1.134 +- 0.006); we allow 0.03.
    Rng rng(22);
    const RhatDiagnostic d = split_rhat(normal_chains(rng, 4, 2000, {0, 0, 1, 1}, {1, 1, 1, 1}));
    EXPECT_NEAR(d.bulk, 1.134, 0.03);
    EXPECT_GT(d.rhat, 1.1);
}

TEST(SplitRhat, ScaleDifferenceIsSeenByFolding) {
    // Chains N(0, 1), N(0, 1), N(0, 4), N(0, 4): same location, so bulk - 1 is the
    // iid spread (2.7e-4, allow 3e-3). Folded, |x| has chain means 0.80 and 1.60
    // and variances 0.36 and 1.45: on the raw scale R-hat^2 = 1 + (8 * 0.4^2 / 7) / 0.91,
    // R-hat = 1.095; rank normalisation (which shortens the wide chains' tail) gives
    // 1.080 +- 0.005 over 200 seeds; 1.05 is 6 sd below.
    Rng rng(23);
    const RhatDiagnostic d = split_rhat(normal_chains(rng, 4, 2000, {0, 0, 0, 0}, {1, 1, 2, 2}));
    EXPECT_NEAR(d.bulk, 1.0, 3e-3);
    EXPECT_GT(d.folded, 1.05);
    EXPECT_EQ(d.rhat, d.folded);
}

TEST(SplitRhat, AutocorrelatedChains) {
    // AR(1), phi = 0.9: tau_int = (1 + phi) / (2 (1 - phi)) = 9.5 taps. 4 chains of
    // 10000: split chains of 5000 have n_eff = 5000 / 19 = 263, so
    // R-hat - 1 ~ F / (2 n_eff) = 0.0019 +- 0.001 (F ~ chi^2_7 / 7; a 1e-6 tail, F = 6,
    // gives 0.011): below 1.02 (18 sd; the brief's 1.05 is looser still).
    Rng rng(24);
    std::vector<std::vector<double>> chains;
    for (int j = 0; j < 4; ++j) chains.push_back(ar1_chain(rng, 10000, 0.9));
    EXPECT_LT(split_rhat(chains).rhat, 1.02);
    // The same process with a drift of 4 sd (sd = 1 / sqrt(1 - phi^2) = 2.29) along one
    // chain: its halves differ by 2 sd. Raw scale: half means 1 and 3 sd among six at 0,
    // R-hat^2 = 1 + (8 / 7) / 1.08, R-hat = 1.43; rank normalisation compresses the
    // drifting chain's far values to 1.31 +- 0.01 (200 seeds). Flagged: > 1.2.
    const double sd = 1.0 / std::sqrt(1.0 - 0.81);
    for (size_t t = 0; t < chains[3].size(); ++t) chains[3][t] += 4.0 * sd * static_cast<double>(t) / 10000.0;
    EXPECT_GT(split_rhat(chains).rhat, 1.2);
    // M = 1: the trending chain alone (split into its halves) is flagged too:
    // halves 2 sd apart, R-hat 1.57 +- 0.04 over 200 seeds; > 1.3. A stationary chain
    // alone: m = 2, F ~ chi^2_1, R-hat - 1 ~ F / 526, so 1.05 needs F > 26 (p ~ 3e-7).
    EXPECT_GT(split_rhat({chains[3]}).rhat, 1.3);
    EXPECT_LT(split_rhat({chains[0]}).rhat, 1.05);
}

TEST(SplitRhat, ConstantAndSeparatedChains) {
    // Every draw identical: W = B = 0, R-hat is defined as 1 (nothing tells the chains apart).
    const RhatDiagnostic same = split_rhat({{2.0, 2.0, 2.0, 2.0, 2.0}, {2.0, 2.0, 2.0, 2.0}});
    EXPECT_EQ(same.rhat, 1.0);
    EXPECT_EQ(same.bulk, 1.0);
    EXPECT_EQ(same.folded, 1.0);
    // Constant chains at different values never meet: W = 0 < B, R-hat = +inf.
    const RhatDiagnostic apart = split_rhat({{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}});
    EXPECT_EQ(apart.bulk, std::numeric_limits<double>::infinity());
    EXPECT_EQ(apart.rhat, std::numeric_limits<double>::infinity());
}

TEST(SplitRhat, UnequalChainsAreTruncatedToTheShortest) {
    // Lengths 9 and 12: both cut to their first 9 draws, halves of 4 (the 5th dropped):
    // 21 - 16 = 5 draws unused, and the result is that of the truncated chains exactly.
    Rng rng(25);
    std::vector<std::vector<double>> chains(2);
    for (int t = 0; t < 9; ++t) chains[0].push_back(standard_normal(rng));
    for (int t = 0; t < 12; ++t) chains[1].push_back(standard_normal(rng));
    const RhatDiagnostic d = split_rhat(chains);
    EXPECT_EQ(d.draws_per_split_chain, 4);
    EXPECT_EQ(d.split_chains, 4);
    EXPECT_EQ(d.draws_dropped, 5);
    std::vector<std::vector<double>> cut = chains;
    cut[1].resize(9);
    const RhatDiagnostic c = split_rhat(cut);
    EXPECT_EQ(d.bulk, c.bulk);
    EXPECT_EQ(d.folded, c.folded);
}

TEST(SplitRhat, RejectsUnusableInput) {
    EXPECT_THROW(split_rhat({}), InvalidParameter);
    EXPECT_THROW(split_rhat({{1.0, 2.0, 3.0, 4.0}, {1.0, 2.0, 3.0}}), InvalidParameter);
    EXPECT_THROW(split_rhat({{1.0, 2.0, std::nan(""), 4.0}}), InvalidParameter);
    try {
        split_rhat({{1.0, 2.0, 3.0, 4.0}, {1.0, 2.0}});
        FAIL() << "no exception";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "split_rhat chains[1].size()");
    }
}

}  // namespace
}  // namespace arches
