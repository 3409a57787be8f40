// Building blocks of the force and stress statistics: probability densities
// from pooled samples, and per-tap profiles of a mean against depth (kept in
// bounded memory, arches/bounded_series.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "arches/bounded_series.h"
#include "arches/tap_series.h"

namespace arches {

/// A probability density estimated by a histogram. density = count / (n * width),
/// with n the number of *all* samples (also those outside [lo, hi)), so the
/// density integrates to the fraction of samples in range.
struct Pdf {
    double lo = 0.0;          ///< left edge of the first bin
    double bin_width = 1.0;
    int64_t samples = 0;      ///< all samples
    std::vector<int64_t> counts;
    std::vector<double> density;
    double centre(size_t k) const { return lo + (static_cast<double>(k) + 0.5) * bin_width; }
    /// Counts `count` samples of `value` (in range or not); density is filled by normalise().
    void add(double value, int64_t count = 1);
    /// Counts `count` samples spread uniformly in ln|x| over [x_lo, x_hi] (same sign, x_lo < x_hi):
    /// each bin gets its share, rounded so that the shares add up to the total in range.
    void add_spread(double x_lo, double x_hi, int64_t count);
    void normalise();
};

/// A histogram with no samples on [lo, hi) in bins of `bin_width` (> 0, hi > lo).
Pdf empty_pdf(double lo, double hi, double bin_width);

/// Histogram of `values` on [lo, hi) in bins of `bin_width` (> 0, hi > lo).
Pdf make_pdf(const std::vector<double>& values, double lo, double hi, double bin_width);

/// Mean of a quantity in bins of depth, pooled over taps with the
/// correlation-corrected sem of each bin (a ratio per bin: sum / count), each
/// bin a BoundedRatioSeries of `series_capacity` entries.
class DepthProfile {
public:
    explicit DepthProfile(double bin_width = 1.0, int32_t series_capacity = kDefaultSeriesCapacity);
    /// Starts a new tap (every bin gets a zero entry for it).
    void begin_tap();
    /// Adds one value at `depth` [d] (negative depths go to the first bin).
    void add(double depth, double value);
    double bin_width() const { return bin_width_; }
    size_t bins() const { return bins_.size(); }
    SeriesSummary bin_summary(size_t bin) const;
    int64_t bin_count(size_t bin) const;
    std::size_t memory_bytes() const;

private:
    double bin_width_;
    int32_t series_capacity_;
    int64_t taps_ = 0;
    std::vector<BoundedRatioSeries> bins_;  // sum of values / count per tap
};

}  // namespace arches
