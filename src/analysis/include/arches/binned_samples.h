// A population of samples (e.g. the normal forces of the slab's contacts at
// every recorded tap) in memory bounded independently of the number of taps
// and of the number of values per tap. It replaces keeping every value.
//
// Values go into logarithmic bins of fixed relative width h on |v|: bin k
// holds r^k <= |v| < r^(k+1), r = 1 + h, and stands for its geometric centre
// r^(k+1/2), which is within a relative sqrt(1+h) - 1 <= h/2 of every value in
// it. Positive and negative values have their own bins (Dev = s_zz - s_xx is
// signed); exact zeros (|F_t| of a sticking contact can be 0) are counted
// apart and stand for 0. The count and the sum of all values are kept exactly
// (summed in the order added, as a pooled mean over the raw values would be),
// so mean() is the exact pooled mean. Bins are dense between the lowest and
// highest one used. To bound them whatever the data, values more than 12
// decades below the running mean of |v| are "tiny": they are counted (per
// sign) but not binned, and sit next to 0 on their side in the PDFs (they enter the exact
// sum as they are). This only affects contacts that barely touch; it keeps a
// population at about (28 + ln(max / mean)) / h bins per sign.
//
// For the tail-fit bootstrap (arches/tail_fit.h) the positive values are also
// binned per block of L consecutive taps, in at most `max_blocks` blocks: when
// a tap starts and all blocks are full, adjacent blocks merge pairwise and L
// doubles (1, 2, 4, ... taps per block). A completed block keeps its exact
// count and sum but drops the bins that lie wholly below
// block_floor x (the pooled mean at that time): the tail fits never look there
// (they start at threshold x mean), and this keeps a block at about
// ln(max / floor) / h bins. floor_bin records what a block dropped, so a
// bootstrap replicate whose tail would reach below it is detected (and not
// used) instead of silently biased.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "arches/bounded_series.h"
#include "arches/force_statistics.h"

namespace arches {

struct BinnedSamplesDef {
    double relative_bin_width = 0.005;  ///< h: relative width of the logarithmic bins [-]
    int32_t max_blocks = 64;            ///< tap blocks kept for the bootstrap (even >= 2; 0: none)
    double block_floor = 0.5;           ///< completed blocks drop bins below this x pooled mean [-]
};
/// Throws InvalidParameter naming `prefix` + the bad field.
void validate(const BinnedSamplesDef& def, const char* prefix = "analysis.");

/// Counts in consecutive bins lo, lo+1, ... (dense between the first and last used).
template <typename Count>
struct DenseBins {
    int32_t lo = 0;
    std::vector<Count> counts;
    bool empty() const { return counts.empty(); }
    int32_t end() const { return lo + static_cast<int32_t>(counts.size()); }
    void add(int32_t k, Count c = 1) {
        if (counts.empty()) {
            lo = k;
            counts.assign(1, 0);
        } else if (k < lo) {
            counts.insert(counts.begin(), static_cast<size_t>(lo - k), 0);
            lo = k;
        } else if (k >= end()) {
            counts.resize(static_cast<size_t>(k - lo + 1), 0);
        }
        counts[static_cast<size_t>(k - lo)] += c;
    }
    /// Removes the bins below k.
    void drop_below(int32_t k) {
        if (counts.empty() || k <= lo) return;
        if (k >= end()) {
            counts.clear();
            counts.shrink_to_fit();
            return;
        }
        counts.erase(counts.begin(), counts.begin() + (k - lo));
        counts.shrink_to_fit();
        lo = k;
    }
    std::size_t memory_bytes() const { return counts.capacity() * sizeof(Count); }
};

class BinnedSamples {
public:
    /// The values of L consecutive taps (positive values binned, see above).
    struct Block {
        int64_t taps = 0;
        int64_t count = 0;   ///< all values, also dropped, zero and negative ones
        double sum = 0.0;    ///< their exact sum
        int32_t floor_bin = std::numeric_limits<int32_t>::min();  ///< bins below were dropped
        DenseBins<uint32_t> bins;
    };

    explicit BinnedSamples(const BinnedSamplesDef& def = {}, int32_t series_capacity = kDefaultSeriesCapacity);

    /// Starts a new tap (values added before the first begin_tap() go to tap 0).
    void begin_tap();
    void add(double value);

    int64_t taps() const { return taps_; }
    int64_t count() const { return count_; }
    double sum() const { return sum_; }
    double mean() const;  ///< exact pooled mean; NaN if empty
    const BinnedSamplesDef& def() const { return def_; }

    /// Bin of a magnitude > 0 and the magnitude a bin stands for.
    int32_t bin_of(double magnitude) const;
    double centre(int32_t bin) const;
    const DenseBins<uint64_t>& positive_bins() const { return positive_; }
    const DenseBins<uint64_t>& negative_bins() const { return negative_; }
    int64_t zeros() const { return zeros_; }
    int64_t tiny() const { return tiny_positive_ + tiny_negative_; }

    const std::vector<Block>& blocks() const { return blocks_; }
    int64_t taps_per_block() const { return block_taps_; }
    /// Summary of the per-tap means (taps with no value left out), as of now.
    /// After merge() its tau_int is the largest of the merged populations' (the
    /// bootstrap's block length must cover the slowest chain).
    SeriesSummary tap_mean_summary() const;

    /// Pools another population of the same def into this one, as if its taps
    /// followed this one's (the replicas of a Gamma point, in replica order):
    /// counts, sums and bins add; bins below the pooled "tiny" cut turn tiny;
    /// the blocks are concatenated after bringing both to the coarser block
    /// length, then merged pairwise until at most max_blocks remain. Throws
    /// InvalidParameter if the defs differ.
    void merge(const BinnedSamples& other);

    /// Histogram of value / unit on [lo, hi) (make_pdf semantics). A log bin
    /// inside one PDF bin counts there; one that straddles a PDF edge is shared
    /// out by the fraction of its width (in ln|v|) on each side, rounded. So a
    /// PDF bin's count can differ from the raw histogram's only by values within
    /// a relative h of its edges, and by much less than their number: the
    /// difference is the scatter of a straddling bin's values about the even share.
    /// A non-positive or NaN unit gives an empty PDF (0 samples).
    Pdf pdf(double unit, double lo, double hi, double bin_width) const;

    std::size_t memory_bytes() const;

private:
    void close_tap();
    void drop_low_bins(Block& b) const;
    /// Merges blocks 2k and 2k+1 (k = 0, 1, ...) of `blocks` into one; an odd last block stays.
    void merge_block_pairs(std::vector<Block>& blocks) const;
    BinnedSamplesDef def_;
    double log_r_;
    int32_t tiny_bin() const;
    int64_t taps_ = 0, count_ = 0, zeros_ = 0, tiny_positive_ = 0, tiny_negative_ = 0;
    double sum_ = 0.0, magnitude_sum_ = 0.0;
    DenseBins<uint64_t> positive_, negative_;
    int64_t tap_count_ = 0;
    double tap_sum_ = 0.0;
    BoundedSeries tap_means_;
    int64_t block_taps_ = 1;
    std::vector<Block> blocks_;
    double merged_tau_ = 0.0;  // largest tap-mean tau_int of the populations merged in [taps]
};

}  // namespace arches
