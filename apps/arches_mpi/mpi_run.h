// `arches_mpi run`: one sweep over all MPI ranks. Every rank runs sweep points
// into its own rank directory (rank_directories.h), taking the next free point
// from rank 0 whenever it finishes one (point_dispatch.h); when every rank is
// done, rank 0 merges the rank directories into --out with merge_runs, as
// `arches merge` does.
#pragma once

#include <string>
#include <vector>

#include "arches/point_analysis.h"

namespace arches::mpi {

struct MpiRunArgs {
    std::string scenario;           ///< scenario file (JSON)
    std::string out;                ///< merged run directory
    std::vector<std::string> sets;  ///< --set key=value overrides
    bool resume = false;            ///< continue OUT.ranks (or do nothing if OUT is finished)
    bool quiet = false;             ///< no progress on stderr
    bool no_analysis = false;       ///< no analysis.json / figure CSVs in OUT
    PointAnalysisDef analysis;      ///< analysis options, as `arches run`
};

/// Runs on every rank (collectively); returns the exit code, the same on every
/// rank: 0, 1 (run or merge failed), 2 (bad parameter).
int run_on_ranks(const MpiRunArgs& args);

}  // namespace arches::mpi
