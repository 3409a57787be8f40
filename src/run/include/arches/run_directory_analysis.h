// The analysis of a run directory from its saved configurations (`arches
// analyze`, `arches run` after a resume, `arches merge`): the files a sweep
// wrote (arches/sweep.h, layout in docs/outputs.md) read back into one
// RunAnalysis (arches/run_analysis.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "arches/point_analysis.h"

namespace arches {

/// Offline analysis of a run directory: reads its scenario.resolved.json (the
/// Gamma list, the replicas, /convergence) and every
/// point_*/replica_*/configurations.bin, checking each chain's frame count
/// against its chain.json (a missing or extra frame is an error naming the
/// file); chains without chain.json (unfinished) are analysed as far as they
/// got. `def.convergence` and `def.bond_order` are taken from the scenario. `progress` (may be
/// empty) is called after each chain with its directory and frame count.
std::vector<PointResult> analyze_run_directory(
    const std::string& dir, const PointAnalysisDef& def = {},
    const std::function<void(const std::string& chain_dir, int64_t frames)>& progress = {});

}  // namespace arches
