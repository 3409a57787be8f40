// A JSON file that must hold an object (a run directory's summary.json,
// scenario.resolved.json, chain.json), read with an error that names the file and
// what it should have been.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace arches {

/// `path` parsed as a JSON object. Throws std::runtime_error
/// "PATH: cannot be read; expected WHAT" when it cannot be opened, and
/// "PATH: not a JSON object; expected WHAT" when it is malformed or not an object.
nlohmann::json read_json_object(const std::string& path, const std::string& what);

}  // namespace arches
