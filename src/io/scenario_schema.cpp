// The JSON Schema and the docs' key table, generated from the key table
// (scenario_keys.h): `arches validate --schema`, `arches validate --keys`.
#include <sstream>

#include "arches/scenario.h"
#include "scenario_keys.h"

namespace arches {

using nlohmann::json;
using detail::kInf;
using detail::Spec;
using detail::specs;

json scenario_schema() {
    json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                   {"title", "arches scenario"},
                   {"description", "Generated from the key table in src/io/scenario_keys.cpp (arches validate --schema)."},
                   {"type", "object"},
                   {"additionalProperties", false},
                   {"properties", json::object()}};
    for (const Spec& s : specs()) {
        const std::string& p = s.key.pointer;
        const size_t cut = p.rfind('/');
        // The objects on the way to the key, e.g. system, then size_distribution in it.
        json* parent = &schema;
        for (size_t at = 1; at < cut;) {
            const size_t next = p.find('/', at);
            json& g = (*parent)["properties"][p.substr(at, next - at)];
            if (g.is_null()) g = {{"type", "object"}, {"additionalProperties", false}, {"properties", json::object()}};
            parent = &g;
            at = next + 1;
        }
        json prop = {{"description", s.key.description + (s.key.unit == "-" ? "" : " [" + s.key.unit + "]")},
                     {"default", s.key.default_value}};
        auto bounds = [&](json& j) {
            if (s.lo > -kInf) j[s.lo_open ? "exclusiveMinimum" : "minimum"] = s.lo;
            if (s.hi < kInf) j[s.hi_open ? "exclusiveMaximum" : "maximum"] = s.hi;
        };
        if (s.key.type == "gamma") {
            json item = {{"type", "number"}};
            bounds(item);
            json range = {{"type", "object"},
                          {"additionalProperties", false},
                          {"required", {"from", "to"}},
                          {"properties", {{"from", item}, {"to", item},
                                          {"count", {{"type", "integer"}, {"minimum", 1}, {"maximum", 1000}}},
                                          {"step", {{"type", "number"}, {"exclusiveMinimum", 0}}}}},
                          {"oneOf", {{{"required", {"count"}}}, {{"required", {"step"}}}}}};
            prop["oneOf"] = {{{"type", "array"}, {"minItems", 1}, {"items", item}}, range};
        } else {
            prop["type"] = s.key.type;
            if (s.key.type == "number" || s.key.type == "integer") bounds(prop);
            if (!s.choices.empty()) prop["enum"] = s.choices;
        }
        (*parent)["properties"][p.substr(cut + 1)] = prop;
    }
    return schema;
}

std::string scenario_keys_markdown() {
    std::ostringstream os;
    os << "| key (JSON pointer) | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const ScenarioKey& k : scenario_keys())
        os << "| `" << k.pointer << "` | " << k.type << " | " << k.unit << " | `" << k.default_value.dump() << "` | "
           << k.range << " | " << k.description << " |\n";
    return os.str();
}

}  // namespace arches
