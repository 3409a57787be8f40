// Writing the analysis (arches/analysis_report.h computes it) into a run
// directory, all or nothing: every file goes to a temporary first and is then
// renamed into place, analysis.json first (write_files_atomically,
// arches/checkpoint.h), so a failure leaves no half-written table and names the
// file. The layout and every column: docs/outputs.md ("Analysis").
#pragma once

#include <string>
#include <vector>

#include "arches/point_analysis.h"

namespace arches {

/// Writes figure_tables(points) into `dir` (created if missing). Throws
/// std::runtime_error naming a file it cannot write.
void write_figure_csvs(const std::string& dir, const std::vector<PointResult>& points);

/// Writes analysis_files(points) (analysis.json and every figure table) into
/// `dir` (created if missing), all or nothing.
void write_analysis(const std::string& dir, const std::vector<PointResult>& points);

}  // namespace arches
