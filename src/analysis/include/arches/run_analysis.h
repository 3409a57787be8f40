// The analysis of a whole sweep, pluggable into the tapping protocol as its
// RecordedTapObserver (arches/tapping.h) and usable offline: one PointAnalysis
// per chain (Gamma point k, replica r; arches/chain.h), fed every recorded
// static configuration of that chain, and per point the replicas pooled
// (PointAnalysis::pool: errors from the spread between replicas, R-hat).
//
//   arches::RunAnalysis analysis(gammas, replicas);   // online, or offline:
//   analysis.on_recorded_tap({k, r}, tap, configuration);
//   write_analysis(dir, analysis.summarize());         // analysis.json + figure CSVs (io)
//
// With worker threads (arches/sweep.h: one observer per chain, created and fed
// on that chain's thread), chain_observer(c) gives chain c its own forwarding
// observer; chains never share state, so no locking is needed, and pooling
// reads the chains in replica order, so the result is the same for any jobs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "arches/chain.h"
#include "arches/point_analysis.h"
#include "arches/tapping.h"

namespace arches {

class RunAnalysis : public RecordedTapObserver {
public:
    /// gammas[k] of point k; `replicas` chains per point.
    explicit RunAnalysis(std::vector<double> gammas, int32_t replicas = 1, const PointAnalysisDef& def = {});
    /// Throws InvalidParameter if `chain` is not a chain of the sweep.
    void on_recorded_tap(const ChainId& chain, int tap, const Configuration& config) override;
    /// An observer that feeds `chain` only (for RunOptions::observer_factory).
    std::unique_ptr<RecordedTapObserver> chain_observer(const ChainId& chain);
    const PointAnalysis& chain(const ChainId& chain) const;
    size_t points() const { return chains_.size(); }
    int32_t replicas() const { return replicas_; }
    /// Pooled results of the points that have at least one recorded tap (their
    /// replicas with taps pooled, in replica order).
    std::vector<PointResult> summarize() const;

private:
    PointAnalysis& at(const ChainId& chain);
    int32_t replicas_;
    std::vector<std::vector<PointAnalysis>> chains_;  // [point][replica]
};

}  // namespace arches
