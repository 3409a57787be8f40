// Tap series with pairwise block merging (see arches/bounded_series.h).
#include "arches/bounded_series.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arches/errors.h"

namespace arches {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sums adjacent pairs in place: entries [2k, 2k+1] -> k.
void merge_pairs(std::vector<double>& v) {
    for (size_t k = 0; 2 * k + 1 < v.size(); ++k) v[k] = v[2 * k] + v[2 * k + 1];
    v.resize(v.size() / 2);  // keeps the reserved storage
}

// Number of complete blocks: all entries but a partial last one.
size_t complete_blocks(size_t entries, int64_t last_fill, int64_t entry_taps) {
    return last_fill == entry_taps ? entries : entries - 1;
}

// Summary from block sums of L taps (block_values[k] / L are the block means),
// given the exact mean, the per-tap variance and n; see the header.
SeriesSummary from_blocks(const std::vector<double>& block_means, int64_t entry_taps, int64_t taps, double var) {
    SeriesSummary s;
    s.taps = taps;
    const double n = static_cast<double>(taps);
    const SeriesSummary b = summarize_series(block_means);
    const double covered = static_cast<double>(block_means.size()) * static_cast<double>(entry_taps);
    s.sem = b.sem * std::sqrt(covered / n);  // NaN when fewer than 2 complete blocks
    s.std = std::sqrt(std::max(var, 0.0));
    s.tau_int = var > 0.0 ? n * s.sem * s.sem / (2.0 * var) : 0.5;
    s.window = static_cast<int32_t>(std::min<int64_t>(static_cast<int64_t>(b.window) * entry_taps,
                                                      std::numeric_limits<int32_t>::max()));
    return s;
}

int32_t checked_capacity(int32_t capacity) {
    validate_series_capacity(capacity);
    return capacity;
}

}  // namespace

void validate_series_capacity(int32_t capacity) {
    if (capacity < 2 || capacity % 2 != 0)
        throw InvalidParameter("analysis.series_capacity", std::to_string(capacity), "an even number >= 2 [entries]");
}

BoundedSeries::BoundedSeries(int32_t capacity) : capacity_(checked_capacity(capacity)) {
    entries_.reserve(static_cast<size_t>(capacity_));
}

void BoundedSeries::push(double value) {
    if (taps_ == 0) shift_ = value;
    if (!(value >= min_)) min_ = value;  // also replaces the initial NaN
    if (!(value <= max_)) max_ = value;
    ++taps_;
    sum_ += value;
    const double a = value - shift_;
    shifted_sum_ += a;
    shifted_squares_ += a * a;
    if (!entries_.empty() && last_fill_ < entry_taps_) {
        entries_.back() += value;
        ++last_fill_;
        return;
    }
    if (entries_.size() == static_cast<size_t>(capacity_)) {
        merge_pairs(entries_);
        entry_taps_ *= 2;
    }
    entries_.push_back(value);
    last_fill_ = 1;
}

SeriesSummary BoundedSeries::summary() const {
    if (entry_taps_ == 1) return summarize_series(entries_);  // one entry per tap: the exact series
    const double n = static_cast<double>(taps_);
    const double var = (shifted_squares_ - shifted_sum_ * shifted_sum_ / n) / (n - 1.0);
    std::vector<double> means(complete_blocks(entries_.size(), last_fill_, entry_taps_));
    for (size_t k = 0; k < means.size(); ++k) means[k] = entries_[k] / static_cast<double>(entry_taps_);
    SeriesSummary s = from_blocks(means, entry_taps_, taps_, var);
    s.mean = sum_ / n;
    s.min = min_;
    s.max = max_;
    return s;
}

std::vector<double> BoundedSeries::entry_means() const {
    std::vector<double> v(entries_.size());
    for (size_t k = 0; k < v.size(); ++k) {
        const int64_t taps = k + 1 == entries_.size() ? last_fill_ : entry_taps_;
        v[k] = entries_[k] / static_cast<double>(std::max<int64_t>(taps, 1));
    }
    return v;
}

std::size_t BoundedSeries::memory_bytes() const { return sizeof(*this) + entries_.capacity() * sizeof(double); }

BoundedRatioSeries::BoundedRatioSeries(int32_t capacity) : capacity_(checked_capacity(capacity)) {
    num_.reserve(static_cast<size_t>(capacity_));
    den_.reserve(static_cast<size_t>(capacity_));
}

void BoundedRatioSeries::begin_tap() {
    if (open_) commit(open_num_, open_den_);
    open_ = true;
    open_num_ = open_den_ = 0.0;
}

void BoundedRatioSeries::add(double numerator, double denominator) {
    if (!open_) begin_tap();
    open_num_ += numerator;
    open_den_ += denominator;
}

void BoundedRatioSeries::commit(double num, double den) {
    if (den != 0.0) {
        const double r = num / den;
        if (!(r >= min_)) min_ = r;
        if (!(r <= max_)) max_ = r;
    }
    if (taps_ == 0) {
        shift_num_ = num;
        shift_den_ = den;
    }
    ++taps_;
    num_sum_ += num;
    den_sum_ += den;
    const double a = num - shift_num_, b = den - shift_den_;
    sa_ += a;
    sb_ += b;
    saa_ += a * a;
    sab_ += a * b;
    sbb_ += b * b;
    if (!num_.empty() && last_fill_ < entry_taps_) {
        num_.back() += num;
        den_.back() += den;
        ++last_fill_;
        return;
    }
    if (num_.size() == static_cast<size_t>(capacity_)) {
        merge_pairs(num_);
        merge_pairs(den_);
        entry_taps_ *= 2;
    }
    num_.push_back(num);
    den_.push_back(den);
    last_fill_ = 1;
}

SeriesSummary BoundedRatioSeries::summary() const {
    if (open_) {  // summarise as if the open tap were closed
        BoundedRatioSeries closed = *this;
        closed.commit(open_num_, open_den_);
        closed.open_ = false;
        closed.open_num_ = closed.open_den_ = 0.0;
        return closed.summary();
    }
    if (entry_taps_ == 1) return summarize_ratio(num_, den_);  // one entry per tap: the exact series
    SeriesSummary s;
    s.taps = taps_;
    if (!(den_sum_ > 0.0)) {
        s.mean = s.sem = s.std = kNaN;
        return s;
    }
    const double n = static_cast<double>(taps_);
    const double ratio = num_sum_ / den_sum_;
    // Per-tap variance of y = num - R den = a - R b + const.
    const double var_y = (saa_ - sa_ * sa_ / n - 2.0 * ratio * (sab_ - sa_ * sb_ / n) +
                          ratio * ratio * (sbb_ - sb_ * sb_ / n)) / (n - 1.0);
    std::vector<double> means(complete_blocks(num_.size(), last_fill_, entry_taps_));
    for (size_t k = 0; k < means.size(); ++k)
        means[k] = (num_[k] - ratio * den_[k]) / static_cast<double>(entry_taps_);
    s = from_blocks(means, entry_taps_, taps_, var_y);
    const double mean_den = den_sum_ / n;
    s.min = min_;
    s.max = max_;
    s.mean = ratio;
    s.sem /= mean_den;
    s.std /= mean_den;
    return s;
}

std::size_t BoundedRatioSeries::memory_bytes() const {
    return sizeof(*this) + (num_.capacity() + den_.capacity()) * sizeof(double);
}

}  // namespace arches
