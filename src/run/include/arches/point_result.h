// The protocol's results files (docs/outputs.md): chain.json, the result of one
// finished chain, and point.json, the replicas of a Gamma point pooled. Both
// come from the chains' per-tap records (TapRecord) alone, so `arches run`, a
// resumed run and `arches merge` (which reads the records from the chains'
// checkpoints) write the same bytes.
//
// Pooling: each per-tap quantity (phi, the mean coordination, psi6) is
// summarised per replica (mean and its autocorrelation-corrected standard
// error, arches/tap_series.h), then across replicas
// (arches/replica_statistics.h: the spread of the replica means gives the
// error; one replica gives only a lower bound). The point is steady when the
// rank-normalised split-R-hat of phi over the replicas is below
// /convergence/max_rhat and the replica-averaged phi series passes the drift
// test (arches/steady_state.h) at /convergence/max_drift_sigma. The analysis
// (analysis.json) repeats the R-hat test on more quantities (the in-arch
// fraction needs the arches).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arches/chain.h"
#include "arches/scenario.h"
#include "arches/tapping.h"

namespace arches {

/// chain.json of chain `id` from all its settled taps (tap 0 included if any).
nlohmann::json chain_result(const Scenario& sc, const ChainId& id, const std::vector<TapRecord>& records);

/// point.json of point `point` from the records of each of its replicas, in replica order.
nlohmann::json pooled_point_result(const Scenario& sc, size_t point,
                                   const std::vector<std::vector<TapRecord>>& replicas);

/// Why a finished chain is not a result, or "" if it is: every one of its
/// recorded taps hit the settling cap, so none of its configurations is
/// certified static (whether its deposition or discarded taps settled or not).
std::string every_tap_capped(const Scenario& sc, const std::vector<TapRecord>& records);

}  // namespace arches
