// Tap series kept in bounded memory: exact up to the capacity, blocking method beyond.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/bounded_series.h"
#include "arches/errors.h"
#include "arches/rng.h"
#include "random_draws.h"
#include "arches/tap_series.h"

namespace arches {
namespace {

using test::standard_normal;

std::vector<double> ar1(int n, double rho, uint64_t seed) {
    Rng rng(seed);
    std::vector<double> v;
    double x = 0.0;
    for (int k = 0; k < n; ++k) {
        x = rho * x + standard_normal(rng);
        v.push_back(3.0 + x);
    }
    return v;
}

TEST(BoundedSeries, BitIdenticalUpToTheCapacity) {
    // 1024 taps in 1024 entries: one entry per tap, so the very same arithmetic as the full series.
    const std::vector<double> v = ar1(1024, 0.8, 3);
    BoundedSeries s(1024);
    for (double x : v) s.push(x);
    EXPECT_EQ(s.taps_per_entry(), 1);
    const SeriesSummary a = s.summary(), b = summarize_series(v);
    EXPECT_EQ(a.mean, b.mean);
    EXPECT_EQ(a.sem, b.sem);
    EXPECT_EQ(a.tau_int, b.tau_int);
    EXPECT_EQ(a.window, b.window);

    Rng rng(4);
    std::vector<double> num, den;
    BoundedRatioSeries r(1024);
    for (int t = 0; t < 1000; ++t) {
        r.begin_tap();
        double n = 0.0, d = 0.0;
        const int values = static_cast<int>(rng.below(20));
        for (int k = 0; k < values; ++k) {
            const double f = 1.0 + rng.uniform();
            r.add(f);
            n += f;
            d += 1.0;
        }
        num.push_back(n);
        den.push_back(d);
    }
    const SeriesSummary ra = r.summary(), rb = summarize_ratio(num, den);
    EXPECT_EQ(ra.mean, rb.mean);
    EXPECT_EQ(ra.sem, rb.sem);
    EXPECT_EQ(ra.tau_int, rb.tau_int);
}

TEST(BoundedSeries, MergedMeanIsExactAndSemAgreesWithTheFullSeries) {
    // AR(1), rho = 0.8: tau_int = (1 + rho) / (2 (1 - rho)) = 4.5 taps, var = 1 / (1 - rho^2).
    // 20000 taps in 1024 entries: merged to blocks of L = 32 taps (625 blocks), L >> tau_int.
    // The relative sd of a windowed sem estimate is ~ sqrt((2W + 1) / n) / 2 with W ~ 5 tau:
    // ~3% for the full series; from 625 block means (tau_b ~ 1/2, W_b ~ 3) ~ 5%. Both estimate
    // the same sem, so they agree within ~ 2 x sqrt(3^2 + 5^2)% ~ 12%; each is within 15% of the
    // exact value (as in TapSeries.AutoregressiveSeries).
    const int n = 20000;
    const double rho = 0.8;
    const std::vector<double> v = ar1(n, rho, 9);
    BoundedSeries s(1024);
    for (double x : v) s.push(x);
    EXPECT_EQ(s.taps_per_entry(), 32);
    EXPECT_EQ(s.memory_bytes(), BoundedSeries(1024).memory_bytes());  // storage reserved up front
    const SeriesSummary merged = s.summary(), full = summarize_series(v);
    EXPECT_EQ(merged.mean, full.mean);  // the same running sum in tap order
    EXPECT_EQ(merged.taps, n);
    const double exact_sem = std::sqrt(2.0 * 4.5 / (1.0 - rho * rho) / n);
    EXPECT_NEAR(merged.sem, full.sem, 0.12 * full.sem);
    EXPECT_NEAR(merged.sem, exact_sem, 0.15 * exact_sem);
    EXPECT_NEAR(merged.tau_int, 4.5, 0.3 * 4.5);  // tau = n sem^2 / (2 var): twice the sem error
    EXPECT_NEAR(merged.std, full.std, 1e-9 * full.std);  // running moments: exact but for rounding

    // A ratio with a varying denominator: y_t = num_t - R den_t, the same test on the merged blocks.
    Rng rng(10);
    std::vector<double> num, den;
    BoundedRatioSeries r(1024);
    for (int t = 0; t < n; ++t) {
        const double d = static_cast<double>(50 + rng.below(20));
        const double x = v[static_cast<size_t>(t)] * d;
        r.begin_tap();
        r.add(x, d);
        num.push_back(x);
        den.push_back(d);
    }
    const SeriesSummary rm = r.summary(), rf = summarize_ratio(num, den);
    EXPECT_NEAR(rm.mean, rf.mean, 1e-14 * rf.mean);  // same pooled sums, in the same order
    EXPECT_NEAR(rm.sem, rf.sem, 0.12 * rf.sem);
}

TEST(BoundedSeries, BadCapacityNamesTheOption) {
    EXPECT_THROW(BoundedSeries(3), InvalidParameter);
    EXPECT_THROW(BoundedRatioSeries(0), InvalidParameter);
    try {
        BoundedSeries bad(7);
    } catch (const InvalidParameter& e) {
        EXPECT_NE(std::string(e.what()).find("analysis.series_capacity"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace arches
