// A sweep over Gamma points and their replicas: the run directory, workers,
// checkpoints, resume, progress and summary.json (layout in docs/outputs.md).
//
// The unit of work is a chain (arches/chain.h): replica r of Gamma point k.
// Chains that start from a fresh deposition are independent and run on `jobs`
// worker threads; each chain's results depend only on its own inputs, so they
// are identical for any jobs, shard or assignment. With start = "previous",
// chain (k, r) continues the pile of chain (k - 1, r): the replica sequences
// are then the units (they run in parallel, each one point after another).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "arches/chain.h"
#include "arches/scenario.h"
#include "arches/shard.h"
#include "arches/tapping.h"

namespace arches {

struct RunOptions {
    std::string out_dir;
    int jobs = 1;             ///< worker threads for independent chains
    bool resume = false;      ///< continue the run in out_dir
    /// With resume: the scenario may raise /protocol/taps_record, and every chain
    /// continues to the new count (arches/run_extension.h).
    bool extend = false;
    /// With resume: continue a run whose recorded physics fingerprint
    /// (arches/physics_fingerprint.h) differs from this build's; the new one is recorded.
    bool allow_other_physics = false;
    bool quiet = false;       ///< no progress on stderr
    double progress_interval = 2.0;  ///< seconds between progress lines [s]
    /// Run only the units u with u % shard.count == shard.index (arches/shard.h):
    /// chains c = r P + k for fresh starts, replica sequences r for start =
    /// "previous". Recorded in summary.json.
    Shard shard;
    /// Creates the analysis hook of a chain (may return nullptr). Called once per
    /// chain, from that chain's worker thread.
    std::function<std::unique_ptr<RecordedTapObserver>(const ChainId& chain)> observer_factory;
    /// Dynamic assignment instead of `shard` (apps/arches_mpi): when set, the
    /// workers run the chains whose indices next_chain(c) hands out (it returns
    /// false when none is left; calls are serialised by the sweep) and every chain
    /// never handed out is recorded as "other shard", so the directory merges like
    /// a shard's. Refused for start = "previous".
    std::function<bool(size_t& chain)> next_chain;
    /// With next_chain: what summary.json records as "shard" (e.g. "mpi rank 1 of
    /// 2") and what a resume of the directory must give again.
    std::string assignment;
    /// Set asynchronously (e.g. by a SIGINT/SIGTERM handler) to the signal number:
    /// every chain finishes its current equilibrium check, writes a checkpoint and
    /// stops; run_sweep then marks the run "interrupted" and throws RunInterrupted.
    const std::atomic<int>* interrupt = nullptr;
    /// Called after every chain is done and before the run is marked complete,
    /// with the run directory (writes analysis.json); an exception from it marks
    /// the run failed and is rethrown as a RunError.
    std::function<void(const std::string& dir)> on_complete;
};

/// The run failed in a way the user must see (bad --out, fault, mismatch).
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The run stopped on RunOptions::interrupt; every chain has a checkpoint and
/// `arches run ... --resume` continues it exactly.
class RunInterrupted : public RunError {
public:
    RunInterrupted(const std::string& what, int signal) : RunError(what), signal_(signal) {}
    int signal() const { return signal_; }

private:
    int signal_;
};

/// Runs (or continues) the sweep; throws RunError. On a SimulationFault the
/// affected chain keeps its last good checkpoint and summary.json says "failed".
void run_sweep(const Scenario& scenario, const RunOptions& options);

}  // namespace arches
