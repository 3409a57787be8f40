// Scenario files: the JSON description of a run (docs/scenario.md,
// scenarios/schema.json).
//
// Every key has a type, a unit, a default and an allowed range, all in one table
// (scenario_keys()). Unknown keys, wrong types and out-of-range values are
// ScenarioErrors that name the file and the JSON pointer of the offending value,
// e.g. "quick.json: /protocol/gamma/2: ...". --set overrides are applied to the
// raw JSON before validation, so they are checked exactly like file content.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arches/chain.h"
#include "arches/convergence.h"
#include "arches/tapping.h"

namespace arches {

class ScenarioError : public std::runtime_error {
public:
    /// The message is one line: control characters (a key or a --set value may hold
    /// a newline) are shown escaped, as \n or \u001b; pointer() is exact.
    ScenarioError(const std::string& source, const std::string& pointer, const std::string& problem)
        : std::runtime_error(one_line(source + ": " + (pointer.empty() ? std::string("/") : pointer) + ": " + problem)),
          pointer_(pointer) {}
    const std::string& pointer() const { return pointer_; }

private:
    static std::string one_line(const std::string& text) {
        std::string out;
        for (const char c : text) {
            const unsigned char u = static_cast<unsigned char>(c);
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else if (u < 0x20 || u == 0x7f) {
                const char* hex = "0123456789abcdef";
                out += "\\u00";
                out += hex[u >> 4];
                out += hex[u & 15];
            } else out += c;
        }
        return out;
    }
    std::string pointer_;
};

enum class StartMode { Fresh, Previous };

struct OutputDef {
    bool configurations = true;   ///< write every recorded static configuration
    std::string dump = "none";    ///< "none", "lammps" or "vtk" snapshots of recorded taps
    int32_t dump_every = 1;       ///< dump every k-th recorded tap [-]
    double checkpoint_interval = 120.0;  ///< wall-clock seconds between mid-settle checkpoints [s]
};

struct Scenario {
    std::string name;
    std::string description;
    PointDef point;               ///< everything but gamma (point.gamma unused)
    std::vector<double> gammas;   ///< the sweep, in order
    int32_t replicas = 1;         ///< M independent chains per Gamma point [-]
    StartMode start = StartMode::Fresh;
    ConvergenceDef convergence;   ///< when a point counts as steady
    OutputDef output;
    nlohmann::json resolved;      ///< every key with its value (defaults filled, gamma expanded)
    std::string source;           ///< file name used in error messages
    std::string start_source;     ///< the external start's file (/deposition/start = "file"), or ""
    uint64_t start_hash = 0;      ///< FNV-1a 64 of its bytes (part of hash())

    /// Number of chains, points x replicas.
    size_t chain_count() const { return gammas.size() * static_cast<size_t>(replicas); }
    /// PointDef of chain (k, r): Gamma_k, and a fresh deposition with seed
    /// deposition.seed + k + 2^32 r (distinct for every chain of a sweep; replica 0
    /// keeps the seed + k of a run without replicas).
    PointDef chain_def(const ChainId& chain) const;
    /// PointDef of replica 0 of point k.
    PointDef point_def(size_t k) const { return chain_def({k, 0}); }
    /// 64-bit FNV-1a hash of resolved.dump(2) (and of an external start's bytes), as 16 hex digits.
    std::string hash() const;
    /// The hash another resolved scenario would have with this one's start file
    /// (hash() == hash_of(resolved)): what a run extended from it recorded.
    std::string hash_of(const nlohmann::json& other_resolved) const;
};

/// One row of the key table.
struct ScenarioKey {
    std::string pointer;      ///< e.g. "/protocol/taps_record"
    std::string type;         ///< "number", "integer", "boolean", "string", "gamma"
    nlohmann::json default_value;
    std::string unit;         ///< "-" when dimensionless
    std::string range;        ///< human-readable allowed range
    std::string description;
};
const std::vector<ScenarioKey>& scenario_keys();

/// Parses and validates; `source` names the input in messages.
Scenario parse_scenario(const nlohmann::json& raw, const std::string& source);
/// Parses the text of a scenario file into raw JSON within the parsing limits of
/// docs/scenario.md (nesting depth, key length, number range, no bytes after the
/// document, no duplicate keys); malformed JSON and a broken limit are
/// ScenarioErrors naming `source` and the JSON pointer.
nlohmann::json parse_scenario_json(const std::string& text, const std::string& source);
/// Reads a file (missing, unreadable, larger than 1 MiB, malformed JSON ->
/// ScenarioError), parses it with parse_scenario_json and applies overrides
/// "key=value" (key dotted, a.b.c, or a JSON pointer /a/b/c; value is JSON, or a
/// bare string).
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
/// Applies one override to raw JSON (throws ScenarioError naming the override). The
/// value is parsed within the same limits, counted from the key's depth.
void apply_override(nlohmann::json& raw, const std::string& assignment);

/// The JSON Schema (draft 2020-12) generated from scenario_keys().
nlohmann::json scenario_schema();
/// A Markdown table of scenario_keys() for docs/scenario.md.
std::string scenario_keys_markdown();

}  // namespace arches
