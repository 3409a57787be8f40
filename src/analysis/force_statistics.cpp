// Histogram densities and depth profiles (see arches/force_statistics.h).
#include "arches/force_statistics.h"

#include <cmath>

#include "arches/errors.h"

namespace arches {

Pdf empty_pdf(double lo, double hi, double bin_width) {
    if (!(bin_width > 0.0) || !(hi > lo))
        throw InvalidParameter("pdf range/bin_width", format_value(lo) + ".." + format_value(hi) + " / " +
                                   format_value(bin_width), "hi > lo and bin_width > 0");
    Pdf pdf;
    pdf.lo = lo;
    pdf.bin_width = bin_width;
    const size_t bins = static_cast<size_t>(std::ceil((hi - lo) / bin_width - 1e-9));
    pdf.counts.assign(bins, 0);
    pdf.density.assign(bins, 0.0);
    return pdf;
}

void Pdf::add(double value, int64_t count) {
    samples += count;
    const double k = std::floor((value - lo) / bin_width);
    if (k >= 0.0 && k < static_cast<double>(counts.size())) counts[static_cast<size_t>(k)] += count;
}

void Pdf::add_spread(double x_lo, double x_hi, int64_t count) {
    const double k_lo = std::floor((x_lo - lo) / bin_width), k_hi = std::floor((x_hi - lo) / bin_width);
    if (k_lo == k_hi) {  // inside one bin (or outside the range): no need to share out
        add(0.5 * (x_lo + x_hi), count);
        return;
    }
    samples += count;
    // Cumulative share below x, uniform in ln|x|, rounded: consecutive differences add up exactly.
    const double span = std::log(x_hi / x_lo);  // same sign: > 0 for x > 0, < 0 for x < 0
    auto below = [&](double x) {
        return std::llround(static_cast<double>(count) * std::log(x / x_lo) / span);
    };
    const double bins = static_cast<double>(counts.size());
    for (double k = std::max(k_lo, 0.0); k <= std::min(k_hi, bins - 1.0); ++k) {
        const double left = std::max(x_lo, lo + k * bin_width), right = std::min(x_hi, lo + (k + 1.0) * bin_width);
        counts[static_cast<size_t>(k)] += (right >= x_hi ? count : below(right)) - (left <= x_lo ? 0 : below(left));
    }
}

void Pdf::normalise() {
    density.assign(counts.size(), 0.0);
    if (samples > 0)
        for (size_t k = 0; k < counts.size(); ++k)
            density[k] = static_cast<double>(counts[k]) / (static_cast<double>(samples) * bin_width);
}

Pdf make_pdf(const std::vector<double>& values, double lo, double hi, double bin_width) {
    Pdf pdf = empty_pdf(lo, hi, bin_width);
    for (double v : values) pdf.add(v);
    pdf.normalise();
    return pdf;
}

DepthProfile::DepthProfile(double bin_width, int32_t series_capacity)
    : bin_width_(bin_width), series_capacity_(series_capacity) {
    if (!(bin_width > 0.0)) throw InvalidParameter("depth_bin", format_value(bin_width), "> 0 [d]");
    validate_series_capacity(series_capacity);
}

void DepthProfile::begin_tap() {
    ++taps_;
    for (auto& b : bins_) b.begin_tap();
}

void DepthProfile::add(double depth, double value) {
    const size_t bin = depth <= 0.0 ? 0 : static_cast<size_t>(std::floor(depth / bin_width_));
    if (taps_ == 0) begin_tap();
    while (bins_.size() <= bin) {
        // A new bin had no value at the earlier taps: a zero entry for each.
        bins_.emplace_back(series_capacity_);
        for (int64_t t = 0; t < taps_; ++t) bins_.back().begin_tap();
    }
    bins_[bin].add(value, 1.0);
}

SeriesSummary DepthProfile::bin_summary(size_t bin) const { return bins_[bin].summary(); }

int64_t DepthProfile::bin_count(size_t bin) const { return static_cast<int64_t>(bins_[bin].denominator_sum()); }

std::size_t DepthProfile::memory_bytes() const {
    std::size_t bytes = sizeof(*this) + (bins_.capacity() - bins_.size()) * sizeof(BoundedRatioSeries);
    for (const auto& b : bins_) bytes += b.memory_bytes();
    return bytes;
}

}  // namespace arches
