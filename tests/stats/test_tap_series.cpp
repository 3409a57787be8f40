// Tap-to-tap means and standard errors with autocorrelation.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/errors.h"
#include "arches/rng.h"
#include "random_draws.h"
#include "arches/tap_series.h"

namespace arches {
namespace {

using test::standard_normal;

TEST(TapSeries, UncorrelatedSeries) {
    // iid N(3, 0.5^2), n = 4000: tau_int = 1/2 (estimator sd ~ 0.05 here), sem = 0.5/sqrt(4000).
    Rng rng(5);
    std::vector<double> v;
    for (int k = 0; k < 4000; ++k) v.push_back(3.0 + 0.5 * standard_normal(rng));
    const SeriesSummary s = summarize_series(v);
    EXPECT_NEAR(s.mean, 3.0, 4.0 * 0.5 / std::sqrt(4000.0));
    EXPECT_NEAR(s.tau_int, 0.5, 0.15);
    EXPECT_NEAR(s.sem, 0.5 / std::sqrt(4000.0), 0.25 * 0.5 / std::sqrt(4000.0));
}

TEST(TapSeries, AutoregressiveSeries) {
    // AR(1) x_t = rho x_{t-1} + e_t with rho = 0.8: tau_int = (1 + rho) / (2 (1 - rho)) = 4.5,
    // var = 1 / (1 - rho^2). With n = 20000 the windowed estimate is within ~10%; we allow 20%.
    Rng rng(9);
    const double rho = 0.8;
    std::vector<double> v;
    double x = 0.0;
    for (int k = 0; k < 20000; ++k) {
        x = rho * x + standard_normal(rng);
        v.push_back(x);
    }
    const SeriesSummary s = summarize_series(v);
    EXPECT_NEAR(s.tau_int, 4.5, 0.9);
    const double expected_sem = std::sqrt(2.0 * 4.5 / (1.0 - rho * rho) / 20000.0);
    EXPECT_NEAR(s.sem, expected_sem, 0.15 * expected_sem);
    // The naive sem would be 3x too small.
    EXPECT_GT(s.sem, 2.5 * s.std / std::sqrt(20000.0));
}

TEST(TapSeries, PooledRatio) {
    // Every tap has ratio exactly 2 with a varying count: mean 2, zero error.
    const std::vector<double> num{2, 8, 6, 0, 10}, den{1, 4, 3, 0, 5};
    const SeriesSummary s = summarize_ratio(num, den);
    EXPECT_DOUBLE_EQ(s.mean, 2.0);
    EXPECT_NEAR(s.sem, 0.0, 1e-15);
    // Pooled, not a mean of per-tap ratios: (1 + 9) / (1 + 3) = 2.5, not (1 + 3) / 2.
    const SeriesSummary p = summarize_ratio({1, 9}, {1, 3});
    EXPECT_DOUBLE_EQ(p.mean, 2.5);
    EXPECT_TRUE(std::isnan(summarize_ratio({0, 0}, {0, 0}).mean));
    EXPECT_THROW(summarize_ratio({1}, {1, 2}), InvalidParameter);
}

}  // namespace
}  // namespace arches
