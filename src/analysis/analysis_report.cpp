// analysis.json and the figure CSVs as data (see arches/analysis_report.h,
// docs/outputs.md); arches/analysis_files.h writes them.
#include "arches/analysis_report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace arches {
namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// Bootstrap refits behind Gamma_min's uncertainty and interior fraction.
constexpr int32_t kGammaMinReplicates = 1000;

template <typename T>
nlohmann::json by_size(const std::map<int32_t, T>& m) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [s, v] : m) j[std::to_string(s)] = v;
    return j;
}

// A CSV table with a header; values written with 10 significant digits. The
// text is collected in `files` (name -> bytes) when the Csv goes out of scope.
class Csv {
public:
    Csv(std::map<std::string, std::string>& files, const std::string& name, const std::string& header)
        : files_(files), name_(name) {
        out_ << header << '\n';
    }
    Csv& operator<<(double v) {
        sep();
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.10g", v);
        out_ << buf;
        return *this;
    }
    Csv& operator<<(int64_t v) { sep(); out_ << v; return *this; }
    Csv& operator<<(int32_t v) { return *this << static_cast<int64_t>(v); }
    Csv& operator<<(const std::string& v) { sep(); out_ << v; return *this; }
    Csv& operator<<(const SeriesSummary& s) { return *this << s.mean << s.sem; }
    void end() {
        out_ << '\n';
        first_ = true;
    }
    ~Csv() { files_[name_] = out_.str(); }

private:
    void sep() {
        if (!first_) out_ << ',';
        first_ = false;
    }
    std::map<std::string, std::string>& files_;
    std::string name_;
    std::ostringstream out_;
    bool first_ = true;
};

}  // namespace

nlohmann::json to_json(const PointResult& r) {
    nlohmann::json j;
    j["gamma"] = r.gamma;
    j["taps"] = r.taps;
    j["grains"] = r.grains;
    j["phi"] = to_json(r.phi);
    j["in_arch_fraction"] = to_json(r.in_arch_fraction);
    j["in_arch_fraction_history_free"] = to_json(r.in_arch_fraction_history_free);
    j["rattler_fraction"] = to_json(r.rattler_fraction);
    j["history_free_difference_fraction"] = to_json(r.history_free_difference_fraction);
    j["ambiguous_support_fraction"] = to_json(r.ambiguous_fraction);
    j["msc_fraction"] = to_json(r.msc_fraction);
    j["coordination"] = to_json(r.coordination);
    j["column_height"] = to_json(r.column_height);
    j["arches_per_tap"] = to_json(r.arches_per_tap);
    j["arch_size_distribution"] = by_size(r.arch_size_distribution);
    j["grain_fraction_by_arch_size"] = by_size(r.grain_fraction_by_size);
    j["arch_count_by_size"] = by_size(r.arch_count_by_size);
    j["mean_arch_span_by_size"] = by_size(r.mean_span_by_size);
    j["largest_arch"] = r.largest_arch;
    const std::pair<const char*, const SeriesSummary*> means[] = {
        {"all_fn", &r.all_fn},           {"msc_fn", &r.msc_fn},
        {"non_msc_fn", &r.non_msc_fn},   {"msc_ft", &r.msc_ft},
        {"non_msc_ft", &r.non_msc_ft},   {"in_arch_trace", &r.in_arch_trace},
        {"out_arch_trace", &r.out_arch_trace}, {"in_arch_dev", &r.in_arch_dev},
        {"out_arch_dev", &r.out_arch_dev}, {"all_trace", &r.all_trace}};
    nlohmann::json details = nlohmann::json::object();
    for (const auto& [name, s] : means) {
        j[std::string(name) + "_mean"] = num(s->mean);
        j[std::string(name) + "_sem"] = num(s->sem);
        details[name] = to_json(*s);
    }
    j["slab_means"] = details;
    j["sxz_over_trace"] = to_json(r.sxz_over_trace);
    j["fabric_deviator_fraction"] = to_json(r.fabric_deviator_fraction);
    j["fabric_vertical_excess"] = to_json(r.fabric_vertical_excess);
    nlohmann::json tails = nlohmann::json::object();
    for (const auto& [name, fit] : r.tail_fits) tails[name] = to_json(fit);
    j["tail_fits"] = tails;
    nlohmann::json units = nlohmann::json::object();
    for (const auto& [name, u] : r.pdf_units) units[name] = num(u);
    j["pdf_units"] = units;
    j["snapshot_tap"] = r.snapshot.tap;
    j["snapshot"] = {{"tap", r.snapshot.tap}, {"replica", 0}, {"box_width", num(r.snapshot.box_width)},
                     {"box_z", num(r.snapshot.box_z)}, {"surface", num(r.snapshot.surface)}};
    for (const auto& [name, m] : r.measures) j[name] = to_json(m);
    j["replicas"] = r.replicas;
    nlohmann::json rhat = nlohmann::json::object();
    for (const auto& [name, v] : r.convergence.rhat) rhat[name] = num(v);
    const SteadyStateReport& d = r.convergence.drift;
    // Each replica's own drift test, per quantity: what each-replica-stationary reads.
    nlohmann::json own = nlohmann::json::object();
    for (const auto& [name, tests] : r.convergence.replica_drift) {
        nlohmann::json per = nlohmann::json::array();
        for (const SteadyStateReport& t : tests)
            per.push_back({{"taps", t.n}, {"drift_sigma", num(t.drift_sigma)}, {"slope_sigma", num(t.slope_sigma)},
                           {"steady", t.steady}});
        own[name] = per;
    }
    nlohmann::json ensemble = nlohmann::json::object();
    for (const auto& [name, e] : r.convergence.ensemble_drift)
        ensemble[name] = {{"replicas", e.replicas}, {"change", num(e.change)}, {"change_sem", num(e.change_sem)},
                          {"t", num(e.t)}, {"t_bound", num(e.t_bound)}, {"t_resolved", num(e.t_resolved)},
                          {"mean_sem", num(e.mean_sem)}, {"steady", e.steady},
                          {"no_resolved_drift", e.no_resolved_drift}};
    j["convergence"] = {{"rule", convergence_rule_name(r.def.convergence.rule)},
                        {"rhat", rhat},
                        {"max_rhat", r.def.convergence.max_rhat},
                        {"max_drift_sigma", r.def.convergence.max_drift_sigma},
                        {"replica_averaged_phi",
                         {{"block_means", d.block_means}, {"drift_sigma", num(d.drift_sigma)},
                          {"slope_per_tap", num(d.slope)}, {"slope_sigma", num(d.slope_sigma)}, {"steady", d.steady}}},
                        {"ensemble_drift", ensemble},
                        {"replica_drift", own},
                        {"steady", r.convergence.steady},
                        {"reason", r.convergence.reason}};
    nlohmann::json reps = nlohmann::json::array();
    for (const PointResult::Replica& rep : r.per_replica) {
        nlohmann::json q = {{"replica", rep.index}, {"taps", rep.taps}, {"first_tap", rep.first_tap}};
        for (const auto& [name, m] : rep.scalars)
            q[name] = {{"mean", num(m.mean)}, {"sem", num(m.sem)}, {"tau_int", num(m.tau_int)}};
        reps.push_back(q);
    }
    j["per_replica"] = reps;
    return j;
}

nlohmann::json to_json(const PointAnalysisDef& d) {
    return {{"slab_depth", d.slab_depth},
            {"slab_width", d.slab_width},
            {"depth_bin", d.depth_bin},
            {"surface_column_width", d.surface_column_width},
            {"force_pdf_bin", d.force_pdf_bin},
            {"force_pdf_max", d.force_pdf_max},
            {"stress_pdf_bin", d.stress_pdf_bin},
            {"trace_pdf_max", d.trace_pdf_max},
            {"deviator_pdf_min", d.deviator_pdf_min},
            {"deviator_pdf_max", d.deviator_pdf_max},
            {"phi_slab_fraction", d.packing.slab_fraction},
            {"skip_taps", d.skip_taps},
            {"support_tolerance", d.supports.tolerance},
            {"support_margin_overlaps", d.support_margin_overlaps},
            {"bond_order", {{"neighbour_cutoff", d.bond_order.neighbour_cutoff},
                            {"crystalline_threshold", d.bond_order.crystalline_threshold}}},
            {"tail", {{"threshold", d.tail.threshold}, {"min_tail_samples", d.tail.min_tail_samples},
                      {"bootstrap_replicates", d.tail.bootstrap_replicates}, {"block_length", d.tail.block_length},
                      {"confidence", d.tail.confidence}}},
            {"convergence", {{"rule", convergence_rule_name(d.convergence.rule)},
                             {"max_rhat", d.convergence.max_rhat}, {"max_drift_sigma", d.convergence.max_drift_sigma}}},
            {"sample_bin_width", d.sample_bin_width},
            {"sample_blocks", d.sample_blocks},
            {"series_capacity", d.series_capacity}};
}

GammaMinReplicas locate_gamma_min_of(const std::vector<PointResult>& points) {
    std::vector<double> gammas;
    std::vector<std::vector<SeriesSummary>> phi;
    for (const PointResult& p : points) {
        gammas.push_back(p.gamma);
        std::vector<SeriesSummary> reps;
        for (const PointResult::Replica& r : p.per_replica) reps.push_back(r.scalars.at("phi"));
        phi.push_back(reps);
    }
    return locate_gamma_min_from_replicas(gammas, phi, 2, kGammaMinReplicates);
}

nlohmann::json analysis_json(const std::vector<PointResult>& points) {
    nlohmann::json j;
    j["format"] = "arches-analysis";
    j["version"] = 2;  // 2: replicas pooled, convergence, measures, parameters
    j["units"] = {{"length", "d"}, {"force", "mg"}, {"stress", "mg/d"}, {"gamma", "g"}};
    const GammaMinReplicas g = locate_gamma_min_of(points);
    const GammaMin& gm = g.estimate;
    j["gamma_min"] = {{"value", num(gm.value)},
                      {"uncertainty", num(gm.uncertainty)},
                      {"method", gm.method},
                      {"nearest_point", gm.nearest_point},
                      {"points_used", gm.points_used},
                      {"interior_fraction", num(g.interior_fraction)},
                      {"replicates_used", g.replicates_used},
                      {"replicates", kGammaMinReplicates},
                      {"bootstrap", g.bootstrap}};
    if (!points.empty()) j["parameters"] = to_json(points.front().def);
    nlohmann::json list = nlohmann::json::array();
    for (const PointResult& p : points) list.push_back(to_json(p));
    j["points"] = list;
    return j;
}

namespace {

// A named measure of a point, or an empty summary (NaN) if the point has none.
SeriesSummary measure_of(const PointResult& p, const std::string& name) {
    const auto it = p.measures.find(name);
    if (it != p.measures.end()) return it->second;
    SeriesSummary none;
    none.mean = none.sem = none.std = std::nan("");
    return none;
}

double rhat_of(const PointResult& p, const std::string& name) {
    const auto it = p.convergence.rhat.find(name);
    return it != p.convergence.rhat.end() ? it->second : std::nan("");
}

}  // namespace

std::map<std::string, std::string> figure_tables(const std::vector<PointResult>& points) {
    std::map<std::string, std::string> files;
    {
        Csv c(files, "fig2_phi_arches.csv",
              "gamma,taps,phi,phi_sem,in_arch_fraction,in_arch_fraction_sem,in_arch_fraction_history_free,"
              "in_arch_fraction_history_free_sem,rattler_fraction,rattler_fraction_sem,"
              "history_free_difference_fraction,history_free_difference_fraction_sem,msc_fraction,msc_fraction_sem,"
              "coordination,coordination_sem,arches_per_tap,arches_per_tap_sem,largest_arch,"
              "fabric_deviator_fraction,fabric_deviator_fraction_sem,column_height,column_height_sem,"
              "fabric_vertical_excess,fabric_vertical_excess_sem,replicas,psi6,psi6_sem,crystalline_fraction,"
              "crystalline_fraction_sem,in_arch_fraction_no_margin,in_arch_fraction_no_margin_sem,near_tied_fraction,"
              "near_tied_fraction_sem,rhat_phi,rhat_coordination,rhat_psi6,rhat_in_arch_fraction,steady");
        for (const PointResult& p : points) {
            c << p.gamma << p.taps << p.phi << p.in_arch_fraction << p.in_arch_fraction_history_free << p.rattler_fraction
              << p.history_free_difference_fraction << p.msc_fraction << p.coordination << p.arches_per_tap
              << p.largest_arch << p.fabric_deviator_fraction << p.column_height << p.fabric_vertical_excess
              << p.replicas << measure_of(p, "psi6") << measure_of(p, "crystalline_fraction")
              << measure_of(p, "in_arch_fraction_no_margin") << measure_of(p, "near_tied_fraction")
              << rhat_of(p, "phi") << rhat_of(p, "coordination") << rhat_of(p, "psi6")
              << rhat_of(p, "in_arch_fraction") << static_cast<int32_t>(p.convergence.steady);
            c.end();
        }
    }
    {
        Csv c(files, "fig2c_arch_sizes.csv", "gamma,s,units,n_s,grain_fraction,mean_span");
        for (const PointResult& p : points)
            for (const auto& [s, count] : p.arch_count_by_size) {
                const auto span = p.mean_span_by_size.find(s);
                c << p.gamma << s << count << p.arch_size_distribution.at(s) << p.grain_fraction_by_size.at(s)
                  << (span == p.mean_span_by_size.end() ? std::nan("") : span->second);
                c.end();
            }
    }
    {
        Csv c(files, "fig3a_fn_vs_depth.csv", "gamma,depth,fn_mean,fn_sem,contacts");
        for (const PointResult& p : points)
            for (const auto& row : p.fn_vs_depth) {
                c << p.gamma << row.depth << row.fn << row.contacts;
                c.end();
            }
    }
    auto pdf_rows = [](Csv& c, const PointResult& p, const std::string& name, const Pdf& pdf, bool with_name) {
        const double unit = p.pdf_units.at(name);
        for (size_t k = 0; k < pdf.counts.size(); ++k) {
            c << p.gamma;
            if (with_name) c << name;
            c << pdf.centre(k) << pdf.centre(k) * unit << pdf.density[k] << pdf.density[k] / unit << pdf.counts[k];
            c.end();
        }
    };
    {
        Csv c(files, "fig3b_fn_pdf.csv", "gamma,x,fn,pdf_x,pdf_fn,count");
        for (const PointResult& p : points) pdf_rows(c, p, "all_fn", p.force_pdfs.at("all_fn"), false);
    }
    {
        Csv c(files, "fig4_msc_forces.csv",
              "gamma,msc_fn,msc_fn_sem,non_msc_fn,non_msc_fn_sem,msc_ft,msc_ft_sem,non_msc_ft,non_msc_ft_sem,"
              "all_fn,all_fn_sem");
        for (const PointResult& p : points) {
            c << p.gamma << p.msc_fn << p.non_msc_fn << p.msc_ft << p.non_msc_ft << p.all_fn;
            c.end();
        }
    }
    {
        Csv c(files, "fig5_force_pdfs.csv", "gamma,population,x,force,pdf_x,pdf_force,count");
        for (const PointResult& p : points)
            for (const char* name : {"msc_fn", "non_msc_fn", "msc_ft", "non_msc_ft"})
                pdf_rows(c, p, name, p.force_pdfs.at(name), true);
    }
    // A polydisperse pile's F_n by contact species (no such rows, and no file, for a monodisperse one).
    bool species = false;
    for (const PointResult& p : points) species = species || p.force_pdfs.count("fn_small_large") > 0;
    if (species) {
        Csv c(files, "fn_pdfs_by_species.csv", "gamma,population,x,force,pdf_x,pdf_force,count");
        for (const PointResult& p : points)
            for (const char* name : {"fn_small_small", "fn_small_large", "fn_large_large"})
                if (p.force_pdfs.count(name)) pdf_rows(c, p, name, p.force_pdfs.at(name), true);
    }
    {
        Csv c(files, "fig6_stress_means.csv",
              "gamma,in_arch_trace,in_arch_trace_sem,out_arch_trace,out_arch_trace_sem,in_arch_dev,in_arch_dev_sem,"
              "out_arch_dev,out_arch_dev_sem,all_trace,all_trace_sem,sxz_over_trace,sxz_over_trace_sem");
        for (const PointResult& p : points) {
            c << p.gamma << p.in_arch_trace << p.out_arch_trace << p.in_arch_dev << p.out_arch_dev << p.all_trace
              << p.sxz_over_trace;
            c.end();
        }
    }
    {
        Csv c(files, "fig7_stress_pdfs.csv", "gamma,population,x,value,pdf_x,pdf_value,count");
        for (const PointResult& p : points)
            for (const char* name : {"in_arch_trace", "out_arch_trace", "in_arch_dev", "out_arch_dev"})
                pdf_rows(c, p, name, p.stress_pdfs.at(name), true);
    }
    {
        Csv c(files, "fig1_snapshot_grains.csv", "gamma,tap,grain,x,z,trace,in_arch,arch,psi6");
        for (const PointResult& p : points)
            for (size_t g = 0; g < p.snapshot.grains.size(); ++g) {
                const auto& s = p.snapshot.grains[g];
                c << p.gamma << p.snapshot.tap << static_cast<int64_t>(g) << s.x << s.z << s.trace
                  << static_cast<int32_t>(s.arch >= 0) << s.arch << s.psi6;
                c.end();
            }
    }
    {
        Csv c(files, "fig1_snapshot_arches.csv", "gamma,tap,arch,i,j,xi,zi,xj,zj");
        for (const PointResult& p : points)
            for (const auto& s : p.snapshot.segments) {
                c << p.gamma << p.snapshot.tap << s.arch << s.i << s.j << s.xi << s.zi << s.xj << s.zj;
                c.end();
            }
    }
    {
        const char* loads[] = {"floor_normal", "floor_shear", "left_wall_normal", "left_wall_shear",
                               "right_wall_normal", "right_wall_shear"};
        std::string header = "gamma,grains";
        for (const char* l : loads) header += std::string(",") + l + "," + l + "_sem," + l + "_min," + l + "_max";
        Csv c(files, "wall_loads.csv", header);
        for (const PointResult& p : points) {
            c << p.gamma << p.grains;
            for (const char* l : loads) {
                const SeriesSummary m = measure_of(p, l);
                c << m << m.min << m.max;
            }
            c.end();
        }
    }
    {
        // "In all packings" bounds: per-packing extremes beside the means.
        const char* bounded[] = {"fabric_deviator_fraction", "fabric_vertical_excess",
                                 "fabric_deviator_fraction_walls", "fabric_vertical_excess_walls",
                                 "sxz_over_trace", "sxz_over_trace_pile"};
        std::string header = "gamma";
        for (const char* b : bounded) header += std::string(",") + b + "," + b + "_sem," + b + "_min," + b + "_max";
        header += ",fabric_noise_floor,fabric_noise_floor_walls";
        Csv c(files, "bounds.csv", header);
        for (const PointResult& p : points) {
            c << p.gamma;
            for (const char* b : bounded) {
                const std::string name(b);
                const SeriesSummary m = name == "fabric_deviator_fraction"   ? p.fabric_deviator_fraction
                                        : name == "fabric_vertical_excess" ? p.fabric_vertical_excess
                                        : name == "sxz_over_trace"         ? p.sxz_over_trace
                                                                           : measure_of(p, name);
                c << m << m.min << m.max;
            }
            c << measure_of(p, "fabric_noise_floor").mean << measure_of(p, "fabric_noise_floor_walls").mean;
            c.end();
        }
    }
    {
        // Every replica's per-tap series as the analysis keeps them: one row per
        // entry (a tap, or a block of taps_per_entry taps beyond series_capacity).
        const char* cols[] = {"phi", "psi6", "crystalline_fraction", "coordination", "in_arch_fraction",
                              "floor_normal", "left_wall_normal", "right_wall_normal", "left_wall_shear",
                              "right_wall_shear"};
        std::string header = "gamma,replica,entry,first_tap,taps_per_entry";
        for (const char* col : cols) header += std::string(",") + col;
        Csv c(files, "tap_series.csv", header);
        for (const PointResult& p : points)
            for (const PointResult::Replica& rep : p.per_replica) {
                const auto phi = rep.series.find("phi");
                const size_t entries = phi == rep.series.end() ? 0 : phi->second.size();
                for (size_t e = 0; e < entries; ++e) {
                    c << p.gamma << rep.index << static_cast<int64_t>(e)
                      << rep.first_tap + static_cast<int64_t>(e) * rep.taps_per_entry << rep.taps_per_entry;
                    for (const char* col : cols) {
                        const auto it = rep.series.find(col);
                        c << (it != rep.series.end() && e < it->second.size() ? it->second[e] : std::nan(""));
                    }
                    c.end();
                }
            }
    }
    {
        Csv c(files, "tail_fits.csv",
              "gamma,population,samples,tail_samples,mean,exp_c,exp_loglik,exp_aic,gauss_c,gauss_loglik,gauss_aic,"
              "stretched_c,stretched_alpha,stretched_loglik,stretched_aic,alpha_low,alpha_high,block_length,best_by_aic");
        for (const PointResult& p : points)
            for (const auto& [name, f] : p.tail_fits) {
                c << p.gamma << name << f.samples << f.tail_samples << f.mean;
                if (f.valid) {
                    c << f.exponential.c << f.exponential.log_likelihood << f.exponential.aic << f.gaussian.c
                      << f.gaussian.log_likelihood << f.gaussian.aic << f.stretched.c << f.stretched.alpha
                      << f.stretched.log_likelihood << f.stretched.aic << f.alpha_low << f.alpha_high
                      << f.block_length << f.best_by_aic;
                } else {
                    for (int k = 0; k < 13; ++k) c << std::nan("");
                    c << std::string("none");
                }
                c.end();
            }
    }
    return files;
}

std::vector<std::pair<std::string, std::string>> analysis_files(const std::vector<PointResult>& points) {
    std::vector<std::pair<std::string, std::string>> files = {{"analysis.json", analysis_json(points).dump(2) + "\n"}};
    for (auto& [name, text] : figure_tables(points)) files.emplace_back(name, std::move(text));
    return files;
}

}  // namespace arches
