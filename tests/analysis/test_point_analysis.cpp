// One Gamma point's measurements, the run-level report and Gamma_min.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "arches/analysis_report.h"
#include "arches/errors.h"
#include "arches/packing_fraction.h"
#include "arches/point_analysis.h"
#include "arches/run_analysis.h"
#include "arches/stress.h"
#include "hand_made_configuration.h"

namespace arches {
namespace {

using test::HandMadeConfiguration;
using test::polar;

// Rows of touching disks, spacing sqrt(3)/2, 8 disks per row in a box 8 wide,
// alternate rows offset by d/2 (phi only integrates over z, so a row of 8
// disks in width 8 is exact even where the offset row meets the wall).
Configuration hexagonal(int rows) {
    HandMadeConfiguration h(8.0);
    for (int r = 0; r < rows; ++r)
        for (int k = 0; k < 8; ++k) h.grain(0.5 + k + 0.5 * (r % 2), 0.5 + r * std::sqrt(3.0) / 2.0);
    return h.get();
}

TEST(PackingFraction, HexagonalPackingWithClippedSlab) {
    // 21 rows: H = 1 + 20 s, centre of mass on row 10. A slab of 9 row spacings
    // has its edges half-way between rows, cutting four rows of disks; the
    // clipped areas add up exactly (the band covers whole lattice periods), so
    // phi = pi / (2 sqrt 3) to round-off.
    const Configuration c = hexagonal(21);
    const double s = std::sqrt(3.0) / 2.0;
    PackingFractionDef def;
    def.slab_fraction = 9.0 * s / (1.0 + 20.0 * s);
    const PackingFraction p = measure_packing_fraction(c, def);
    EXPECT_NEAR(p.slab_top - p.slab_bottom, 9.0 * s, 1e-12);
    EXPECT_NEAR(p.phi, M_PI / (2.0 * std::sqrt(3.0)), 1e-12);
    // With the paper's 50% slab the edges cut the rows elsewhere; a partial
    // lattice period shifts phi by at most (max - min row density) * s / slab = a few %.
    EXPECT_NEAR(measure_packing_fraction(c).phi, M_PI / (2.0 * std::sqrt(3.0)), 0.05);
    // Half a disk cut through its centre.
    EXPECT_NEAR(disk_area_in_band(0.0, 0.5, 0.0, 10.0), M_PI / 8.0, 1e-14);
}

Configuration bridge(double msc_force, double other_force) {
    return test::bridge_over_gap(msc_force, other_force).get();
}

PointAnalysisDef whole_pile_slab() {
    PointAnalysisDef def;
    def.slab_depth = 0.0;
    def.slab_width = 100.0;          // every contact and grain is "in the slab"
    def.tail.bootstrap_replicates = 0;
    return def;
}

TEST(PointAnalysis, ArchSizesAndMscForces) {
    PointAnalysis point(3.0, whole_pile_slab());
    point.add(bridge(2.0, 1.0));
    point.add(bridge(4.0, 1.0));
    const PointResult r = point.summarize();
    EXPECT_EQ(r.taps, 2);
    // Units: two single grains and one arch of 3 per tap -> n(1) = 2/3, n(3) = 1/3;
    // grains: 2/5 in no arch, 3/5 in arches of size 3.
    EXPECT_NEAR(r.arch_size_distribution.at(1), 2.0 / 3.0, 1e-15);
    EXPECT_NEAR(r.arch_size_distribution.at(3), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(r.grain_fraction_by_size.at(1), 0.4, 1e-15);
    EXPECT_NEAR(r.in_arch_fraction.mean, 0.6, 1e-15);
    EXPECT_EQ(r.largest_arch, 3);
    // MSC forces: 2, 2 then 4, 4 -> 3 mg; non-MSC grain-grain: 1 mg; |F_t| 0.5 vs 0.25.
    EXPECT_NEAR(r.msc_fn.mean, 3.0, 1e-12);
    EXPECT_NEAR(r.non_msc_fn.mean, 1.0, 1e-12);
    EXPECT_NEAR(r.msc_ft.mean, 0.5, 1e-12);
    EXPECT_NEAR(r.non_msc_ft.mean, 0.25, 1e-12);
    EXPECT_NEAR(r.all_fn.mean, 2.0, 1e-12);  // floor contacts are not in the force statistics
    // Only the MSC forces differ between the taps: sem of the pooled MSC mean over 2 taps
    // is |4 - 2| / 2 = 1 (tau_int = 1/2 for two values).
    EXPECT_NEAR(r.msc_fn.sem, 1.0, 1e-12);
    EXPECT_NEAR(r.non_msc_fn.sem, 0.0, 1e-12);
    // Stress: in-arch grains carry the MSC forces; every trace is positive.
    EXPECT_GT(r.in_arch_trace.mean, 0.0);
    EXPECT_GT(r.out_arch_trace.mean, 0.0);
    EXPECT_EQ(r.snapshot.segments.size(), 2u);
    EXPECT_EQ(r.snapshot.grains.size(), 5u);
}

TEST(PointAnalysis, MemoryHeldDoesNotGrowWithTheTaps) {
    // The same two configurations over and over: every series and histogram has its final
    // shape after the first taps. 320 and 5120 taps end with the same block layout of the
    // samples (40 blocks of 8 and of 128 taps), so the bytes held must be equal; keeping raw
    // samples and per-tap series would have grown 16-fold. Beyond series_capacity = 1024 taps
    // the series are block sums, and the pooled means stay exact.
    auto run = [](int taps) {
        auto point = std::make_unique<PointAnalysis>(3.0, whole_pile_slab());
        const Configuration a = bridge(2.0, 1.0), b = bridge(4.0, 1.0);
        for (int t = 0; t < taps; ++t) point->add(t % 2 ? b : a);
        return point;
    };
    const auto few = run(320), many = run(5120);
    EXPECT_EQ(many->memory_bytes(), few->memory_bytes());
    const PointResult r = many->summarize();
    EXPECT_EQ(r.taps, 5120);
    EXPECT_NEAR(r.msc_fn.mean, 3.0, 1e-12);
    EXPECT_NEAR(r.in_arch_fraction.mean, 0.6, 1e-12);
    EXPECT_NEAR(r.pdf_units.at("msc_fn"), 3.0, 1e-12);
    EXPECT_EQ(r.fn_vs_depth.size(), few->summarize().fn_vs_depth.size());
}

TEST(PointAnalysis, ShearOverTraceOfTheWholePileAndOfTheSlab) {
    // With a friction force on the bridge the stresses have a shear part. The
    // whole-pile ratio is sum sigma_xz / sum Tr sigma over every grain, by hand
    // from grain_stresses; a slab that holds every grain gives the same number,
    // a slab that holds none gives no value (NaN mean).
    Configuration c = test::bridge_over_gap(2.0, 1.0).get();
    for (ContactState& k : c.contacts) k.tangential_force = 0.3;
    double sxz = 0.0, trace = 0.0;
    for (const StressTensor& s : grain_stresses(c)) {
        sxz += s.shear();
        trace += s.trace();
    }
    ASSERT_GT(std::fabs(sxz), 1e-6);
    PointAnalysis whole(3.0, whole_pile_slab());
    whole.add(c);
    const PointResult r = whole.summarize();
    EXPECT_NEAR(r.measures.at("sxz_over_trace_pile").mean, sxz / trace, 1e-14);
    EXPECT_NEAR(r.sxz_over_trace.mean, sxz / trace, 1e-14);
    PointAnalysisDef far = whole_pile_slab();
    far.slab_depth = 1000.0;
    far.slab_width = 1.0;
    PointAnalysis none(3.0, far);
    none.add(c);
    const PointResult q = none.summarize();
    EXPECT_NEAR(q.measures.at("sxz_over_trace_pile").mean, sxz / trace, 1e-14);
    EXPECT_TRUE(std::isnan(q.sxz_over_trace.mean));
}

TEST(PointAnalysis, SkipTapsLeavesOutTheFirstRecordedTaps) {
    PointAnalysisDef def = whole_pile_slab();
    def.skip_taps = 2;
    PointAnalysis p(3.0, def);
    for (int t = 0; t < 5; ++t) p.add(bridge(t < 2 ? 100.0 : 2.0, 1.0), 11 + t);
    const PointResult r = p.summarize();
    EXPECT_EQ(p.skipped(), 2);
    EXPECT_EQ(r.taps, 3);
    EXPECT_EQ(r.per_replica.at(0).first_tap, 13);
    EXPECT_NEAR(r.msc_fn.mean, 2.0, 1e-12);  // the two strong taps are not in it
}

// The analysis as files (arches/analysis_files.h writes them: tests/io/test_analysis_files.cpp).
TEST(PointAnalysis, AnalysisFilesHoldTheJsonAndEveryTable) {
    std::vector<PointResult> points;
    for (double g : {2.0, 4.0}) {
        PointAnalysis p(g, whole_pile_slab());
        p.add(bridge(2.0, 1.0), 501);
        points.push_back(p.summarize());
    }
    const std::vector<std::pair<std::string, std::string>> files = analysis_files(points);
    ASSERT_FALSE(files.empty());
    ASSERT_EQ(files.front().first, "analysis.json");  // renamed first: its presence means all are there
    const nlohmann::json j = nlohmann::json::parse(files.front().second);
    ASSERT_EQ(j["points"].size(), 2u);
    const auto& p0 = j["points"][0];
    EXPECT_DOUBLE_EQ(p0["gamma"].get<double>(), 2.0);
    EXPECT_NEAR(p0["in_arch_fraction"]["mean"].get<double>(), 0.6, 1e-12);
    EXPECT_NEAR(p0["arch_size_distribution"]["3"].get<double>(), 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(p0["msc_fn_mean"].get<double>(), 2.0, 1e-12);
    for (const char* key : {"phi", "non_msc_fn_mean", "msc_ft_mean", "non_msc_ft_mean", "in_arch_trace_mean",
                            "out_arch_trace_mean", "in_arch_dev_mean", "out_arch_dev_mean", "sxz_over_trace",
                            "fabric_deviator_fraction", "tail_fits"})
        EXPECT_TRUE(p0.contains(key)) << key;
    EXPECT_TRUE(j["gamma_min"].contains("value"));
    EXPECT_TRUE(j["gamma_min"].contains("uncertainty"));
    EXPECT_EQ(p0["snapshot_tap"].get<int>(), 501);
    for (const char* f : {"fig1_snapshot_grains.csv", "fig1_snapshot_arches.csv", "fig2_phi_arches.csv",
                          "fig2c_arch_sizes.csv", "fig3a_fn_vs_depth.csv", "fig3b_fn_pdf.csv", "fig4_msc_forces.csv",
                          "fig5_force_pdfs.csv", "fig6_stress_means.csv", "fig7_stress_pdfs.csv", "tail_fits.csv"})
        EXPECT_TRUE(std::any_of(files.begin(), files.end(), [&](const auto& file) { return file.first == f; })) << f;
}

TEST(RunAnalysis, ChainObserversFeedTheirOwnChain) {
    RunAnalysis run({2.0, 5.0, 9.0}, 2, whole_pile_slab());
    auto second = run.chain_observer({1, 0});
    second->on_recorded_tap({1, 0}, 12, bridge(2.0, 1.0));
    second->on_recorded_tap({1, 0}, 13, bridge(4.0, 1.0));
    EXPECT_THROW(second->on_recorded_tap({0, 0}, 14, bridge(4.0, 1.0)), InvalidParameter);  // not its chain
    EXPECT_THROW(second->on_recorded_tap({1, 1}, 14, bridge(4.0, 1.0)), InvalidParameter);  // not its replica
    EXPECT_THROW(run.chain_observer({3, 0}), InvalidParameter);
    EXPECT_THROW(run.chain_observer({0, 2}), InvalidParameter);
    const std::vector<PointResult> results = run.summarize();  // points without taps are left out
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].gamma, 5.0);
    EXPECT_EQ(results[0].taps, 2);
    EXPECT_EQ(results[0].replicas, 1);  // replica 1 of point 1 has no tap
    EXPECT_NEAR(results[0].msc_fn.mean, 3.0, 1e-12);
    // The second replica pools with the first: the mean of the two replica means.
    auto other = run.chain_observer({1, 1});
    for (int t = 0; t < 2; ++t) other->on_recorded_tap({1, 1}, 12 + t, bridge(6.0, 1.0));
    const PointResult pooled = run.summarize().at(0);
    EXPECT_EQ(pooled.replicas, 2);
    EXPECT_EQ(pooled.taps, 4);
    EXPECT_NEAR(pooled.msc_fn.mean, 0.5 * (3.0 + 6.0), 1e-12);
    ASSERT_EQ(pooled.msc_fn.replicas.means.size(), 2u);
    EXPECT_NEAR(pooled.msc_fn.replicas.means[1], 6.0, 1e-12);
    EXPECT_FALSE(pooled.msc_fn.replicas.sem_is_lower_bound);
}

TEST(GammaMin, ParabolaAroundTheMinimum) {
    // phi = 0.8 + 0.01 (ln G - ln 5)^2 sampled on a grid that does not contain 5,
    // sems 1e-4: the parabola in ln Gamma is exact, so Gamma_min = 5 to round-off;
    // the bootstrap spread of the vertex is ~ sem / (curvature * spacing) ~ 1%.
    std::vector<PointResult> points;
    for (double g : {1.5, 2.5, 3.5, 4.5, 6.0, 8.0, 11.0}) {
        PointResult p;
        p.gamma = g;
        p.phi.mean = 0.8 + 0.01 * std::pow(std::log(g) - std::log(5.0), 2);
        p.phi.sem = 1e-4;
        points.push_back(p);
    }
    const GammaMin m = locate_gamma_min(points);
    EXPECT_EQ(m.method, "parabola_ln_gamma");
    EXPECT_NEAR(m.value, 5.0, 1e-9);
    EXPECT_GT(m.uncertainty, 0.0);
    EXPECT_LT(m.uncertainty, 0.5);
    EXPECT_EQ(m.points_used, 5);
    EXPECT_EQ(points[static_cast<size_t>(m.nearest_point)].gamma, 4.5);
    // A minimum at the edge of the range is reported as the grid point.
    points.erase(points.begin() + 3, points.end());
    const GammaMin edge = locate_gamma_min(points);
    EXPECT_EQ(edge.method, "grid");
    EXPECT_DOUBLE_EQ(edge.value, 3.5);
    EXPECT_DOUBLE_EQ(edge.uncertainty, 0.5);
}

}  // namespace
}  // namespace arches

namespace arches {
namespace {

TEST(PointAnalysis, APolydispersePileIsMeasuredPerSpecies) {
    // The small-large-small arch between walls (tests/analysis/test_arches.cpp) on
    // a floor grain of each size that stays out of it: every arch grain is in the
    // arch, the two floor grains are not, so each species has half its grains in arches.
    test::HandMadeConfiguration h(3.4);
    const int a = h.grain(0.5, 4.0, 1.0), b = h.grain(1.7, 4.0, 1.4), c = h.grain(2.9, 4.0, 1.0);
    const int s = h.grain(0.5, 0.5, 1.0), l = h.grain(2.7, 0.7, 1.4);
    h.contact(a, kLeftWall, 0);
    h.contact(c, kRightWall, 1);
    h.contact(a, b, 2);
    h.contact(b, c, 3);
    h.contact(s, kFloor, 4);
    h.contact(l, kFloor, 5);
    PointAnalysis p(3.0, whole_pile_slab());
    p.add(h.get());
    const PointResult r = p.summarize();
    // Large: b in the arch, l not (1 / 2); small: a and c in, s not (2 / 3).
    EXPECT_NEAR(r.measures.at("in_arch_fraction_large").mean, 0.5, 1e-12);
    EXPECT_NEAR(r.measures.at("in_arch_fraction_small").mean, 2.0 / 3.0, 1e-12);
    EXPECT_TRUE(r.measures.count("mixing_index"));
    // The two grain-grain contacts are small-large: only that species has an F_n PDF.
    EXPECT_TRUE(r.force_pdfs.count("fn_small_large"));
    EXPECT_FALSE(r.force_pdfs.count("fn_small_small"));
    EXPECT_FALSE(r.force_pdfs.count("fn_large_large"));
    auto has_species_file = [](const PointResult& q) {
        for (const auto& [name, bytes] : analysis_files({q}))
            if (name == "fn_pdfs_by_species.csv") return bytes.find("fn_small_large") != std::string::npos;
        return false;
    };
    EXPECT_TRUE(has_species_file(r));
    // A monodisperse pile has no species measures: its analysis.json keeps its keys.
    PointAnalysis mono(3.0, whole_pile_slab());
    mono.add(bridge(2.0, 1.0));
    EXPECT_FALSE(mono.summarize().measures.count("in_arch_fraction_large"));
    EXPECT_FALSE(mono.summarize().force_pdfs.count("fn_small_large"));
    EXPECT_FALSE(has_species_file(mono.summarize()));
}

}  // namespace
}  // namespace arches
