// The run-level outputs as data: analysis.json and one CSV per figure of the
// paper, from the results of every Gamma point (arches/point_analysis.h). The
// file layout and every column are documented in docs/outputs.md ("Analysis");
// arches/analysis_files.h writes them into a directory.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "arches/point_analysis.h"
#include "arches/tap_series.h"
#include "nlohmann/json.hpp"

namespace arches {

/// Position of the minimum of phi(Gamma).
///
/// A weighted (1/sem^2) parabola phi = a + b u + c u^2 in u = ln Gamma is fitted
/// to the point of lowest mean phi and up to `half_window` neighbours on each
/// side (at least 3 points); Gamma_min = exp(-b / 2c). The uncertainty is half
/// the central 68% range (one standard deviation for a normal spread, robust
/// against nearly flat replicates) of Gamma_min over `replicates`
/// parametric-bootstrap refits with every phi drawn from N(mean, sem). If the minimum is at the end of the
/// range, there are fewer than 3 points, or the parabola opens downwards, the
/// grid point itself is reported ("grid") with half the distance to its
/// nearest neighbour as uncertainty.
struct GammaMin {
    double value = 0.0;
    double uncertainty = 0.0;
    std::string method;           ///< "parabola_ln_gamma" or "grid"
    int32_t nearest_point = -1;   ///< index (in the input order) of the point closest to value
    int32_t points_used = 0;
};
GammaMin locate_gamma_min(const std::vector<PointResult>& points, int32_t half_window = 2,
                          int32_t replicates = 1000, uint64_t seed = 1);

/// Position of the minimum of phi(Gamma) from M_k independent replicas (chains
/// from independent depositions) at every Gamma point k (see
/// arches/replica_statistics.h for why one chain is not enough).
///
/// phi_replicas[k] holds one SeriesSummary of phi per replica of the point at
/// gamma[k] (any order of the points; replicas with no data are skipped, points
/// with none are left out). Every point is reduced by summarize_replicas to the
/// equal-weight mean of its replica means and its reported sem (max of the
/// between- and within-replica sems for M_k >= 2: the floor keeps a point whose
/// few replica means agree by chance from taking all the weight); the estimate
/// is then locate_gamma_min's: the same 1/sem^2-weighted parabola in ln Gamma
/// around the lowest mean, or "grid".
///
/// Uncertainty: a bootstrap of `replicates` replicates with a fixed seed. In each,
/// a point with M_k >= 2 replicas gets the mean of M_k replica means drawn from
/// its own with replacement (nonparametric: the spread of the levels between
/// depositions, whatever its shape); a point with one replica gets
/// N(mean, sem_within) (today's parametric bootstrap; with one replica at every
/// point the value and uncertainty are exactly locate_gamma_min's); a point with
/// one replica and no sem is held at its mean. The parabola is refitted on the
/// same points with the same weights; uncertainty = half the central 68% range of
/// the minima of the replicates whose parabola opens upwards, NaN if a fitted
/// point has no spread or fewer than 2 replicates gave a minimum. Note that the
/// bootstrap variance of a mean of M values is (M - 1) / M times the usual
/// sem^2, so with M = 4 replicas the uncertainty is about 13% low.
///
/// interior_fraction: the fraction of the replicates in which the whole procedure
/// finds an interior minimum, i.e. the replicate's own lowest point is neither
/// end of the Gamma range and the parabola fitted around it opens upwards. It is
/// computed also when the estimate itself is "grid": near 1, the data have a
/// minimum inside the range; near 0, phi(Gamma) is monotonic over it as far as
/// the replicas can tell. It is 0 with fewer than 3 points and NaN if no
/// bootstrap was run (replicates < 2).
struct GammaMinReplicas {
    GammaMin estimate;               ///< value, uncertainty, method, nearest_point (index into gamma), points_used
    double interior_fraction = 0.0;  ///< see above
    int32_t replicates_used = 0;     ///< replicates whose refitted parabola gave a minimum
    /// "replicas" (every point has M_k >= 2), "within_chain" (every point M_k = 1), "mixed", "none"
    std::string bootstrap;
};
/// Throws InvalidParameter if the sizes of gamma and phi_replicas differ, a Gamma
/// is not finite and > 0, or half_window < 1 or replicates < 0.
GammaMinReplicas locate_gamma_min_from_replicas(const std::vector<double>& gamma,
                                                const std::vector<std::vector<SeriesSummary>>& phi_replicas,
                                                int32_t half_window = 2, int32_t replicates = 1000,
                                                uint64_t seed = 1);

/// Gamma_min from the points' replica means of phi (locate_gamma_min_from_replicas).
GammaMinReplicas locate_gamma_min_of(const std::vector<PointResult>& points);

/// The analysis parameters the figures and claims depend on (analysis.json "parameters").
nlohmann::json to_json(const PointAnalysisDef& def);

/// The whole analysis.json document.
nlohmann::json analysis_json(const std::vector<PointResult>& points);

/// The figure tables, by file name (fig1_snapshot_grains.csv, fig1_snapshot_arches.csv,
/// fig2_phi_arches.csv, fig2c_arch_sizes.csv, fig3a_fn_vs_depth.csv, fig3b_fn_pdf.csv,
/// fig4_msc_forces.csv, fig5_force_pdfs.csv, fig6_stress_means.csv, fig7_stress_pdfs.csv,
/// tail_fits.csv, wall_loads.csv, bounds.csv (fabric and shear per packing) and tap_series.csv
/// (every replica's per-tap series)): each one's CSV text, header first, values with 10
/// significant digits.
std::map<std::string, std::string> figure_tables(const std::vector<PointResult>& points);

/// The whole analysis as files, in the order they are to be renamed into place:
/// analysis.json (analysis_json, indented by 2, with a final newline) first, so
/// that its presence means every table is there, then figure_tables() in name
/// order. arches/analysis_files.h writes them.
std::vector<std::pair<std::string, std::string>> analysis_files(const std::vector<PointResult>& points);

}  // namespace arches
