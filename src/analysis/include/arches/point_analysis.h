// Every measurement of the paper for one tap intensity Gamma ("point"),
// accumulated over its recorded taps.
//
// Usage (online, from the tapping protocol's observer, or offline from saved
// configurations):
//   arches::PointAnalysis point(gamma);
//   for (each recorded tap t) point.add(configuration_t, t);
//   nlohmann::json j = point.result();   // analysis_report.h: the tables; analysis_files.h writes them
//
// Per tap: supports from the chronology, MSCs and arches, per-grain stress,
// the free surface and depth, packing fraction (arches/packing_fraction.h),
// fabric. Then per point: tap-series means with correlation-corrected sems,
// pooled PDFs, tail fits.
//
// Memory is bounded whatever the number of taps: the per-tap series keep at
// most `series_capacity` entries (arches/bounded_series.h; exact per tap up to
// that many taps, block sums beyond), and the force and stress samples are
// kept as logarithmic histograms of relative bin width `sample_bin_width`,
// with `sample_blocks` tap blocks per force population for the bootstrap
// (arches/binned_samples.h), not as raw values. memory_bytes() says how much
// is held. "The slab" is the horizontal band of depths
// [slab_depth - slab_width/2, slab_depth + slab_width/2] below the free surface
// (paper: 10 d wide at 35 d). A contact is in it if its contact point is; a
// grain if its centre is. Units: forces mg, stresses mg/d, lengths d.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "arches/arch_finder.h"
#include "arches/binned_samples.h"
#include "arches/bond_order.h"
#include "arches/bounded_series.h"
#include "arches/configuration.h"
#include "arches/convergence.h"
#include "arches/force_statistics.h"
#include "arches/packing_fraction.h"
#include "arches/supports.h"
#include "arches/tail_fit.h"
#include "arches/tap_series.h"
#include "nlohmann/json.hpp"

namespace arches {

struct PointAnalysisDef {
    double slab_depth = 35.0;           ///< depth of the slab centre below the free surface [d]
    double slab_width = 10.0;           ///< full width of the slab [d]
    double depth_bin = 1.0;             ///< bin of the <F_n>(depth) profile [d]
    double surface_column_width = 1.0;  ///< see arches/pile_depth.h [d]
    double force_pdf_bin = 0.1;         ///< PDF bin in units of the population's mean force [-]
    double force_pdf_max = 8.0;         ///< PDF range [0, max) in units of the mean [-]
    double stress_pdf_bin = 0.1;        ///< PDF bin in units of the slab's mean Tr(sigma) [-]
    double trace_pdf_max = 5.0;         ///< Tr PDF range [0, max) in units of <Tr> [-]
    double deviator_pdf_min = -3.0;     ///< Dev PDF range [min, max) in units of <Tr> [-]
    double deviator_pdf_max = 3.0;
    /// Tap kept for the Fig. 1 snapshot: the tap index passed to add(); -1: the last added.
    int64_t snapshot_tap = -1;
    /// Recorded taps of every chain left out before the analysis starts [taps]:
    /// a further discard, decided after the run from its convergence diagnostics
    /// (docs/reproduction.md). add() counts and drops the first skip_taps configurations.
    int64_t skip_taps = 0;
    /// Relative width h of the log bins of the force/stress samples: a value moves by <= h/2 [-].
    double sample_bin_width = 0.005;
    /// Tap blocks kept per force population for the tail-fit bootstrap (even >= 2, or 0: no interval).
    int32_t sample_blocks = 64;
    /// Entries kept per tap series (even >= 2): up to this many taps every series is kept per tap.
    int32_t series_capacity = kDefaultSeriesCapacity;
    PackingFractionDef packing;
    SupportDef supports;   ///< its margin is set per configuration from support_margin_overlaps
    /// Near-tie margin of the supports in units of the configuration's mean
    /// grain-grain overlap (SupportDef::margin): epsilon = this x <xi>. 0 is the
    /// literal rule; the in-arch fraction without the margin is reported beside
    /// the one with it, and so is the fraction of grains whose supports differ [-].
    double support_margin_overlaps = 1.0;
    BondOrderDef bond_order;  ///< psi6 of the grains in the phi slab
    TailFitDef tail;
    /// When a pooled point counts as steady: the bounds come from the scenario's
    /// /convergence, the rule from the --convergence option (arches/convergence.h).
    ConvergenceDef convergence;
};
/// Throws InvalidParameter naming the first bad field.
void validate(const PointAnalysisDef& def);

/// The Fig. 1 picture of one tap.
struct Snapshot {
    int64_t tap = -1;
    struct Grain { double x, z, trace; int32_t arch; double psi6; };  ///< [d], [d], [mg/d], arch id or -1, |psi6|
    struct Segment { int32_t arch, i, j; double xi, zi, xj, zj; };  ///< one MSC [d]
    std::vector<Grain> grains;
    std::vector<Segment> segments;
    double box_width = 0.0, box_z = 0.0, surface = 0.0;  ///< [d]
};

struct PointResult;
/// The per-tap quantities a point summarises, by name (the keys of analysis.json).
const std::vector<std::pair<const char*, SeriesSummary PointResult::*>>& point_scalar_fields();

/// Everything a point reports (plain values; to_json / CSV writers read it).
/// Summaries pool the point's replicas (SeriesSummary::replicas); per_replica
/// holds each replica's own summaries of the same quantities.
struct PointResult {
    double gamma = 0.0;
    int64_t taps = 0;          ///< recorded taps analysed, summed over replicas
    int32_t grains = 0;
    int32_t replicas = 1;      ///< M replicas pooled
    PointAnalysisDef def;      ///< the analysis parameters (analysis.json "parameters")
    ConvergenceReport convergence;
    struct Replica {
        int32_t index = 0;     ///< replica number r
        int64_t taps = 0;
        int64_t first_tap = 0; ///< tap number of the first recorded tap analysed
        std::map<std::string, SeriesSummary> scalars;  ///< point_scalar_fields() and the measures
        /// The per-tap series as kept (BoundedSeries::entry_means), of the tap-series table.
        int64_t taps_per_entry = 1;
        std::map<std::string, std::vector<double>> series;
    };
    std::vector<Replica> per_replica;
    SeriesSummary phi, in_arch_fraction, in_arch_fraction_history_free, rattler_fraction, history_free_difference_fraction,
        ambiguous_fraction, msc_fraction, coordination, column_height, arches_per_tap;
    /// n(s): arches of size s / all units (grains in no arch count as s = 1), pooled over taps.
    std::map<int32_t, double> arch_size_distribution;
    /// fraction of grains in units of size s (s = 1: grains in no arch).
    std::map<int32_t, double> grain_fraction_by_size;
    std::map<int32_t, int64_t> arch_count_by_size;   ///< pooled number of units of size s
    std::map<int32_t, double> mean_span_by_size;     ///< mean horizontal span of arches of size s [d]
    int32_t largest_arch = 0;
    struct DepthRow { double depth; SeriesSummary fn; int64_t contacts; };
    std::vector<DepthRow> fn_vs_depth;                ///< Fig. 3a [d], [mg]
    // Slab means (Figs. 4 and 6), pooled ratios over taps.
    SeriesSummary all_fn, msc_fn, non_msc_fn, msc_ft, non_msc_ft;      ///< [mg]; F_t as |F_t|
    SeriesSummary in_arch_trace, out_arch_trace, in_arch_dev, out_arch_dev, all_trace;  ///< [mg/d]
    SeriesSummary sxz_over_trace;                     ///< sum sigma_xz / sum Tr over slab grains [-]
    SeriesSummary fabric_deviator_fraction;           ///< arches/fabric.h, all grain-grain contacts [-]
    SeriesSummary fabric_vertical_excess;             ///< (F_zz - F_xx) / Tr F, same contacts [-]
    /// Further per-tap quantities by name (docs/outputs.md): psi6, crystalline_fraction,
    /// fabric_{deviator_fraction,vertical_excess}_walls, fabric_noise_floor(_walls),
    /// sxz_over_trace_pile, the wall loads, in_arch_fraction_no_margin,
    /// near_tied_fraction, support_margin.
    std::map<std::string, SeriesSummary> measures;
    /// PDFs on normalised axes (value / population mean), keyed by population name.
    std::map<std::string, Pdf> force_pdfs, stress_pdfs;
    std::map<std::string, double> pdf_units;          ///< the mean each PDF axis is normalised by
    std::map<std::string, TailFit> tail_fits;         ///< keyed like force_pdfs
    Snapshot snapshot;
};

nlohmann::json to_json(const PointResult& r);

class PointAnalysis {
public:
    explicit PointAnalysis(double gamma, const PointAnalysisDef& def = {});

    /// Adds one recorded static configuration. tap_index labels it (default: the count so far).
    void add(const Configuration& config, int64_t tap_index = -1);
    int64_t taps() const { return phi_.taps(); }
    int64_t skipped() const { return skipped_; }
    double gamma() const { return gamma_; }
    const PointAnalysisDef& def() const { return def_; }

    /// All per-point statistics of this chain alone (runs the tail fits and
    /// bootstraps: not free); the same as pool({this}).
    PointResult summarize() const;
    /// The replicas of one point pooled, in the order given (replica r at index r
    /// if all are present): scalar summaries from the spread of the replica means
    /// (arches/replica_statistics.h), n(s) and the PDFs and tail fits from the
    /// pooled samples, <F_n>(depth) per bin over replicas, the Fig. 1 snapshot of
    /// the first, and the convergence report with the first one's def.
    /// Throws InvalidParameter if `replicas` is empty or the Gammas differ.
    static PointResult pool(const std::vector<const PointAnalysis*>& replicas);
    nlohmann::json result() const { return to_json(summarize()); }
    /// Bytes held by this object and its heap storage (bounded: does not grow with the taps
    /// once every series and histogram has reached its capacity or range).
    std::size_t memory_bytes() const;

private:
    /// The per-tap summaries, n(s) and the depth profile of this chain (no PDFs, fits or snapshot).
    PointResult scalars() const;
    double gamma_;
    PointAnalysisDef def_;
    int32_t grains_ = 0;
    // One entry per tap (block sums beyond series_capacity taps).
    BoundedSeries phi_, in_arch_, in_arch_free_, rattlers_, history_free_, ambiguous_, msc_fraction_, coordination_,
        column_height_, arch_count_, fabric_, fabric_excess_;
    // Ratio series: numerator and denominator per tap.
    BoundedRatioSeries all_fn_, msc_fn_, non_msc_fn_, msc_ft_, non_msc_ft_;
    BoundedRatioSeries in_trace_, out_trace_, in_dev_, out_dev_, all_trace_, sxz_over_trace_;
    /// The per-tap quantities without a member of their own (PointResult::measures).
    std::map<std::string, BoundedSeries> measures_;
    void measure(const char* name, double value);
    void measure_species(const std::vector<uint8_t>& large, const std::vector<GrainBondOrder>& order,
                         const std::vector<int32_t>& in_phi_slab, const ArchStructure& arches);
    int64_t first_tap_ = -1;
    int64_t skipped_ = 0;  // configurations dropped by def_.skip_taps
    std::map<int32_t, int64_t> units_by_size_;
    std::map<int32_t, double> span_sum_by_size_;
    DepthProfile fn_depth_;
    // Samples for PDFs and tail fits (the forces with bootstrap blocks).
    BinnedSamples s_all_fn_, s_msc_fn_, s_non_msc_fn_, s_msc_ft_, s_non_msc_ft_;
    BinnedSamples s_in_trace_, s_out_trace_, s_in_dev_, s_out_dev_;
    /// F_n of slab contacts by the species of their grains (polydisperse piles only):
    /// [0] small-small, [1] small-large, [2] large-large.
    BinnedSamples s_fn_species_[3];
    Snapshot snapshot_;
};

}  // namespace arches
