#pragma once
// `arches run SCENARIO --out DIR --resume --extend`: a run whose scenario raised
// /protocol/taps_record continues every chain to the new count, and each chain
// ends exactly as one planned that long from the start (the same taps.csv,
// configurations and analysis, byte for byte). The study's use: chains whose
// points are not yet steady get more taps without being run again.
//
// Only taps_record may change, only upwards, and only for independent chains
// (/protocol/start "fresh"): a "previous" chain starts from the end of the point
// before, which an extension would move. DIR/extensions.json lists every
// extension (the scenario before it, its hash, the counts), so that the chains'
// checkpoints written before it are still recognised. Layout: docs/outputs.md.
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "arches/scenario.h"

namespace arches {

/// The file in a run directory that records its extensions.
inline constexpr const char* kExtensionsName = "extensions.json";

/// How the scenario given to a resume differs from the one the run holds.
struct ExtensionPlan {
    bool extends = false;           ///< taps_record grew: the run is to be extended
    int32_t taps_record_before = 0;  ///< [taps]
    int32_t taps_record_after = 0;   ///< [taps]
    std::string hash_before;        ///< the scenario hash the run's checkpoints carry
};

/// Compares the run's resolved scenario `was` (read from DIR/scenario.resolved.json)
/// with `now`. Equal: nothing to extend. Different only in a larger
/// /protocol/taps_record, with `allowed` (--extend) and start "fresh": the plan.
/// Anything else throws RunError naming the directory, the key, both values and
/// what --extend accepts.
ExtensionPlan plan_extension(const std::string& dir, const nlohmann::json& was, const Scenario& now, bool allowed);

/// Appends the plan to DIR/extensions.json (atomically) and removes the
/// per-chain and per-point results (chain.json, point.json), which the longer
/// chains will write again; taps.csv, configurations and checkpoints are kept
/// and continued. Call before writing the new scenario.resolved.json.
void record_extension(const std::string& dir, const nlohmann::json& was, const ExtensionPlan& plan);

/// The scenario hashes of every extension DIR has had (empty without
/// extensions.json): a checkpoint carrying one of them belongs to this run.
std::set<std::string> earlier_scenario_hashes(const std::string& dir);

}  // namespace arches
