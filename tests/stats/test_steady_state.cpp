// The per-point steady-state check: a stationary series passes, a drifting one fails.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/rng.h"
#include "arches/steady_state.h"

using namespace arches;

TEST(SteadyState, StationaryNoisePassesAndARampFails) {
    Rng rng(3);
    std::vector<double> flat, ramp;
    for (int k = 0; k < 400; ++k) {
        const double noise = 0.002 * (rng.uniform() - 0.5);  // std 0.002/sqrt(12) = 5.8e-4
        flat.push_back(0.82 + noise);
        ramp.push_back(0.80 + 1e-4 * k + noise);  // a compaction of 0.04 over 400 taps
    }
    const SteadyStateReport f = steady_state_report(flat);
    EXPECT_TRUE(f.steady);
    EXPECT_NEAR(f.mean, 0.82, 4 * 5.8e-4 / std::sqrt(400.0));  // 4 standard errors
    EXPECT_NEAR(f.std_dev, 0.002 / std::sqrt(12.0), 0.1 * 0.002 / std::sqrt(12.0));
    EXPECT_LT(f.tau, 1.0);  // white noise: tau = 0.5 plus a few positive lags by chance
    const SteadyStateReport r = steady_state_report(ramp);
    EXPECT_FALSE(r.steady);
    EXPECT_NEAR(r.slope, 1e-4, 5e-6);  // slope s.e. ~ 5.8e-4 / sqrt(sum (k - 200)^2) = 1e-7
    EXPECT_GT(r.slope_sigma, 3.0);
    EXPECT_GT(r.drift_sigma, 3.0);
    ASSERT_EQ(r.block_means.size(), 4u);
    EXPECT_NEAR(r.block_means[3] - r.block_means[0], 0.03, 1e-3);  // 3 blocks of 100 taps apart
}
