// Maximum-likelihood tail fits recover the parameters of synthetic samples.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/errors.h"
#include "arches/rng.h"
#include "random_draws.h"
#include "arches/tail_fit.h"

namespace arches {
namespace {

using test::standard_normal;

// 200 taps of 100 forces each, binned with the analysis defaults.
template <typename Draw>
BinnedSamples synthetic(Draw draw, uint64_t seed) {
    Rng rng(seed);
    BinnedSamples s;
    for (int t = 0; t < 200; ++t) {
        s.begin_tap();
        for (int k = 0; k < 100; ++k) s.add(draw(rng));
    }
    return s;
}

TEST(TailFit, IncompleteGammaKnownValues) {
    // Gamma(1, x) = e^-x; Gamma(1/2, x) = sqrt(pi) erfc(sqrt(x)); both branches (x < a+1, x > a+1).
    for (double x : {0.3, 1.5, 4.0, 30.0}) {
        EXPECT_NEAR(log_upper_incomplete_gamma(1.0, x), -x, 1e-12);
        EXPECT_NEAR(log_upper_incomplete_gamma(0.5, x), std::log(std::sqrt(M_PI) * std::erfc(std::sqrt(x))), 1e-10);
    }
    EXPECT_NEAR(log_upper_incomplete_gamma(2.5, 0.0), std::lgamma(2.5), 1e-14);
}

TEST(TailFit, RecoversExponential) {
    // f ~ Exp(mean 2 mg). In units of the mean the tail above 1 is exp(-(x-1)):
    // c = 1. About 7400 tail values -> relative error of c ~ 1.2%; we allow 5%.
    const BinnedSamples s = synthetic([](Rng& r) { return -2.0 * std::log(1.0 - r.uniform()); }, 11);
    const TailFit fit = fit_tail(s);
    ASSERT_TRUE(fit.valid);
    EXPECT_NEAR(fit.mean, 2.0, 0.05);  // 20000 values, sd of the mean 0.014
    EXPECT_NEAR(fit.exponential.c, 1.0, 0.05);
    EXPECT_NEAR(fit.stretched.alpha, 1.0, 0.1);
    EXPECT_LT(fit.exponential.aic, fit.gaussian.aic - 100.0);  // decisively not Gaussian
    EXPECT_NE(fit.best_by_aic, "gaussian");
    EXPECT_LT(fit.alpha_low, 1.0);
    EXPECT_GT(fit.alpha_high, 1.0);
    EXPECT_LT(fit.alpha_high - fit.alpha_low, 0.4);
    // The stretched fit nests both: its likelihood can only be higher.
    EXPECT_GE(fit.stretched.log_likelihood, fit.exponential.log_likelihood - 1e-6);
}

TEST(TailFit, RecoversGaussian) {
    // f = |N(0, 1)|: p ~ exp(-f^2/2), mean sqrt(2/pi). In units of the mean,
    // p ~ exp(-c x^2) with c = mean^2 / 2 = 1/pi. About 6500 tail values:
    // c within 3%, alpha within 0.15 of 2.
    const BinnedSamples s = synthetic([](Rng& r) { return std::fabs(standard_normal(r)); }, 12);
    const TailFit fit = fit_tail(s);
    ASSERT_TRUE(fit.valid);
    EXPECT_NEAR(fit.gaussian.c, 1.0 / M_PI, 0.03 / M_PI);
    EXPECT_NEAR(fit.stretched.alpha, 2.0, 0.15);
    EXPECT_LT(fit.gaussian.aic, fit.exponential.aic - 100.0);
    EXPECT_NE(fit.best_by_aic, "exponential");
    EXPECT_LT(fit.alpha_low, 2.0);
    EXPECT_GT(fit.alpha_high, 2.0);
}

TEST(TailFit, TooFewTailValuesIsInvalid) {
    BinnedSamples s;
    for (double v : {1.0, 1.0, 1.0}) s.add(v);
    EXPECT_FALSE(fit_tail(s).valid);
    TailFitDef bad;
    bad.threshold = 0.0;
    EXPECT_THROW(fit_tail(s, bad), InvalidParameter);
}

}  // namespace
}  // namespace arches
