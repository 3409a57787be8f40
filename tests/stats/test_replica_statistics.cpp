// Between-replica means and standard errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arches/errors.h"
#include "arches/replica_statistics.h"
#include "arches/rng.h"
#include "random_draws.h"

namespace arches {
namespace {

using test::standard_normal;

SeriesSummary replica(double mean, double sem, double tau, int64_t taps) {
    SeriesSummary s;
    s.mean = mean;
    s.sem = sem;
    s.tau_int = tau;
    s.taps = taps;
    return s;
}

// AR(1) x_t = rho x_{t-1} + e_t, e_t ~ N(0, 1), started from the stationary law.
std::vector<double> ar1_chain(Rng& rng, int length, double rho) {
    std::vector<double> v;
    double x = standard_normal(rng) / std::sqrt(1.0 - rho * rho);
    for (int t = 0; t < length; ++t) {
        v.push_back(x);
        x = rho * x + standard_normal(rng);
    }
    return v;
}

TEST(ReplicaStatistics, HandMadeSummaries) {
    // Means 1, 2, 4: mean 7/3, sd_between = sqrt((16 + 1 + 25) / 9 / 2) = sqrt(7/3),
    // sem_between = sqrt(7/3) / sqrt(3) = sqrt(7) / 3; sem_within = sqrt(0.01 + 0.04 + 0.04) / 3 = 0.1;
    // n_eff = 100 / 4 + 200 / 10 + 50 / 1 = 95. The NaN replica is skipped. 1e-12: round-off.
    const ReplicaSummary s = summarize_replicas({replica(1.0, 0.1, 2.0, 100), replica(2.0, 0.2, 5.0, 200),
                                                 replica(std::nan(""), std::nan(""), 0.5, 0),
                                                 replica(4.0, 0.2, 0.5, 50)});
    EXPECT_NEAR(s.mean, 7.0 / 3.0, 1e-12);
    EXPECT_NEAR(s.sd_between, std::sqrt(7.0 / 3.0), 1e-12);
    EXPECT_NEAR(s.sem_between, std::sqrt(7.0) / 3.0, 1e-12);
    EXPECT_NEAR(s.sem_within, 0.1, 1e-12);
    EXPECT_NEAR(s.sem, std::sqrt(7.0) / 3.0, 1e-12);
    EXPECT_NEAR(s.n_eff, 95.0, 1e-12);
    EXPECT_EQ(s.taps, 350);
    EXPECT_EQ(s.replicas, 3);
    EXPECT_EQ(s.empty_replicas, 1);
    EXPECT_EQ(s.dof, 2);
    EXPECT_FALSE(s.sem_is_lower_bound);
    // Replicas that agree exactly: sem_between = 0, the within-chain sem is the floor.
    const ReplicaSummary flat = summarize_replicas({replica(0.83, 3e-4, 4.0, 500), replica(0.83, 4e-4, 4.0, 500)});
    EXPECT_EQ(flat.sem_between, 0.0);
    EXPECT_NEAR(flat.sem, 5e-4 / 2.0, 1e-15);
}

TEST(ReplicaStatistics, OneReplicaIsALowerBound) {
    const ReplicaSummary s = summarize_replicas({replica(0.84, 4e-4, 30.0, 3000)});
    EXPECT_EQ(s.replicas, 1);
    EXPECT_TRUE(s.sem_is_lower_bound);
    EXPECT_EQ(s.dof, 0);
    EXPECT_EQ(s.mean, 0.84);
    EXPECT_EQ(s.sem, 4e-4);  // sqrt(s^2) / 1 is s exactly in binary floating point
    EXPECT_TRUE(std::isnan(s.sem_between));
    EXPECT_NEAR(s.n_eff, 50.0, 1e-12);
    const ReplicaSummary none = summarize_replicas({replica(std::nan(""), std::nan(""), 0.5, 0)});
    EXPECT_EQ(none.replicas, 0);
    EXPECT_EQ(none.empty_replicas, 1);
    EXPECT_TRUE(std::isnan(none.mean));
    EXPECT_TRUE(std::isnan(none.sem));
}

TEST(ReplicaStatistics, RejectsMalformedSummaries) {
    // tau_int = 0 is the blocked estimate of a constant series: accepted, and its
    // n_eff is capped at the taps (tau floored at 1/2).
    EXPECT_DOUBLE_EQ(summarize_replicas({replica(0.8, 0.0, 0.0, 10)}).n_eff, 10.0);
    EXPECT_THROW(summarize_replicas({replica(INFINITY, 1e-3, 1.0, 10)}), InvalidParameter);
    EXPECT_THROW(summarize_replicas({replica(0.8, -1e-3, 1.0, 10)}), InvalidParameter);
    EXPECT_THROW(summarize_replicas({replica(0.8, 1e-3, 1.0, -1)}), InvalidParameter);
    try {
        summarize_replicas({replica(0.8, 1e-3, 1.0, 10), replica(0.8, 1e-3, -1.0, 10)});
        FAIL() << "no exception";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "summarize_replicas replicas[1].tau_int");
    }
}

TEST(ReplicaStatistics, RawSeriesAreSummarisedPerReplica) {
    // The series variant is summarize_series per replica, then summarize_replicas:
    // the same arithmetic, so equal to the last bit; an empty series is an empty replica.
    Rng rng(31);
    std::vector<std::vector<double>> series;
    for (int r = 0; r < 3; ++r) series.push_back(ar1_chain(rng, 200, 0.5));
    series.push_back({});
    const ReplicaSummary a = summarize_replica_series(series);
    std::vector<SeriesSummary> per;
    for (const auto& v : series) per.push_back(summarize_series(v));
    const ReplicaSummary b = summarize_replicas(per);
    EXPECT_EQ(a.mean, b.mean);
    EXPECT_EQ(a.sem, b.sem);
    EXPECT_EQ(a.sem_within, b.sem_within);
    EXPECT_EQ(a.n_eff, b.n_eff);
    EXPECT_EQ(a.replicas, 3);
    EXPECT_EQ(a.empty_replicas, 1);
}

TEST(ReplicaStatistics, Autoregressive100Replicas) {
    // M = 100 replicas of n = 500 taps of AR(1), rho = 0.8, unit innovations:
    // var = 1 / (1 - rho^2) and, exactly for finite n,
    //   Var(chain mean) = var / n [ (1 + rho) / (1 - rho) - 2 rho (1 - rho^n) / (n (1 - rho)^2) ]
    // (8.92 instead of the asymptotic 9 var / n), so the true sem of the equal-weight
    // mean is sqrt(Var(chain mean) / M) = 0.02226.
    const int m = 100, n = 500;
    const double rho = 0.8;
    const double var = 1.0 / (1.0 - rho * rho);
    const double var_mean =
        var / n * ((1.0 + rho) / (1.0 - rho) - 2.0 * rho * (1.0 - std::pow(rho, n)) / (n * (1.0 - rho) * (1.0 - rho)));
    const double truth = std::sqrt(var_mean / m);
    Rng rng(32);
    std::vector<std::vector<double>> series;
    for (int r = 0; r < m; ++r) series.push_back(ar1_chain(rng, n, rho));
    const ReplicaSummary s = summarize_replica_series(series);
    ASSERT_EQ(s.replicas, m);
    EXPECT_EQ(s.dof, m - 1);

    // sem_between: the chain means are Gaussian, so (M - 1) sd^2 / sigma^2 ~ chi^2_99
    // and the relative sd of sd_between is 1 / sqrt(2 (M - 1)) = 7.1%; we allow 3 sd.
    const double rel_between = 1.0 / std::sqrt(2.0 * (m - 1));
    EXPECT_NEAR(s.sem_between / truth, 1.0, 3.0 * rel_between);

    // sem_within: its sampling error is measured on the data, from the scatter of the
    // M per-replica sem^2 (rel. sd of a mean of M of them, halved for the square root;
    // ~2% here). Sokal's windowed tau_int is biased low at n / tau ~ 110 taps per
    // autocorrelation time (5000 chains: tau 4.32 for 4.5, sem -1.5%); we allow 5% of bias.
    double sum = 0.0, sum2 = 0.0;
    for (const auto& v : series) {
        const SeriesSummary r = summarize_series(v);
        sum += r.sem * r.sem;
        sum2 += std::pow(r.sem, 4);
    }
    const double mean_sem2 = sum / m;
    const double rel_within = 0.5 * std::sqrt((sum2 / m - mean_sem2 * mean_sem2) * m / (m - 1.0)) / mean_sem2 /
                              std::sqrt(static_cast<double>(m));
    EXPECT_LT(rel_within, 0.04);
    EXPECT_NEAR(s.sem_within / truth, 1.0, 0.05 + 3.0 * rel_within);

    // The two estimates agree within their combined sampling error (and the bias allowance).
    EXPECT_NEAR(s.sem_within / s.sem_between, 1.0,
                0.05 + 3.0 * std::sqrt(rel_between * rel_between + rel_within * rel_within));
    EXPECT_EQ(s.sem, std::max(s.sem_between, s.sem_within));

    // n_eff = sum n / (2 tau_r): 100 * 500 / 9 = 5556 for the true tau = 4.5. With tau_r
    // estimated (rel. sd ~ 35% per chain) E[1 / tau_hat] > 1 / tau (Jensen, ~ +12%) and tau_hat
    // is ~4% low, so n_eff is expected ~15% high, +- 3.6% (100 datasets); we allow [1.0, 1.3].
    const double n_eff_true = m * n * (1.0 - rho) / (1.0 + rho);
    EXPECT_GT(s.n_eff / n_eff_true, 1.0);
    EXPECT_LT(s.n_eff / n_eff_true, 1.3);
}

TEST(ReplicaStatistics, DepositsAtDifferentLevels) {
    // 20 replicas whose levels differ (sd 0.01 between deposits, as crystallisation
    // does) with small within-chain noise (iid, sd 0.001, 400 taps): the within-chain
    // sem is sqrt(20 * 0.001^2 / 400) / 20 = 1.1e-5, the between one 0.01 / sqrt(20)
    // = 2.2e-3 (+- 16%, 1 / sqrt(2 * 19)); the reported sem is the between one, and
    // the ratio ~200 could only fall below 50 if sd_between came out 4x low (chi^2_19 < 1.2: p < 1e-10).
    Rng rng(33);
    std::vector<std::vector<double>> series(20);
    for (auto& v : series) {
        const double level = 0.84 + 0.01 * standard_normal(rng);
        for (int t = 0; t < 400; ++t) v.push_back(level + 0.001 * standard_normal(rng));
    }
    const ReplicaSummary s = summarize_replica_series(series);
    EXPECT_EQ(s.sem, s.sem_between);
    EXPECT_GT(s.sem_between / s.sem_within, 50.0);
    EXPECT_NEAR(s.sem_between, 0.01 / std::sqrt(20.0), 3.0 * 0.16 * 0.01 / std::sqrt(20.0));
}

}  // namespace
}  // namespace arches
