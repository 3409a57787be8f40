// Logarithmically binned samples with tap blocks (see arches/binned_samples.h).
#include "arches/binned_samples.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/errors.h"

namespace arches {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTinyFraction = 1e-12;  // below this x the mean |value|: counted, not binned

// Moves the bins below k into `tiny`.
template <typename Count>
void make_tiny_below(DenseBins<Count>& bins, int32_t k, int64_t& tiny) {
    for (size_t i = 0; i < bins.counts.size() && bins.lo + static_cast<int32_t>(i) < k; ++i)
        tiny += static_cast<int64_t>(bins.counts[i]);
    bins.drop_below(k);
}

}  // namespace

void validate(const BinnedSamplesDef& def, const char* prefix) {
    const std::string p(prefix);
    if (!(def.relative_bin_width >= 1e-4 && def.relative_bin_width <= 0.1))
        throw InvalidParameter(p + "sample_bin_width", format_value(def.relative_bin_width),
                               "1e-4 <= h <= 0.1 (relative width of the sample bins)");
    if (def.max_blocks < 0 || def.max_blocks == 1 || def.max_blocks % 2 != 0)
        throw InvalidParameter(p + "sample_blocks", std::to_string(def.max_blocks),
                               "0 (no bootstrap blocks) or an even number >= 2");
    if (!(def.block_floor >= 0.0))
        throw InvalidParameter(p + "sample_block_floor", format_value(def.block_floor),
                               ">= 0 (in units of the pooled mean)");
}

BinnedSamples::BinnedSamples(const BinnedSamplesDef& def, int32_t series_capacity)
    : def_(def), log_r_(std::log1p(def.relative_bin_width)), tap_means_(series_capacity) {
    validate(def_);
    blocks_.reserve(static_cast<size_t>(def_.max_blocks));
}

double BinnedSamples::mean() const { return count_ > 0 ? sum_ / static_cast<double>(count_) : kNaN; }

int32_t BinnedSamples::bin_of(double magnitude) const {
    // |ln| of a finite double is < 745 and h >= 1e-4: the index fits an int32 with room to spare.
    return static_cast<int32_t>(std::floor(std::log(magnitude) / log_r_));
}

int32_t BinnedSamples::tiny_bin() const {
    const double m = magnitude_sum_ / static_cast<double>(count_);
    return m > 0.0 ? bin_of(kTinyFraction * m) : std::numeric_limits<int32_t>::min();
}

double BinnedSamples::centre(int32_t bin) const { return std::exp((static_cast<double>(bin) + 0.5) * log_r_); }

void BinnedSamples::close_tap() {
    if (tap_count_ > 0) tap_means_.push(tap_sum_ / static_cast<double>(tap_count_));
    tap_count_ = 0;
    tap_sum_ = 0.0;
}

void BinnedSamples::drop_low_bins(Block& b) const {
    const double m = mean();
    if (!(m > 0.0) || !(def_.block_floor > 0.0)) return;
    const int32_t floor_bin = std::max(bin_of(def_.block_floor * m), tiny_bin());
    b.bins.drop_below(floor_bin);
    b.floor_bin = std::max(b.floor_bin, floor_bin);
}

void BinnedSamples::begin_tap() {
    if (taps_ > 0) close_tap();
    ++taps_;
    if (def_.max_blocks == 0) return;
    if (!blocks_.empty() && blocks_.back().taps < block_taps_) {
        ++blocks_.back().taps;
        return;
    }
    if (!blocks_.empty()) drop_low_bins(blocks_.back());  // it is complete
    if (blocks_.size() == static_cast<size_t>(def_.max_blocks)) {
        merge_block_pairs(blocks_);
        block_taps_ *= 2;
    }
    blocks_.emplace_back();
    blocks_.back().taps = 1;
}

void BinnedSamples::merge_block_pairs(std::vector<Block>& blocks) const {
    for (size_t k = 0; 2 * k + 1 < blocks.size(); ++k) {
        Block merged = std::move(blocks[2 * k]);
        const Block& b = blocks[2 * k + 1];
        merged.taps += b.taps;
        merged.count += b.count;
        merged.sum += b.sum;
        merged.floor_bin = std::max(merged.floor_bin, b.floor_bin);
        merged.bins.drop_below(merged.floor_bin);
        for (size_t i = 0; i < b.bins.counts.size(); ++i) {
            const int32_t bin = b.bins.lo + static_cast<int32_t>(i);
            if (b.bins.counts[i] > 0 && bin >= merged.floor_bin) merged.bins.add(bin, b.bins.counts[i]);
        }
        drop_low_bins(merged);
        blocks[k] = std::move(merged);
    }
    const size_t odd = blocks.size() % 2;
    if (odd) blocks[blocks.size() / 2] = std::move(blocks.back());
    blocks.resize(blocks.size() / 2 + odd);
}

void BinnedSamples::merge(const BinnedSamples& other) {
    if (other.def_.relative_bin_width != def_.relative_bin_width || other.def_.max_blocks != def_.max_blocks ||
        other.def_.block_floor != def_.block_floor)
        throw InvalidParameter("merged samples' def", "a different bin width, block count or floor",
                               "the same BinnedSamplesDef as the population merged into");
    merged_tau_ = std::max({merged_tau_, tap_mean_summary().tau_int, other.tap_mean_summary().tau_int});
    close_tap();
    taps_ += other.taps_;
    count_ += other.count_;
    zeros_ += other.zeros_;
    tiny_positive_ += other.tiny_positive_;
    tiny_negative_ += other.tiny_negative_;
    sum_ += other.sum_;
    magnitude_sum_ += other.magnitude_sum_;
    auto add_bins = [](DenseBins<uint64_t>& to, const DenseBins<uint64_t>& from) {
        for (size_t i = 0; i < from.counts.size(); ++i)
            if (from.counts[i] > 0) to.add(from.lo + static_cast<int32_t>(i), from.counts[i]);
    };
    add_bins(positive_, other.positive_);
    add_bins(negative_, other.negative_);
    if (count_ > 0) {
        const int32_t tiny = tiny_bin();
        if (!positive_.empty() && positive_.lo < tiny) make_tiny_below(positive_, tiny, tiny_positive_);
        if (!negative_.empty() && negative_.lo < tiny) make_tiny_below(negative_, tiny, tiny_negative_);
    }
    if (def_.max_blocks == 0) return;
    std::vector<Block> theirs = other.blocks_;
    int64_t their_taps = other.block_taps_;
    while (their_taps < block_taps_) {
        merge_block_pairs(theirs);
        their_taps *= 2;
    }
    while (block_taps_ < their_taps) {
        merge_block_pairs(blocks_);
        block_taps_ *= 2;
    }
    if (!blocks_.empty()) drop_low_bins(blocks_.back());
    for (Block& b : theirs) blocks_.push_back(std::move(b));
    while (blocks_.size() > static_cast<size_t>(def_.max_blocks)) {
        merge_block_pairs(blocks_);
        block_taps_ *= 2;
    }
}

void BinnedSamples::add(double value) {
    if (!std::isfinite(value)) throw InvalidParameter("sample value", format_value(value), "a finite number");
    if (taps_ == 0) begin_tap();
    ++count_;
    sum_ += value;
    ++tap_count_;
    tap_sum_ += value;
    if (!blocks_.empty()) {
        ++blocks_.back().count;
        blocks_.back().sum += value;
    }
    if (value == 0.0) {
        ++zeros_;
        return;
    }
    const double magnitude = std::fabs(value);
    magnitude_sum_ += magnitude;
    const int32_t tiny = tiny_bin();
    // The cut rises with the mean: bins that fell below it become tiny (rarely any).
    if (!positive_.empty() && positive_.lo < tiny) make_tiny_below(positive_, tiny, tiny_positive_);
    if (!negative_.empty() && negative_.lo < tiny) make_tiny_below(negative_, tiny, tiny_negative_);
    const int32_t k = bin_of(magnitude);
    if (k < tiny) {
        ++(value > 0.0 ? tiny_positive_ : tiny_negative_);
        return;
    }
    if (value > 0.0) {
        positive_.add(k);
        if (!blocks_.empty()) blocks_.back().bins.add(k);
    } else {
        negative_.add(k);
    }
}

SeriesSummary BinnedSamples::tap_mean_summary() const {
    BoundedSeries series = tap_means_;
    if (tap_count_ > 0) series.push(tap_sum_ / static_cast<double>(tap_count_));
    SeriesSummary s = series.summary();
    s.tau_int = std::max(s.tau_int, merged_tau_);
    return s;
}

Pdf BinnedSamples::pdf(double unit, double lo, double hi, double bin_width) const {
    Pdf p = empty_pdf(lo, hi, bin_width);
    if (unit > 0.0) {
        // Bin k spans [r^k, r^(k+1)) in |v|; a bin that straddles a PDF edge is shared out.
        auto edge = [&](int32_t k) { return std::exp(static_cast<double>(k) * log_r_) / unit; };
        for (size_t i = 0; i < negative_.counts.size(); ++i) {
            const int32_t k = negative_.lo + static_cast<int32_t>(i);
            if (negative_.counts[i] > 0)
                p.add_spread(-edge(k + 1), -edge(k), static_cast<int64_t>(negative_.counts[i]));
        }
        p.add(0.0, zeros_);
        // Tiny values sit next to 0 on their side: at the cut, the largest a tiny value can be.
        const double tiny_cut = kTinyFraction * magnitude_sum_ / static_cast<double>(std::max<int64_t>(count_, 1));
        p.add(tiny_cut / unit, tiny_positive_);
        p.add(-tiny_cut / unit, tiny_negative_);
        for (size_t i = 0; i < positive_.counts.size(); ++i) {
            const int32_t k = positive_.lo + static_cast<int32_t>(i);
            if (positive_.counts[i] > 0) p.add_spread(edge(k), edge(k + 1), static_cast<int64_t>(positive_.counts[i]));
        }
    }
    p.normalise();
    return p;
}

std::size_t BinnedSamples::memory_bytes() const {
    std::size_t bytes = sizeof(*this) + positive_.memory_bytes() + negative_.memory_bytes() +
                        (tap_means_.memory_bytes() - sizeof(tap_means_)) + blocks_.capacity() * sizeof(Block);
    for (const Block& b : blocks_) bytes += b.bins.memory_bytes();
    return bytes;
}

}  // namespace arches
