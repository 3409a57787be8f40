// Per-Gamma accumulation of every measurement of the paper (see arches/point_analysis.h).
#include "arches/point_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "arches/analysis_report.h"
#include "arches/arch_finder.h"
#include "arches/errors.h"
#include "arches/fabric.h"
#include "arches/pile_depth.h"
#include "arches/wall_loads.h"
#include "arches/replica_statistics.h"
#include "arches/split_rhat.h"
#include "arches/stress.h"

namespace arches {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void positive(double v, const char* name) { require_positive(std::string("analysis.") + name, v); }

// The samples of a force population (with bootstrap blocks) or of a stress one (PDF only).
BinnedSamplesDef force_samples(const PointAnalysisDef& def) {
    BinnedSamplesDef b;
    b.relative_bin_width = def.sample_bin_width;
    b.max_blocks = def.sample_blocks;
    b.block_floor = 0.5 * def.tail.threshold;  // a bootstrap mean must fall to half the pooled one to reach it
    return b;
}
BinnedSamplesDef stress_samples(const PointAnalysisDef& def) {
    BinnedSamplesDef b = force_samples(def);
    b.max_blocks = 0;
    b.block_floor = 0.0;
    return b;
}

const PointAnalysisDef& validated(const PointAnalysisDef& def) {
    validate(def);
    return def;
}

}  // namespace

void validate(const PointAnalysisDef& def) {
    if (!(def.slab_depth >= 0.0)) throw InvalidParameter("analysis.slab_depth", format_value(def.slab_depth), ">= 0 [d]");
    positive(def.slab_width, "slab_width");
    positive(def.depth_bin, "depth_bin");
    positive(def.surface_column_width, "surface_column_width");
    positive(def.force_pdf_bin, "force_pdf_bin");
    positive(def.force_pdf_max, "force_pdf_max");
    positive(def.stress_pdf_bin, "stress_pdf_bin");
    positive(def.trace_pdf_max, "trace_pdf_max");
    if (!(def.deviator_pdf_max > def.deviator_pdf_min))
        throw InvalidParameter("analysis.deviator_pdf_max", format_value(def.deviator_pdf_max),
                               "> deviator_pdf_min = " + format_value(def.deviator_pdf_min));
    validate(force_samples(def));
    validate_series_capacity(def.series_capacity);
    if (def.skip_taps < 0)
        throw InvalidParameter("analysis.skip_taps", std::to_string(def.skip_taps), "an integer >= 0");
    if (!(def.support_margin_overlaps >= 0.0 && std::isfinite(def.support_margin_overlaps)))
        throw InvalidParameter("analysis.support_margin_overlaps", format_value(def.support_margin_overlaps),
                               "a finite number >= 0 (the near-tie margin in mean overlaps)");
    validate(def.bond_order);
    validate(def.convergence);
}

PointAnalysis::PointAnalysis(double gamma, const PointAnalysisDef& def)
    : gamma_(gamma), def_(validated(def)),
      phi_(def.series_capacity), in_arch_(def.series_capacity), in_arch_free_(def.series_capacity),
      rattlers_(def.series_capacity), history_free_(def.series_capacity), ambiguous_(def.series_capacity),
      msc_fraction_(def.series_capacity), coordination_(def.series_capacity), column_height_(def.series_capacity),
      arch_count_(def.series_capacity), fabric_(def.series_capacity), fabric_excess_(def.series_capacity),
      all_fn_(def.series_capacity), msc_fn_(def.series_capacity), non_msc_fn_(def.series_capacity),
      msc_ft_(def.series_capacity), non_msc_ft_(def.series_capacity), in_trace_(def.series_capacity),
      out_trace_(def.series_capacity), in_dev_(def.series_capacity), out_dev_(def.series_capacity),
      all_trace_(def.series_capacity), sxz_over_trace_(def.series_capacity),
      fn_depth_(def.depth_bin, def.series_capacity),
      s_all_fn_(force_samples(def), def.series_capacity), s_msc_fn_(force_samples(def), def.series_capacity),
      s_non_msc_fn_(force_samples(def), def.series_capacity), s_msc_ft_(force_samples(def), def.series_capacity),
      s_non_msc_ft_(force_samples(def), def.series_capacity), s_in_trace_(stress_samples(def), def.series_capacity),
      s_out_trace_(stress_samples(def), def.series_capacity), s_in_dev_(stress_samples(def), def.series_capacity),
      s_out_dev_(stress_samples(def), def.series_capacity),
      s_fn_species_{BinnedSamples(force_samples(def), def.series_capacity),
                    BinnedSamples(force_samples(def), def.series_capacity),
                    BinnedSamples(force_samples(def), def.series_capacity)} {}

void PointAnalysis::add(const Configuration& config, int64_t tap_index) {
    if (skipped_ < def_.skip_taps) {
        ++skipped_;
        return;
    }
    if (tap_index < 0) tap_index = taps();
    const int32_t n = static_cast<int32_t>(config.grains.size());
    if (taps() > 0 && n != grains_)
        throw InvalidParameter("configuration of tap " + std::to_string(tap_index) + ": grains", std::to_string(n),
                               std::to_string(grains_) + " (the same pile at every tap of a point)");
    grains_ = n;
    const double inv_n = n > 0 ? 1.0 / n : kNaN;

    if (first_tap_ < 0) first_tap_ = tap_index;

    // Structure. The supports with the near-tie margin (a multiple of the mean
    // grain-grain overlap) and without it, the literal rule, for comparison.
    double overlap_sum = 0.0;
    int32_t grain_contacts = 0;
    for (const ContactState& c : config.contacts)
        if (!is_wall(c.j)) {
            overlap_sum += c.overlap;
            ++grain_contacts;
        }
    SupportDef literal = def_.supports, with_margin = def_.supports;
    literal.margin = 0.0;
    with_margin.margin = grain_contacts > 0 ? def_.support_margin_overlaps * overlap_sum / grain_contacts : 0.0;
    const Supports supports_literal = find_supports(config, literal);
    const Supports supports = with_margin.margin > 0.0 ? find_supports(config, with_margin) : supports_literal;
    const ArchStructure arches = find_arches(config, supports);
    int32_t near_tied = 0;
    for (size_t g = 0; g < supports.grains.size(); ++g) {
        const GrainSupport &a = supports.grains[g], &b = supports_literal.grains[g];
        near_tied += a.stable != b.stable || a.contact[0] != b.contact[0] || a.contact[1] != b.contact[1];
    }
    measure("support_margin", with_margin.margin);
    measure("near_tied_fraction", near_tied * inv_n);
    measure("in_arch_fraction_no_margin",
            with_margin.margin > 0.0 ? find_arches(config, supports_literal).grains_in_arches * inv_n
                                     : arches.grains_in_arches * inv_n);
    in_arch_.push(arches.grains_in_arches * inv_n);
    in_arch_free_.push(find_arches(config, supports, SupportRule::HistoryFree).grains_in_arches * inv_n);
    rattlers_.push(supports.rattlers * inv_n);
    const int32_t stable = n - supports.rattlers;
    history_free_.push(stable > 0 ? static_cast<double>(supports.differs_from_history_free) / stable : 0.0);
    ambiguous_.push(stable > 0 ? static_cast<double>(supports.ambiguous) / stable : 0.0);
    msc_fraction_.push(grain_contacts > 0 ? static_cast<double>(arches.msc_count) / grain_contacts : 0.0);
    coordination_.push(2.0 * grain_contacts * inv_n);
    arch_count_.push(static_cast<double>(arches.arches.size()));
    int32_t large_arches = 0;
    for (const Arch& a : arches.arches) large_arches += a.size() >= 3;
    measure("arches_3plus_per_grain", large_arches * inv_n);
    units_by_size_[1] += n - arches.grains_in_arches;
    for (const Arch& a : arches.arches) {
        units_by_size_[a.size()] += 1;
        span_sum_by_size_[a.size()] += a.span;
    }

    // Geometry: packing fraction, crystallization order in the phi slab, surface and depth.
    const PackingFraction packing = measure_packing_fraction(config, def_.packing);
    phi_.push(packing.phi);
    const std::vector<GrainBondOrder> order = grain_bond_order(config, def_.bond_order);
    std::vector<int32_t> in_phi_slab;
    for (int32_t g = 0; g < n; ++g) {
        const double z = config.grains[static_cast<size_t>(g)].z;
        if (z >= packing.slab_bottom && z <= packing.slab_top) in_phi_slab.push_back(g);
    }
    const BondOrderSummary psi6 = summarize_bond_order(order, in_phi_slab, def_.bond_order);
    measure("psi6", psi6.mean_modulus);
    measure("crystalline_fraction", psi6.crystalline_fraction);
    const std::vector<uint8_t> large = large_species(config);  // empty if monodisperse
    if (!large.empty()) measure_species(large, order, in_phi_slab, arches);
    const double surface = free_surface_height(config, def_.surface_column_width);
    column_height_.push(surface - config.box_z);
    auto in_slab = [&](double z) { return std::fabs((surface - z) - def_.slab_depth) <= 0.5 * def_.slab_width; };
    const FabricTensor fabric = contact_fabric(config);
    // Non-finite fabric values (no grain-grain contact) are left out of their series.
    if (std::isfinite(fabric.deviator_fraction())) fabric_.push(fabric.deviator_fraction());
    if (std::isfinite(fabric.vertical_excess())) fabric_excess_.push(fabric.vertical_excess());
    const FabricTensor fabric_walls = contact_fabric(config, FabricContacts::WithWalls);
    if (std::isfinite(fabric_walls.deviator_fraction())) {
        measure("fabric_deviator_fraction_walls", fabric_walls.deviator_fraction());
        measure("fabric_vertical_excess_walls", fabric_walls.vertical_excess());
        measure("fabric_noise_floor_walls", fabric_noise_floor(fabric_walls.contacts + fabric_walls.wall_contacts));
    }
    if (fabric.contacts > 0) measure("fabric_noise_floor", fabric_noise_floor(fabric.contacts));
    const WallLoads loads = measure_wall_loads(config);
    measure("floor_normal", loads.floor.normal);
    measure("floor_shear", loads.floor.shear);
    measure("left_wall_normal", loads.left.normal);
    measure("left_wall_shear", loads.left.shear);
    measure("right_wall_normal", loads.right.normal);
    measure("right_wall_shear", loads.right.shear);

    // Contact forces.
    for (BoundedRatioSeries* r : {&all_fn_, &msc_fn_, &non_msc_fn_, &msc_ft_, &non_msc_ft_}) r->begin_tap();
    for (BinnedSamples* s : {&s_all_fn_, &s_msc_fn_, &s_non_msc_fn_, &s_msc_ft_, &s_non_msc_ft_}) s->begin_tap();
    fn_depth_.begin_tap();
    if (!large.empty())
        for (BinnedSamples& s : s_fn_species_) s.begin_tap();
    for (size_t k = 0; k < config.contacts.size(); ++k) {
        const ContactState& c = config.contacts[k];
        if (is_wall(c.j)) continue;  // the paper's force statistics are grain-grain contacts
        fn_depth_.add(surface - c.pz, c.normal_force);
        if (!in_slab(c.pz)) continue;
        const double ft = std::fabs(c.tangential_force);
        all_fn_.add(c.normal_force);
        s_all_fn_.add(c.normal_force);
        if (!large.empty())
            s_fn_species_[large[static_cast<size_t>(c.i)] + large[static_cast<size_t>(c.j)]].add(c.normal_force);
        if (arches.is_msc[k]) {
            msc_fn_.add(c.normal_force);
            msc_ft_.add(ft);
            s_msc_fn_.add(c.normal_force);
            s_msc_ft_.add(ft);
        } else {
            non_msc_fn_.add(c.normal_force);
            non_msc_ft_.add(ft);
            s_non_msc_fn_.add(c.normal_force);
            s_non_msc_ft_.add(ft);
        }
    }

    // Per-grain stress.
    const std::vector<StressTensor> stress = grain_stresses(config);
    for (BoundedRatioSeries* r : {&in_trace_, &out_trace_, &in_dev_, &out_dev_, &all_trace_, &sxz_over_trace_})
        r->begin_tap();
    for (BinnedSamples* s : {&s_in_trace_, &s_out_trace_, &s_in_dev_, &s_out_dev_}) s->begin_tap();
    double sxz = 0.0, trace = 0.0, sxz_pile = 0.0, trace_pile = 0.0;
    for (int32_t g = 0; g < n; ++g) {
        const StressTensor& s = stress[static_cast<size_t>(g)];
        sxz_pile += s.shear();
        trace_pile += s.trace();
        if (!in_slab(config.grains[static_cast<size_t>(g)].z)) continue;
        const bool in_arch = arches.arch_of_grain[static_cast<size_t>(g)] >= 0;
        (in_arch ? in_trace_ : out_trace_).add(s.trace());
        (in_arch ? in_dev_ : out_dev_).add(s.deviator());
        (in_arch ? s_in_trace_ : s_out_trace_).add(s.trace());
        (in_arch ? s_in_dev_ : s_out_dev_).add(s.deviator());
        all_trace_.add(s.trace());
        sxz += s.shear();
        trace += s.trace();
    }
    sxz_over_trace_.add(sxz, trace);
    if (trace_pile != 0.0) measure("sxz_over_trace_pile", sxz_pile / trace_pile);

    // Fig. 1 snapshot.
    if (def_.snapshot_tap < 0 || def_.snapshot_tap == tap_index) {
        Snapshot snap;
        snap.tap = tap_index;
        snap.box_width = config.box_width;
        snap.box_z = config.box_z;
        snap.surface = surface;
        for (int32_t g = 0; g < n; ++g) {
            const GrainState& gs = config.grains[static_cast<size_t>(g)];
            snap.grains.push_back({gs.x, gs.z, stress[static_cast<size_t>(g)].trace(),
                                   arches.arch_of_grain[static_cast<size_t>(g)],
                                   order[static_cast<size_t>(g)].modulus()});
        }
        for (size_t a = 0; a < arches.arches.size(); ++a)
            for (int32_t k : arches.arches[a].msc_contacts) {
                const ContactState& c = config.contacts[static_cast<size_t>(k)];
                const GrainState& gi = config.grains[static_cast<size_t>(c.i)];
                const GrainState& gj = config.grains[static_cast<size_t>(c.j)];
                snap.segments.push_back({static_cast<int32_t>(a), c.i, c.j, gi.x, gi.z, gj.x, gj.z});
            }
        snapshot_ = std::move(snap);
    }
}

const std::vector<std::pair<const char*, SeriesSummary PointResult::*>>& point_scalar_fields() {
    static const std::vector<std::pair<const char*, SeriesSummary PointResult::*>> fields = {
        {"phi", &PointResult::phi},
        {"in_arch_fraction", &PointResult::in_arch_fraction},
        {"in_arch_fraction_history_free", &PointResult::in_arch_fraction_history_free},
        {"rattler_fraction", &PointResult::rattler_fraction},
        {"history_free_difference_fraction", &PointResult::history_free_difference_fraction},
        {"ambiguous_support_fraction", &PointResult::ambiguous_fraction},
        {"msc_fraction", &PointResult::msc_fraction},
        {"coordination", &PointResult::coordination},
        {"column_height", &PointResult::column_height},
        {"arches_per_tap", &PointResult::arches_per_tap},
        {"fabric_deviator_fraction", &PointResult::fabric_deviator_fraction},
        {"fabric_vertical_excess", &PointResult::fabric_vertical_excess},
        {"all_fn", &PointResult::all_fn},
        {"msc_fn", &PointResult::msc_fn},
        {"non_msc_fn", &PointResult::non_msc_fn},
        {"msc_ft", &PointResult::msc_ft},
        {"non_msc_ft", &PointResult::non_msc_ft},
        {"in_arch_trace", &PointResult::in_arch_trace},
        {"out_arch_trace", &PointResult::out_arch_trace},
        {"in_arch_dev", &PointResult::in_arch_dev},
        {"out_arch_dev", &PointResult::out_arch_dev},
        {"all_trace", &PointResult::all_trace},
        {"sxz_over_trace", &PointResult::sxz_over_trace},
    };
    return fields;
}

// A polydisperse pile's species (large: above the mean diameter), measured apart
// where the paper's plots would distinguish them: psi6 in the phi slab, the
// fraction of each species in arches, and how the species mix.
void PointAnalysis::measure_species(const std::vector<uint8_t>& large, const std::vector<GrainBondOrder>& order,
                                    const std::vector<int32_t>& in_phi_slab, const ArchStructure& arches) {
    std::vector<int32_t> slab[2];
    for (int32_t g : in_phi_slab) slab[large[static_cast<size_t>(g)]].push_back(g);
    int32_t count[2] = {0, 0}, in_arch[2] = {0, 0};
    for (size_t g = 0; g < large.size(); ++g) {
        ++count[large[g]];
        in_arch[large[g]] += arches.arch_of_grain[g] >= 0;
    }
    for (int s = 0; s < 2; ++s) {
        if (!slab[s].empty())
            measure(s ? "psi6_large" : "psi6_small", summarize_bond_order(order, slab[s], def_.bond_order).mean_modulus);
        if (count[s] > 0)
            measure(s ? "in_arch_fraction_large" : "in_arch_fraction_small",
                    static_cast<double>(in_arch[s]) / count[s]);
    }
    const NeighbourMixing mixing = neighbour_mixing(order, large);
    if (std::isfinite(mixing.mixing_index)) measure("mixing_index", mixing.mixing_index);
}

void PointAnalysis::measure(const char* name, double value) {
    measures_.try_emplace(name, def_.series_capacity).first->second.push(value);
}

PointResult PointAnalysis::scalars() const {
    PointResult r;
    for (const auto& [name, series] : measures_) r.measures[name] = series.summary();
    r.gamma = gamma_;
    r.taps = taps();
    r.grains = grains_;
    r.phi = phi_.summary();
    r.in_arch_fraction = in_arch_.summary();
    r.in_arch_fraction_history_free = in_arch_free_.summary();
    r.rattler_fraction = rattlers_.summary();
    r.history_free_difference_fraction = history_free_.summary();
    r.ambiguous_fraction = ambiguous_.summary();
    r.msc_fraction = msc_fraction_.summary();
    r.coordination = coordination_.summary();
    r.column_height = column_height_.summary();
    r.arches_per_tap = arch_count_.summary();
    r.fabric_deviator_fraction = fabric_.summary();
    r.fabric_vertical_excess = fabric_excess_.summary();
    for (size_t b = 0; b < fn_depth_.bins(); ++b)
        r.fn_vs_depth.push_back({(static_cast<double>(b) + 0.5) * fn_depth_.bin_width(), fn_depth_.bin_summary(b),
                                 fn_depth_.bin_count(b)});
    r.all_fn = all_fn_.summary();
    r.msc_fn = msc_fn_.summary();
    r.non_msc_fn = non_msc_fn_.summary();
    r.msc_ft = msc_ft_.summary();
    r.non_msc_ft = non_msc_ft_.summary();
    r.in_arch_trace = in_trace_.summary();
    r.out_arch_trace = out_trace_.summary();
    r.in_arch_dev = in_dev_.summary();
    r.out_arch_dev = out_dev_.summary();
    r.all_trace = all_trace_.summary();
    r.sxz_over_trace = sxz_over_trace_.summary();
    return r;
}

PointResult PointAnalysis::summarize() const { return pool({this}); }

namespace {

struct LineFit {
    double slope = 0.0, slope_sem = 0.0, r2 = 0.0;
};

// Ordinary least squares y = a + b x (at least 3 points): slope, its standard
// error from the residual variance, and R^2.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = static_cast<double>(x.size());
    double mx = 0.0, my = 0.0;
    for (size_t k = 0; k < x.size(); ++k) {
        mx += x[k] / n;
        my += y[k] / n;
    }
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (size_t k = 0; k < x.size(); ++k) {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
        syy += (y[k] - my) * (y[k] - my);
    }
    LineFit f;
    f.slope = sxy / sxx;
    const double ss_res = syy - f.slope * sxy;
    f.slope_sem = std::sqrt(std::max(ss_res, 0.0) / (n - 2.0) / sxx);
    f.r2 = syy > 0.0 ? 1.0 - ss_res / syy : std::nan("");
    return f;
}

}  // namespace

PointResult PointAnalysis::pool(const std::vector<const PointAnalysis*>& replicas) {
    if (replicas.empty()) throw InvalidParameter("replicas to pool", "none", "at least one PointAnalysis");
    const PointAnalysis& first = *replicas.front();
    for (const PointAnalysis* p : replicas)
        if (p->gamma_ != first.gamma_)
            throw InvalidParameter("pooled replica's gamma", format_value(p->gamma_),
                                   format_value(first.gamma_) + " (the replicas of one point)");
    std::vector<PointResult> rows;
    for (const PointAnalysis* p : replicas) rows.push_back(p->scalars());
    PointResult r;
    r.gamma = first.gamma_;
    r.grains = first.grains_;
    r.def = first.def_;
    r.replicas = static_cast<int32_t>(replicas.size());
    for (const PointResult& row : rows) r.taps += row.taps;
    for (const auto& [name, field] : point_scalar_fields()) {
        std::vector<SeriesSummary> v;
        for (const PointResult& row : rows) v.push_back(row.*field);
        r.*field = pool_summaries(v);
    }
    std::map<std::string, std::vector<SeriesSummary>> measures;
    for (const PointResult& row : rows)
        for (const auto& [name, m] : row.measures) measures[name];
    for (auto& [name, v] : measures)
        for (const PointResult& row : rows) {
            const auto it = row.measures.find(name);
            v.push_back(it != row.measures.end() ? it->second : summarize_series({}));
        }
    for (const auto& [name, v] : measures) r.measures[name] = pool_summaries(v);
    for (size_t k = 0; k < rows.size(); ++k) {
        const PointAnalysis& p = *replicas[k];
        PointResult::Replica rep;
        rep.index = static_cast<int32_t>(k);
        rep.taps = rows[k].taps;
        rep.first_tap = p.first_tap_;
        for (const auto& [name, field] : point_scalar_fields()) rep.scalars[name] = rows[k].*field;
        for (const auto& [name, m] : rows[k].measures) rep.scalars[name] = m;
        rep.taps_per_entry = p.phi_.taps_per_entry();
        rep.series["phi"] = p.phi_.entry_means();
        rep.series["coordination"] = p.coordination_.entry_means();
        rep.series["in_arch_fraction"] = p.in_arch_.entry_means();
        for (const auto& [name, series] : p.measures_) rep.series[name] = series.entry_means();
        r.per_replica.push_back(std::move(rep));
    }

    // <F_n>(depth): each bin over the replicas that reach it.
    size_t bins = 0;
    for (const PointResult& row : rows) bins = std::max(bins, row.fn_vs_depth.size());
    for (size_t b = 0; b < bins; ++b) {
        std::vector<SeriesSummary> v;
        int64_t contacts = 0;
        for (const PointResult& row : rows)
            if (b < row.fn_vs_depth.size()) {
                v.push_back(row.fn_vs_depth[b].fn);
                contacts += row.fn_vs_depth[b].contacts;
            }
        r.fn_vs_depth.push_back({(static_cast<double>(b) + 0.5) * first.fn_depth_.bin_width(), pool_summaries(v), contacts});
    }

    // <F_n>(depth) as a straight line, per replica (least squares over the 1 d
    // bins with contacts, without the top and bottom 2 d: the surface layer and
    // the floor layer are not the bulk profile), pooled over replicas.
    std::vector<SeriesSummary> slopes, r2s;
    for (const PointResult& row : rows) {
        std::vector<double> x, y;
        for (const PointResult::DepthRow& b : row.fn_vs_depth)
            if (b.contacts > 0 && std::isfinite(b.fn.mean)) {
                x.push_back(b.depth);
                y.push_back(b.fn.mean);
            }
        SeriesSummary slope, r2;
        slope.mean = r2.mean = std::nan("");
        slope.sem = r2.sem = std::nan("");
        if (x.size() >= 6) {
            x = std::vector<double>(x.begin() + 2, x.end() - 2);
            y = std::vector<double>(y.begin() + 2, y.end() - 2);
            const LineFit fit = fit_line(x, y);
            slope.mean = fit.slope;
            slope.sem = fit.slope_sem;
            r2.mean = fit.r2;
            slope.taps = r2.taps = row.taps;
        }
        slopes.push_back(slope);
        r2s.push_back(r2);
    }
    r.measures["fn_depth_slope"] = pool_summaries(slopes);
    r.measures["fn_depth_r2"] = pool_summaries(r2s);

    // n(s): units pooled over the replicas' taps.
    std::map<int32_t, int64_t> units_by_size;
    std::map<int32_t, double> span_sum_by_size;
    for (const PointAnalysis* p : replicas) {
        for (const auto& [size, count] : p->units_by_size_) units_by_size[size] += count;
        for (const auto& [size, span] : p->span_sum_by_size_) span_sum_by_size[size] += span;
    }
    int64_t units = 0, grains = 0;
    for (const auto& [size, count] : units_by_size) {
        units += count;
        grains += size * count;
    }
    for (const auto& [size, count] : units_by_size) {
        if (count == 0) continue;
        r.arch_count_by_size[size] = count;
        r.arch_size_distribution[size] = static_cast<double>(count) / static_cast<double>(units);
        r.grain_fraction_by_size[size] = static_cast<double>(size * count) / static_cast<double>(grains);
        if (size > 1) {
            r.mean_span_by_size[size] = span_sum_by_size.at(size) / static_cast<double>(count);
            r.largest_arch = std::max(r.largest_arch, size);
        }
    }
    if (r.largest_arch == 0 && grains > 0) r.largest_arch = 1;

    // PDFs and tail fits of the pooled samples (replica order: deterministic).
    auto pooled = [&](BinnedSamples PointAnalysis::*member) {
        BinnedSamples s = first.*member;
        for (size_t k = 1; k < replicas.size(); ++k) s.merge(replicas[k]->*member);
        return s;
    };
    const PointAnalysisDef& def = first.def_;
    const std::pair<const char*, BinnedSamples PointAnalysis::*> forces[] = {
        {"all_fn", &PointAnalysis::s_all_fn_},     {"msc_fn", &PointAnalysis::s_msc_fn_},
        {"msc_ft", &PointAnalysis::s_msc_ft_},     {"non_msc_fn", &PointAnalysis::s_non_msc_fn_},
        {"non_msc_ft", &PointAnalysis::s_non_msc_ft_}};
    // A polydisperse pile's F_n by contact species, each in units of its own mean (PDFs only).
    const char* species[3] = {"fn_small_small", "fn_small_large", "fn_large_large"};
    for (int k = 0; k < 3; ++k) {
        BinnedSamples s = first.s_fn_species_[k];
        for (size_t q = 1; q < replicas.size(); ++q) s.merge(replicas[q]->s_fn_species_[k]);
        if (s.count() == 0) continue;
        r.pdf_units[species[k]] = s.mean();
        r.force_pdfs[species[k]] = s.pdf(s.mean(), 0.0, def.force_pdf_max, def.force_pdf_bin);
    }
    uint64_t stream = 0;  // one bootstrap stream per population, fixed by its rank in name order
    for (const auto& [name, member] : forces) {
        const BinnedSamples samples = pooled(member);
        const double unit = samples.mean();
        r.pdf_units[name] = unit;
        r.force_pdfs[name] = samples.pdf(unit, 0.0, def.force_pdf_max, def.force_pdf_bin);
        TailFitDef tail = def.tail;
        tail.seed = def.tail.seed + 7919 * ++stream;
        r.tail_fits[name] = fit_tail(samples, tail);
        // Each replica's own alpha (no bootstrap): their spread is the between-replica error.
        TailFitDef quick = def.tail;
        quick.bootstrap_replicates = 0;
        std::vector<SeriesSummary> alphas;
        for (const PointAnalysis* p : replicas) {
            const TailFit f = fit_tail(p->*member, quick);
            SeriesSummary a;
            a.mean = f.valid ? f.stretched.alpha : std::nan("");
            a.sem = std::nan("");
            a.taps = f.tail_samples;
            alphas.push_back(a);
        }
        r.tail_fits[name].alpha_replicas = pool_summaries(alphas);
    }
    // All four stress PDFs share one unit, the slab's mean trace, so in- and
    // out-of-arch PDFs sit on the same axis.
    const double trace_unit = r.all_trace.mean;
    const std::pair<const char*, BinnedSamples PointAnalysis::*> traces[] = {
        {"in_arch_trace", &PointAnalysis::s_in_trace_}, {"out_arch_trace", &PointAnalysis::s_out_trace_}};
    for (const auto& [name, member] : traces) {
        r.pdf_units[name] = trace_unit;
        r.stress_pdfs[name] = pooled(member).pdf(trace_unit, 0.0, def.trace_pdf_max, def.stress_pdf_bin);
    }
    const std::pair<const char*, BinnedSamples PointAnalysis::*> devs[] = {
        {"in_arch_dev", &PointAnalysis::s_in_dev_}, {"out_arch_dev", &PointAnalysis::s_out_dev_}};
    for (const auto& [name, member] : devs) {
        r.pdf_units[name] = trace_unit;
        r.stress_pdfs[name] =
            pooled(member).pdf(trace_unit, def.deviator_pdf_min, def.deviator_pdf_max, def.stress_pdf_bin);
    }
    r.snapshot = first.snapshot_;

    // Convergence over the replicas.
    std::map<std::string, std::vector<std::vector<double>>> series;
    const std::pair<const char*, BoundedSeries PointAnalysis::*> converging[] = {
        {"phi", &PointAnalysis::phi_}, {"coordination", &PointAnalysis::coordination_},
        {"in_arch_fraction", &PointAnalysis::in_arch_}};
    for (const auto& [name, member] : converging)
        for (const PointAnalysis* p : replicas) series[name].push_back((p->*member).entry_means());
    for (const PointAnalysis* p : replicas) {
        const auto it = p->measures_.find("psi6");
        series["psi6"].push_back(it != p->measures_.end() ? it->second.entry_means() : std::vector<double>{});
    }
    r.convergence = assess_convergence(series, def.convergence);
    return r;
}

std::size_t PointAnalysis::memory_bytes() const {
    auto heap = [](const auto& member) { return member.memory_bytes() - sizeof(member); };
    std::size_t bytes = sizeof(*this);
    for (const BoundedSeries* s : {&phi_, &in_arch_, &in_arch_free_, &rattlers_, &history_free_, &ambiguous_,
                                   &msc_fraction_, &coordination_, &column_height_, &arch_count_, &fabric_,
                                   &fabric_excess_})
        bytes += heap(*s);
    for (const BoundedRatioSeries* s : {&all_fn_, &msc_fn_, &non_msc_fn_, &msc_ft_, &non_msc_ft_, &in_trace_,
                                        &out_trace_, &in_dev_, &out_dev_, &all_trace_, &sxz_over_trace_})
        bytes += heap(*s);
    for (const BinnedSamples* s : {&s_all_fn_, &s_msc_fn_, &s_non_msc_fn_, &s_msc_ft_, &s_non_msc_ft_, &s_in_trace_,
                                   &s_out_trace_, &s_in_dev_, &s_out_dev_, &s_fn_species_[0], &s_fn_species_[1],
                                   &s_fn_species_[2]})
        bytes += heap(*s);
    bytes += heap(fn_depth_);
    // std::map nodes: a red-black node header (4 words), the key string and the series.
    for (const auto& [name, series] : measures_)
        bytes += 4 * sizeof(void*) + sizeof(std::pair<const std::string, BoundedSeries>) + name.capacity() + heap(series);
    // std::map nodes: a red-black node header (4 words) plus the pair; N bounds the number of sizes.
    bytes += units_by_size_.size() * (4 * sizeof(void*) + sizeof(std::pair<const int32_t, int64_t>));
    bytes += span_sum_by_size_.size() * (4 * sizeof(void*) + sizeof(std::pair<const int32_t, double>));
    bytes += snapshot_.grains.capacity() * sizeof(Snapshot::Grain) +
             snapshot_.segments.capacity() * sizeof(Snapshot::Segment);
    return bytes;
}

}  // namespace arches
