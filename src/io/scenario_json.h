// The JSON layer under the scenario reader (internal to src/io): a scenario file
// read within its size limit, a parser that enforces the parsing limits and names
// the JSON pointer of the value that breaks one, and short previews of values for
// the error messages. Nothing here knows the scenario's keys (scenario_keys.h).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace arches::detail {

// Parsing limits (docs/scenario.md, "Parsing limits"). Every one is far above what a
// scenario needs and bounds the memory, the time and the recursion that a bad file
// can cost.
constexpr size_t kMaxFileBytes = size_t{1} << 20;  // a scenario file: 1 MiB
constexpr int kMaxDepth = 64;                      // arrays and objects nested; a scenario needs 3
constexpr size_t kMaxKeyBytes = 256;               // an object member name; known keys are a few dozen

// JSON text that is not JSON (a syntax error, bytes after the document); the
// message says where. load_scenario reports it as "malformed JSON", apply_override
// takes such a value as a bare word.
class MalformedJson : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `text` shortened to about `keep` bytes for a message (the middle replaced by "...").
std::string shortened(const std::string& text, size_t keep = 60);

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string escape_pointer_token(const std::string& key);

/// `v` as compact JSON, cut to about 60 bytes ("..." at the cut) for a message.
std::string describe(const nlohmann::json& v);
/// "an integer", "a number", "a string", "an array", ... for a message.
std::string type_name(const nlohmann::json& v);

// Parses one JSON text within the limits; throws ScenarioError (a limit) or
// MalformedJson (not JSON). `base` and `base_depth` place the text inside a
// document (a --set value at its key).
nlohmann::json read_json(const std::string& text, const std::string& source, const std::string& base = "",
                         int base_depth = 0);

// The whole file, at most kMaxFileBytes, read before parsing (so the checks do not
// depend on how a stream delivers bytes, and /dev/zero is refused, not read for ever).
std::string read_scenario_file(const std::string& path);

}  // namespace arches::detail
