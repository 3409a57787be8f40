// The standard normal CDF, quantile and deviate.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arches/errors.h"
#include "arches/normal_distribution.h"
#include "arches/rng.h"

namespace arches {
namespace {

TEST(NormalDistribution, QuantileMatchesTables) {
    // Phi^{-1}(p) to 16 digits as tabulated (R's qnorm, Wichura's AS241; the same
    // digits as Python's statistics.NormalDist().inv_cdf). The refined Acklam
    // value is good to a few ulp (~1e-15 here); we ask 1e-12 absolute, 1000x
    // tighter than the 1e-9 the R-hat needs and 1000x looser than round-off.
    struct Row {
        double p, x;
    };
    const Row rows[] = {
        {0.5, 0.0},
        {0.6, 0.2533471031357998},
        {0.75, 0.6744897501960817},
        {0.9, 1.2815515655446008},
        {0.95, 1.6448536269514715},
        {0.975, 1.9599639845400536},
        {0.99, 2.3263478740408408},
        {0.995, 2.5758293035489},
        {0.999, 3.090232306167813},
        {0.9999, 3.7190164854557084},
        {0.3, -0.5244005127080407},
        {0.025, -1.9599639845400538},
        {0.02425, -1.9729610513118845},  // Acklam's break between central and tail forms
        {1e-5, -4.2648907939228256},
        {1e-10, -6.361340902404056},
        {1e-20, -9.262340089798405},
        {1e-100, -21.27345356096532},
        {1e-300, -37.0470962993612},
    };
    for (const Row& r : rows) EXPECT_NEAR(normal_quantile(r.p), r.x, 1e-12) << "p = " << r.p;
}

TEST(NormalDistribution, QuantileInvertsTheCdf) {
    // Phi(Phi^{-1}(p)) = p on the lower half, where erfc is accurate relative. The
    // double x is at best within an ulp or so of the exact quantile, and Phi turns
    // dx into a relative dp / p = phi(x) / Phi(x) dx ~ (|x| + 1) dx (Mills' ratio),
    // with ulp(x) ~ 2.2e-16 max(1, |x|); so we allow dp / p = 2e-15 (1 + |x| (|x| + 1)),
    // ~9 ulp of x (3e-12 at p = 1e-300, where x = -37). The upper half is the
    // reflection, exact wherever 1 - p is (here p = k / 1024).
    for (double p = 1e-300; p < 0.5; p *= 3.7) {
        const double x = normal_quantile(p);
        const double tol = 2e-15 * (1.0 + std::fabs(x) * (std::fabs(x) + 1.0));
        EXPECT_NEAR(normal_cdf(x) / p, 1.0, tol) << "p = " << p;
    }
    for (int k = 1; k < 1024; ++k) {
        const double p = k / 1024.0;
        EXPECT_EQ(normal_quantile(1.0 - p), -normal_quantile(p)) << "p = " << p;
    }
    EXPECT_EQ(normal_quantile(0.0), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(normal_quantile(1.0), std::numeric_limits<double>::infinity());
    EXPECT_THROW(normal_quantile(-1e-3), InvalidParameter);
    EXPECT_THROW(normal_quantile(1.5), InvalidParameter);
    EXPECT_THROW(normal_quantile(std::nan("")), InvalidParameter);
    // Phi(1.96) from the table of the CDF: 0.9750021048517795 (1e-15 ~ round-off).
    EXPECT_NEAR(normal_cdf(1.96), 0.9750021048517795, 1e-15);
}

TEST(NormalDistribution, DeviatesHaveUnitVariance) {
    // 10^5 draws: the sample mean has sd 1/sqrt(n) = 0.0032 and the sample variance
    // sd sqrt(2/n) = 0.0045; we allow 4 sd.
    Rng rng(17);
    const int n = 100000;
    double s = 0.0, ss = 0.0;
    for (int k = 0; k < n; ++k) {
        const double z = standard_normal_deviate(rng);
        s += z;
        ss += z * z;
    }
    const double mean = s / n;
    EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(n));
    EXPECT_NEAR(ss / n - mean * mean, 1.0, 4.0 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace arches
