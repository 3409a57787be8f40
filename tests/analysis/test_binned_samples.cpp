// Binned samples stand in for the raw values: exact mean, PDFs and tail fits
// within bounds set by the bin width h, memory independent of the taps.
#include <gtest/gtest.h>

#include <cmath>

#include "arches/binned_samples.h"
#include "arches/errors.h"
#include "arches/rng.h"
#include "arches/tail_fit.h"
#include "random_draws.h"

namespace arches {
namespace {

using test::standard_normal;

// Weibull draws f = E^(1/beta), E ~ Exp(1): P(f > x) = exp(-x^beta), a stretched-exponential tail.
double weibull(Rng& rng, double beta) { return std::pow(-std::log(1.0 - rng.uniform()), 1.0 / beta); }

struct Both {
    std::vector<double> raw;
    BinnedSamples binned;
};

template <typename Draw>
Both draw_taps(int taps, int per_tap, Draw draw, uint64_t seed, const BinnedSamplesDef& def = {}) {
    Rng rng(seed);
    Both b{{}, BinnedSamples(def)};
    for (int t = 0; t < taps; ++t) {
        b.binned.begin_tap();
        for (int k = 0; k < per_tap; ++k) {
            const double v = draw(rng);
            b.raw.push_back(v);
            b.binned.add(v);
        }
    }
    return b;
}

TEST(BinnedSamples, ExactMeanAndPdfWithinHalfABinOfTheRawHistogram) {
    // Signed values with exact zeros, like Dev = s_zz - s_xx and |F_t|.
    const Both b = draw_taps(100, 200, [](Rng& r) {
        const double u = r.uniform();
        return u < 0.05 ? 0.0 : 1.0 + standard_normal(r);
    }, 21);
    double sum = 0.0;
    for (double v : b.raw) sum += v;
    EXPECT_EQ(b.binned.mean(), sum / static_cast<double>(b.raw.size()));  // same sum, same order
    EXPECT_EQ(b.binned.count(), static_cast<int64_t>(b.raw.size()));
    EXPECT_GT(b.binned.zeros(), 0);
    EXPECT_FALSE(b.binned.negative_bins().empty());

    // Only a log bin that straddles a PDF edge is shared out (its values lie within a relative h
    // of that edge): bound each bin's difference by the number of such values. The share follows
    // the bin's width, so the difference is the scatter of those values about an even spread:
    // in all, far fewer than half of them (placing each at its centre would move about half).
    const double unit = b.binned.mean(), lo = -3.0, hi = 5.0, width = 0.1;
    const Pdf binned = b.binned.pdf(unit, lo, hi, width);
    std::vector<double> x;
    for (double v : b.raw) x.push_back(v / unit);
    const Pdf raw = make_pdf(x, lo, hi, width);
    ASSERT_EQ(binned.counts.size(), raw.counts.size());
    EXPECT_EQ(binned.samples, raw.samples);
    const double shift = b.binned.def().relative_bin_width;
    int64_t moved_total = 0, near_total = 0;
    for (size_t k = 0; k < raw.counts.size(); ++k) {
        const double left = lo + static_cast<double>(k) * width, right = left + width;
        int64_t near_edge = 0;
        for (double v : x)
            if (std::fabs(v - left) <= shift * std::fabs(v) || std::fabs(v - right) <= shift * std::fabs(v))
                ++near_edge;
        const int64_t diff = std::llabs(binned.counts[k] - raw.counts[k]);
        EXPECT_LE(diff, near_edge) << "bin " << k;
        moved_total += diff;
        near_total += near_edge;
    }
    EXPECT_GT(moved_total, 0);  // the bound is not vacuous: some values did move
    // Shared evenly, a PDF bin receives the expected share: binomial scatter sqrt(n/4) per edge
    // from n ~ near_edge/2 values in the straddling bin, against ~n/2 moved by centre placement.
    EXPECT_LT(moved_total, near_total / 8);
    EXPECT_NEAR(binned.density[20], raw.density[20], 0.01 * raw.density[20] + 1e-12);
}

TEST(BinnedSamples, TailExponentMatchesTheRawMaximumLikelihood) {
    // 200 taps x 100 Weibull(beta = 1.5) draws, about 8500 above the mean. Binning moves every
    // ln x by at most h/2, incoherently: within the tail that shifts alpha by a relative
    // ~h^2 / var(ln x) ~ 1e-4, negligible. What matters is the cut: the values within h of it
    // (a fraction f of the tail) are known only to a bin, the straddling bin being shared out
    // by its width above the cut. Changing a fraction f of a sample at random moves an MLE by
    // about sqrt(f) sigma, so we require |alpha_binned - alpha_raw| <= sqrt(f) sigma_alpha,
    // sigma_alpha = bootstrap half-width / 1.96 (here f ~ 1.4%, bound ~0.007; seen 0.003).
    const Both b = draw_taps(200, 100, [](Rng& r) { return weibull(r, 1.5); }, 31);
    double sum = 0.0;
    for (double v : b.raw) sum += v;
    const double mean = sum / static_cast<double>(b.raw.size());
    WeightedTail raw_tail;
    for (double v : b.raw)
        if (v / mean > 1.0) raw_tail.add(v / mean);
    const TailModelFit raw = fit_tail_stretched(raw_tail, 1.0);
    const TailFit binned = fit_tail(b.binned);
    ASSERT_TRUE(binned.valid);
    const double half_width = 0.5 * (binned.alpha_high - binned.alpha_low);
    EXPECT_GT(half_width, 0.05);
    EXPECT_LT(half_width, 0.2);
    int64_t near_cut = 0;
    for (double v : b.raw) near_cut += std::fabs(v / mean - 1.0) <= b.binned.def().relative_bin_width;
    EXPECT_GT(near_cut, 0);
    const double f = static_cast<double>(near_cut) / raw_tail.total();
    EXPECT_NEAR(binned.stretched.alpha, raw.alpha, std::sqrt(f) * half_width / 1.96);
    // The tail count can differ by at most the values within a bin width h of the cut.
    EXPECT_LE(std::fabs(static_cast<double>(binned.tail_samples) - raw_tail.total()), near_cut + 0.5);
    EXPECT_NEAR(binned.exponential.c, fit_tail_fixed_alpha(raw_tail, 1.0, 1.0).c, 1e-3);
    // 200 taps in at most 64 blocks: merged to 4 taps per block, so the bootstrap unit is a
    // multiple of 4 taps.
    EXPECT_EQ(b.binned.taps_per_block(), 4);
    EXPECT_EQ(b.binned.blocks().size(), 50u);
    EXPECT_EQ(binned.block_length % 4, 0);
    int64_t in_blocks = 0;
    for (const auto& blk : b.binned.blocks()) in_blocks += blk.count;
    EXPECT_EQ(in_blocks, b.binned.count());
}

TEST(BinnedSamples, MemoryDoesNotGrowWithTheTaps) {
    // Values in [0.2, 4] with both ends present at every tap, so every block spans the same
    // bins. 320 and 5120 taps both end as 40 full blocks (of 8 and of 128 taps): with a block
    // floor below all values the memory held must be identical, whereas raw values would take
    // 16x more. With the default floor (half the running mean, ~1.05 here) a block's lowest
    // bin follows the mean at the time it was completed: +-1 bin (4 bytes) per block.
    auto fill = [](int taps, double floor) {
        BinnedSamplesDef def;
        def.block_floor = floor;
        BinnedSamples s(def);
        Rng rng(41);
        for (int t = 0; t < taps; ++t) {
            s.begin_tap();
            s.add(0.2);
            s.add(4.0);
            for (int k = 0; k < 98; ++k) s.add(0.2 + 3.8 * rng.uniform());
        }
        return s;
    };
    const BinnedSamples few = fill(320, 0.05), many = fill(5120, 0.05);
    EXPECT_EQ(few.blocks().size(), 40u);
    EXPECT_EQ(many.blocks().size(), 40u);
    EXPECT_EQ(many.taps_per_block(), 128);
    EXPECT_EQ(many.memory_bytes(), few.memory_bytes());
    EXPECT_LT(many.memory_bytes(), 5120u * 100u * sizeof(double) / 20u);
    const BinnedSamples few_floor = fill(320, 0.5), many_floor = fill(5120, 0.5);
    EXPECT_LT(many_floor.memory_bytes(), few.memory_bytes());  // the floor drops bins
    EXPECT_NEAR(static_cast<double>(many_floor.memory_bytes()), static_cast<double>(few_floor.memory_bytes()),
                40.0 * sizeof(uint32_t));
}

TEST(BinnedSamples, TinyValuesAreCountedNotBinned) {
    // A first value 1e-20 of the rest must neither stretch the bins over 20 decades nor push
    // the others out: it becomes "tiny" (> 12 decades below the mean |v|) once the mean is known.
    BinnedSamples s;
    s.add(1e-20);
    for (int k = 0; k < 100; ++k) s.add(1.0 + 0.01 * k);
    s.add(-1e-19);
    EXPECT_EQ(s.tiny(), 2);
    EXPECT_EQ(s.count(), 102);
    // The rest spans ln(1.99) / ln(1.005) ~ 138 bins.
    EXPECT_LT(s.positive_bins().counts.size(), 140u);
    EXPECT_TRUE(s.negative_bins().empty());
    const Pdf p = s.pdf(1.0, -1.0, 3.0, 0.5);  // tiny values sit next to 0: either side of the edge at 0
    EXPECT_EQ(p.counts[1], 1);
    EXPECT_EQ(p.counts[2], 1);
    EXPECT_EQ(p.counts[4] + p.counts[5], 100);  // 1.00 ... 1.99
}

TEST(BinnedSamples, BadOptionsNameTheKey) {
    BinnedSamplesDef def;
    def.relative_bin_width = 0.0;
    EXPECT_THROW(BinnedSamples{def}, InvalidParameter);
    def = {};
    def.max_blocks = 3;
    try {
        BinnedSamples s(def);
        FAIL();
    } catch (const InvalidParameter& e) {
        EXPECT_NE(std::string(e.what()).find("analysis.sample_blocks"), std::string::npos) << e.what();
    }
    BinnedSamples s;
    EXPECT_THROW(s.add(std::nan("")), InvalidParameter);
}

}  // namespace
}  // namespace arches
