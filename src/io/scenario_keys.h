// The scenario's key table (internal to src/io): every key of a scenario file, its
// type, unit, default and allowed range, and the checks that apply it to a value.
// One table drives the parser (scenario.cpp), the schema and the docs' key table
// (scenario_schema.cpp) and scenario_keys().
#pragma once

#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <vector>

#include "arches/scenario.h"

namespace arches::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Spec {
    ScenarioKey key;
    double lo = -kInf, hi = kInf;
    bool lo_open = false, hi_open = false;
    std::vector<std::string> choices;
};

/// The table, in the order of the docs (docs/scenario.md).
const std::vector<Spec>& specs();

/// `v` checked against key `s` (type, range, choices, text limits) and normalised:
/// an integer-valued float becomes an integer, a Gamma range its list of values.
/// Throws ScenarioError naming `src` and the key's pointer.
nlohmann::json checked_value(const nlohmann::json& v, const Spec& s, const std::string& src);

/// Throws ScenarioError for the first member of `raw`, at any depth, that is not a
/// key of the table or an object on the way to one, naming the keys allowed there.
void reject_unknown_keys(const nlohmann::json& raw, const std::string& src);

// The scenario key of a parameter named by validate(): "protocol.frequency" ->
// "/protocol/frequency", "time_step" (a PileDef field) -> "/system/time_step"; ""
// if no key matches.
std::string pointer_of_parameter(const std::string& parameter);

}  // namespace arches::detail
