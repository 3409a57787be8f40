// Tap series in bounded memory: one value (or one numerator/denominator pair)
// per recorded tap, kept in at most `capacity` entries however many taps are
// added. Until the capacity is reached an entry is one tap and summary() is
// bit-identical to summarize_series / summarize_ratio of the full series
// (arches/tap_series.h). When a tap arrives and all entries are full, adjacent
// entries merge pairwise (values, numerators and denominators are summed) and
// the taps per entry double: the entries are then block sums of L = 2^k
// consecutive taps (the last block may be partial). Storage is reserved up
// front, so the memory held never changes.
//
// Statistics once merged (L > 1), with n taps, M complete blocks of L taps:
//  - mean: running sum of the per-tap values / n, summed in tap order: the same
//    arithmetic as the unmerged mean, so it is exact (bit-identical) at any n.
//  - sem: the blocking method. The block means b_k (for ratios the linearised
//    y, Y_k = NUM_k - R DEN_k over L) are a series whose correlation time is
//    tau_int / L; its Sokal-window summary gives sem_b, and the sem of the
//    n-tap mean is sem_b sqrt(M L / n) (the partial block is left out of the
//    variance estimate, whose precision it would barely change, and counted in
//    n). This is unbiased when L >~ tau_int and needs no per-tap data.
//  - std: the per-tap sample standard deviation from running moments about the
//    first tap's value (exact but for rounding).
//  - tau_int = n sem^2 / (2 std^2) [taps], the time that reproduces the
//    unmerged formula sem = sqrt(2 tau_int var / n); window = W_b L [taps].
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "arches/tap_series.h"

namespace arches {

/// Default entries kept per series: the paper's 500 taps per point stay unmerged.
constexpr int32_t kDefaultSeriesCapacity = 1024;

/// Throws InvalidParameter naming analysis.series_capacity unless it is even and >= 2.
void validate_series_capacity(int32_t capacity);

/// One value per tap (summarize_series semantics).
class BoundedSeries {
public:
    /// capacity: even, >= 2 (throws InvalidParameter naming analysis.series_capacity).
    explicit BoundedSeries(int32_t capacity = kDefaultSeriesCapacity);
    void push(double value);
    int64_t taps() const { return taps_; }
    int64_t taps_per_entry() const { return entry_taps_; }
    SeriesSummary summary() const;
    /// The series as kept: one value per tap up to the capacity, beyond it the
    /// means of blocks of taps_per_entry() taps (the last block may be partial).
    /// What convergence diagnostics (R-hat) read.
    std::vector<double> entry_means() const;
    std::size_t memory_bytes() const;

private:
    int32_t capacity_;
    int64_t taps_ = 0, entry_taps_ = 1, last_fill_ = 0;
    double sum_ = 0.0;
    double shift_ = 0.0, shifted_sum_ = 0.0, shifted_squares_ = 0.0;  // moments about the first value
    double min_ = std::numeric_limits<double>::quiet_NaN(), max_ = min_;  // exact per-tap extremes
    std::vector<double> entries_;
};

/// One numerator/denominator pair per tap (summarize_ratio semantics). The
/// current tap is open: begin_tap() starts it, add() accumulates into it.
class BoundedRatioSeries {
public:
    explicit BoundedRatioSeries(int32_t capacity = kDefaultSeriesCapacity);
    /// Closes the previous tap and opens a new one at (0, 0).
    void begin_tap();
    /// Adds to the open tap (opens one if none is).
    void add(double numerator, double denominator = 1.0);
    int64_t taps() const { return taps_ + (open_ ? 1 : 0); }
    double denominator_sum() const { return den_sum_ + open_den_; }
    SeriesSummary summary() const;
    std::size_t memory_bytes() const;

private:
    void commit(double num, double den);
    int32_t capacity_;
    int64_t taps_ = 0, entry_taps_ = 1, last_fill_ = 0;
    bool open_ = false;
    double min_ = std::numeric_limits<double>::quiet_NaN(), max_ = min_;  // exact per-tap ratio extremes
    double open_num_ = 0.0, open_den_ = 0.0;
    double num_sum_ = 0.0, den_sum_ = 0.0;
    // Moments about the first tap (a0, b0) of a = num - a0, b = den - b0.
    double shift_num_ = 0.0, shift_den_ = 0.0, sa_ = 0.0, sb_ = 0.0, saa_ = 0.0, sab_ = 0.0, sbb_ = 0.0;
    std::vector<double> num_, den_;
};

}  // namespace arches
