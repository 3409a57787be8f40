// The analysis written into a directory (arches/analysis_files.h): analysis.json
// and every figure table, exactly the bytes analysis_files() holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "arches/analysis_files.h"
#include "arches/analysis_report.h"
#include "arches/point_analysis.h"
#include "hand_made_configuration.h"

namespace arches {
namespace {

std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(AnalysisFiles, WriteAnalysisPutsEveryFileInTheDirectory) {
    PointAnalysisDef def;
    def.slab_depth = 0.0;
    def.slab_width = 100.0;  // every contact and grain is "in the slab"
    def.tail.bootstrap_replicates = 0;
    std::vector<PointResult> points;
    for (double g : {2.0, 4.0}) {
        PointAnalysis p(g, def);
        p.add(test::bridge_over_gap(2.0, 1.0).get(), 501);
        points.push_back(p.summarize());
    }
    const auto dir = std::filesystem::temp_directory_path() / "arches_test_analysis_files";
    std::filesystem::remove_all(dir);
    write_analysis(dir.string(), points);
    const auto files = analysis_files(points);
    size_t written = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        (void)entry;
        ++written;
    }
    EXPECT_EQ(written, files.size());  // nothing else, no temporary left
    for (const auto& [name, text] : files) EXPECT_EQ(read_file(dir / name), text) << name;
    std::filesystem::remove_all(dir);
    write_figure_csvs(dir.string(), points);
    EXPECT_FALSE(std::filesystem::exists(dir / "analysis.json"));
    for (const auto& [name, text] : figure_tables(points)) EXPECT_EQ(read_file(dir / name), text) << name;
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace arches
