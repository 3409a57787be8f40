// The analysis step of a merge (`arches merge`, `arches_mpi`): a merged run
// directory gets analysis.json and the figure CSVs recomputed from its saved
// configurations, which gives the same bytes as the analysis a single-process
// `arches run` writes as it goes (docs/scale_out.md).
#pragma once

#include <string>

#include "arches/point_analysis.h"

namespace arches {

/// Writes analysis.json and the figure CSVs into `run_dir` (typically the
/// staging directory of merge_runs, arches/run_merge.h) from its
/// point_*/configurations.bin. If the run saved no configurations
/// (output.configurations = false in scenario.resolved.json) nothing can be
/// recomputed: prints a warning prefixed by `program` and writes nothing.
void write_merged_analysis(const std::string& run_dir, const PointAnalysisDef& def, const std::string& program);

}  // namespace arches
