// Gamma_min from independent replicas per Gamma point, with a bootstrap over replicas.
//
// Synthetic curve: phi(Gamma) = 0.8 + 0.02 (ln Gamma - ln 5)^2 on the grid below
// (which does not contain 5), each replica's level drawn about it with sd 0.003
// (deposit-to-deposit spread) and a within-chain sem of 5e-4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "arches/analysis_report.h"
#include "arches/errors.h"
#include "arches/normal_distribution.h"
#include "arches/rng.h"
#include "random_draws.h"

namespace arches {
namespace {

using test::standard_normal;

const std::vector<double> kGrid{1.5, 2.5, 3.5, 4.5, 6.0, 8.0, 11.0};
constexpr double kTrueMin = 5.0;
constexpr double kCurvature = 0.02;
constexpr double kLevelSd = 0.003;
constexpr double kWithinSem = 5e-4;

double parabola(double g) { return 0.8 + kCurvature * std::pow(std::log(g) - std::log(kTrueMin), 2); }

SeriesSummary replica(double mean, double sem) {
    SeriesSummary s;
    s.mean = mean;
    s.sem = sem;
    s.tau_int = 5.0;
    s.taps = 1000;
    return s;
}

// M replicas per point with levels curve(Gamma) + kLevelSd * N(0, 1).
std::vector<std::vector<SeriesSummary>> random_replicas(Rng& rng, int m, double (*curve)(double)) {
    std::vector<std::vector<SeriesSummary>> out;
    for (double g : kGrid) {
        std::vector<SeriesSummary> v;
        for (int r = 0; r < m; ++r) v.push_back(replica(curve(g) + kLevelSd * standard_normal(rng), kWithinSem));
        out.push_back(v);
    }
    return out;
}

// M replicas per point whose levels are the curve plus kLevelSd times fixed normal
// scores rescaled to mean 0 and sample sd 1: every point mean is the curve itself,
// and every point has the same between-replica spread.
std::vector<std::vector<SeriesSummary>> pattern_replicas(int m) {
    std::vector<double> e;
    for (int i = 1; i <= m; ++i) e.push_back(normal_quantile((i - 0.375) / (m + 0.25)));
    double mean = 0.0, ss = 0.0;
    for (double x : e) mean += x / m;
    for (double x : e) ss += (x - mean) * (x - mean);
    for (double& x : e) x = (x - mean) / std::sqrt(ss / (m - 1));
    std::vector<std::vector<SeriesSummary>> out;
    for (double g : kGrid) {
        std::vector<SeriesSummary> v;
        for (double x : e) v.push_back(replica(parabola(g) + kLevelSd * x, kWithinSem));
        out.push_back(v);
    }
    return out;
}

TEST(GammaMinReplicas, RecoversKnownMinimum) {
    // 40 synthetic data sets of M = 16 replicas. Every point mean has sd
    // 0.003 / 4 = 7.5e-4 while the end points lie 0.02 * 1.2^2 = 0.029 and 0.012 above the
    // minimum: the lowest point is always interior and the fitted parabola opens upwards,
    // in the data and in (practically) every bootstrap replicate.
    const int datasets = 40, m = 16;
    Rng rng(41);
    int misses = 0;
    double sum_sq = 0.0, sum_u = 0.0;
    for (int d = 0; d < datasets; ++d) {
        const GammaMinReplicas g = locate_gamma_min_from_replicas(kGrid, random_replicas(rng, m, parabola));
        ASSERT_EQ(g.estimate.method, "parabola_ln_gamma");
        EXPECT_EQ(g.bootstrap, "replicas");
        EXPECT_GT(g.interior_fraction, 0.95);
        EXPECT_EQ(g.estimate.points_used, 5);
        const double err = g.estimate.value - kTrueMin;
        misses += std::fabs(err) > 3.0 * g.estimate.uncertainty;
        sum_sq += err * err;
        sum_u += g.estimate.uncertainty;
    }
    // Within 3 reported uncertainties of the truth: the uncertainty rests on 16 replica
    // means per point and is itself uncertain (sd ~25%), so the standardised error is
    // t-like rather than normal; 200 such data sets gave 97.5% coverage. Expected misses
    // 1 of 40; 7 or more has probability ~1e-4 (binomial).
    EXPECT_LE(misses, 6);
    // Calibration: the rms error over the data sets against the mean reported
    // uncertainty. Expected ~1 (the bootstrap's (M - 1) / M makes it 3% low);
    // the rms of 40 errors is uncertain by 1 / sqrt(80) = 11% and the mean of 40
    // uncertainties by 4%, so 3 sd of the ratio is ~36%: [0.65, 1.4].
    const double ratio = std::sqrt(sum_sq / datasets) / (sum_u / datasets);
    EXPECT_GT(ratio, 0.65);
    EXPECT_LT(ratio, 1.4);
}

TEST(GammaMinReplicas, UncertaintyScalesAsOneOverSqrtM) {
    // Replica levels with the same sample sd at every point and M = 4 or 16, point
    // means on the curve: the estimate is the true minimum (the parabola is exact), and
    // only the bootstrap sets the uncertainty. Resampling M values with replacement
    // gives a mean with variance (M - 1) / M * sd^2 / M, so the uncertainty ratio is
    // 2 * sqrt((3/4) / (15/16)) = 1.789 for a vertex linear in the point means (the
    // spread is 2-4% of Gamma_min, so it is). Each half-68% range of 1000 replicates
    // has a Monte Carlo error of ~3.4% (order-statistic variance p(1-p) / (n f(q)^2) at
    // p = 0.16), the ratio ~4.8%; 3 sd gives [1.53, 2.05], which excludes neither 1.79
    // nor the naive 1 / sqrt(M) ratio of 2.
    const GammaMinReplicas few = locate_gamma_min_from_replicas(kGrid, pattern_replicas(4));
    const GammaMinReplicas many = locate_gamma_min_from_replicas(kGrid, pattern_replicas(16));
    EXPECT_NEAR(few.estimate.value, kTrueMin, 1e-9);
    EXPECT_NEAR(many.estimate.value, kTrueMin, 1e-9);
    const double ratio = few.estimate.uncertainty / many.estimate.uncertainty;
    EXPECT_GT(ratio, 1.53);
    EXPECT_LT(ratio, 2.05);

    // Against linear error propagation: sd(Gamma_min)^2 = sum_k (dGamma_min/dphi_k)^2 s_k^2
    // with s_k^2 = (M - 1) / M * 0.003^2 / M, the derivatives by finite differences of the
    // estimate alone (replicates = 0). Monte Carlo 3 x 3.4% plus ~1% nonlinearity: 12%.
    const int m = 16;
    const double s2 = (m - 1.0) / m * kLevelSd * kLevelSd / m, h = 1e-6;
    double var = 0.0;
    for (size_t k = 0; k < kGrid.size(); ++k) {
        std::vector<std::vector<SeriesSummary>> shifted = pattern_replicas(m);
        for (SeriesSummary& s : shifted[k]) s.mean += h;
        const double dg = (locate_gamma_min_from_replicas(kGrid, shifted, 2, 0).estimate.value -
                           locate_gamma_min_from_replicas(kGrid, pattern_replicas(m), 2, 0).estimate.value) / h;
        var += dg * dg * s2;
    }
    EXPECT_NEAR(many.estimate.uncertainty / std::sqrt(var), 1.0, 0.12);
}

double rising(double g) { return 0.8 + 0.01 * std::log(g); }

TEST(GammaMinReplicas, MonotonicCurveHasNoInteriorMinimum) {
    // phi rising with Gamma, M = 16: the first two points differ by 0.01 ln(2.5 / 1.5)
    // = 0.0051, 4.8 sd of the difference of their means (0.003 sqrt(2 / 16)), so the
    // lowest point is the first (the grid answer: 1.5 +- half the gap to 2.5) and a
    // bootstrap replicate rarely finds anything else (200 data sets: at most 0.2% of
    // replicates); we ask < 5%.
    Rng rng(43);
    const GammaMinReplicas g = locate_gamma_min_from_replicas(kGrid, random_replicas(rng, 16, rising));
    EXPECT_EQ(g.estimate.method, "grid");
    EXPECT_EQ(g.estimate.value, 1.5);
    EXPECT_EQ(g.estimate.uncertainty, 0.5);
    EXPECT_EQ(g.estimate.nearest_point, 0);
    EXPECT_LT(g.interior_fraction, 0.05);
}

TEST(GammaMinReplicas, OneReplicaPerPointIsTodaysBootstrap) {
    // With a single replica everywhere the parametric bootstrap from the within-chain
    // sems is locate_gamma_min's, draw for draw (same seed, same stream for the fitted
    // points): equal to the last bit.
    Rng rng(44);
    std::vector<PointResult> points;
    std::vector<std::vector<SeriesSummary>> replicas;
    for (double g : kGrid) {
        PointResult p;
        p.gamma = g;
        p.phi = replica(parabola(g) + 1e-3 * standard_normal(rng), 1e-3);
        points.push_back(p);
        replicas.push_back({p.phi});
    }
    for (size_t n : {kGrid.size(), size_t{3}}) {  // the parabola, then the minimum at the edge ("grid")
        points.resize(n);
        replicas.resize(n);
        std::vector<double> gamma(kGrid.begin(), kGrid.begin() + static_cast<std::ptrdiff_t>(n));
        const GammaMin today = locate_gamma_min(points, 2, 500, 7);
        const GammaMinReplicas g = locate_gamma_min_from_replicas(gamma, replicas, 2, 500, 7);
        EXPECT_EQ(g.bootstrap, "within_chain");
        EXPECT_EQ(g.estimate.method, today.method);
        EXPECT_EQ(g.estimate.value, today.value);
        EXPECT_EQ(g.estimate.uncertainty, today.uncertainty);
        EXPECT_EQ(g.estimate.nearest_point, today.nearest_point);
        EXPECT_EQ(g.estimate.points_used, today.points_used);
    }
}

TEST(GammaMinReplicas, InputOrderMixedReplicasAndErrors) {
    // Points in reverse order: the same estimate (the points are sorted by Gamma
    // first), nearest_point indexing the caller's order.
    Rng rng(45);
    std::vector<std::vector<SeriesSummary>> replicas = random_replicas(rng, 6, parabola);
    const GammaMinReplicas forward = locate_gamma_min_from_replicas(kGrid, replicas);
    std::vector<double> gamma_rev(kGrid.rbegin(), kGrid.rend());
    std::vector<std::vector<SeriesSummary>> replicas_rev(replicas.rbegin(), replicas.rend());
    const GammaMinReplicas reverse = locate_gamma_min_from_replicas(gamma_rev, replicas_rev);
    EXPECT_EQ(reverse.estimate.value, forward.estimate.value);
    EXPECT_EQ(reverse.estimate.uncertainty, forward.estimate.uncertainty);
    EXPECT_EQ(gamma_rev[static_cast<size_t>(reverse.estimate.nearest_point)],
              kGrid[static_cast<size_t>(forward.estimate.nearest_point)]);
    // One replica (with its sem) at some points, several at the others.
    replicas[2].resize(1);
    replicas[5].resize(1);
    const GammaMinReplicas mixed = locate_gamma_min_from_replicas(kGrid, replicas);
    EXPECT_EQ(mixed.bootstrap, "mixed");
    EXPECT_GT(mixed.estimate.uncertainty, 0.0);
    // No data anywhere, and malformed input.
    const std::vector<std::vector<SeriesSummary>> empty(kGrid.size(), {replica(std::nan(""), std::nan(""))});
    EXPECT_EQ(locate_gamma_min_from_replicas(kGrid, empty).estimate.method, "none");
    EXPECT_THROW(locate_gamma_min_from_replicas({1.0, 2.0}, replicas), InvalidParameter);
    std::vector<double> bad = kGrid;
    bad[3] = 0.0;
    EXPECT_THROW(locate_gamma_min_from_replicas(bad, replicas), InvalidParameter);
    EXPECT_THROW(locate_gamma_min_from_replicas(kGrid, replicas, 0), InvalidParameter);
}

}  // namespace
}  // namespace arches
