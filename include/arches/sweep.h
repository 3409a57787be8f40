// A sweep over Gamma points: the run directory, per-point workers, checkpoints,
// resume, progress and summary.json (layout in docs/outputs.md).
//
// Points that start from a fresh deposition are independent and run on
// `jobs` worker threads; each point's results depend only on its own inputs, so
// they are identical for any jobs. Points that start from the previous point's
// pile run one after another.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "arches/scenario.h"
#include "arches/shard.h"
#include "arches/tapping.h"

namespace arches {

struct RunOptions {
    std::string out_dir;
    int jobs = 1;             ///< worker threads for independent points
    bool resume = false;      ///< continue the run in out_dir
    bool quiet = false;       ///< no progress on stderr
    double progress_interval = 2.0;  ///< seconds between progress lines [s]
    /// Run only the points k with k % shard.count == shard.index (arches/shard.h);
    /// refused for start = "previous" unless whole. Recorded in summary.json.
    Shard shard;
    /// Creates the analysis hook of point k (may return nullptr). Called once per
    /// point, from that point's worker thread.
    std::function<std::unique_ptr<RecordedTapObserver>(int point)> observer_factory;
    /// Dynamic assignment instead of `shard` (apps/arches_mpi): when set, the
    /// workers run the points that next_point(k) hands out (it returns false when
    /// none is left; calls are serialised by the sweep) and every point never
    /// handed out is recorded as "other shard", so the directory merges like a
    /// shard's. Refused for start = "previous".
    std::function<bool(size_t& point)> next_point;
    /// With next_point: what summary.json records as "shard" (e.g. "mpi rank 1 of
    /// 2") and what a resume of the directory must give again.
    std::string assignment;
};

/// The directory of sweep point k inside a run directory ("point_007").
std::string point_directory_name(size_t point);

/// The run failed in a way the user must see (bad --out, fault, mismatch).
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Runs (or continues) the sweep; throws RunError. On a SimulationFault the
/// affected point keeps its last good checkpoint and summary.json says "failed".
void run_sweep(const Scenario& scenario, const RunOptions& options);

}  // namespace arches
