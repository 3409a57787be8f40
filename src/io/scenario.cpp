// Scenario parsing and validation: a scenario file (or an in-process JSON value)
// with its --set overrides, checked key by key against the key table
// (scenario_keys.h) and read into a Scenario, with the checks that join keys.
#include "arches/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "arches/errors.h"
#include "arches/size_distribution.h"
#include "arches/start_configuration.h"
#include "arches/state_hash.h"

#include "scenario_json.h"
#include "scenario_keys.h"

namespace arches {

using nlohmann::json;
using namespace detail;  // the JSON layer and the key table (internal to src/io)

void load_external_start(Scenario& sc, const std::string& start, const std::string& file, int32_t tap);

namespace {

// /system/size_distribution of a resolved scenario into d.deposition, with the
// checks that join its keys: min <= max, and a smallest grain whose contact the
// time step still resolves (reported at the key that sets that grain's size).
void read_size_distribution(const json& resolved, const std::string& source, PointDef& d) {
    const json& z = resolved["system"]["size_distribution"];
    SizeDistributionDef& sizes = d.deposition.sizes;
    const std::string kind = z["kind"].get<std::string>();
    sizes.kind = kind == "bidisperse" ? SizeDistributionKind::Bidisperse
                 : kind == "uniform"  ? SizeDistributionKind::Uniform
                                      : SizeDistributionKind::Lognormal;
    sizes.ratio = z["ratio"].get<double>();
    sizes.fraction = z["fraction"].get<double>();
    sizes.min = z["min"].get<double>();
    sizes.max = z["max"].get<double>();
    sizes.sigma = z["sigma"].get<double>();
    sizes.cut = z["cut"].get<double>();
    d.deposition.mass_rule = z["mass"].get<std::string>() == "constant" ? MassRule::Constant : MassRule::Area;
    if (sizes.kind == SizeDistributionKind::Uniform && sizes.max < sizes.min)
        throw ScenarioError(source, "/system/size_distribution/max",
                            describe(z["max"]) + " is below /system/size_distribution/min = " + describe(z["min"]) +
                                ": expected max >= min [d]");
    const char* size_key = sizes.kind == SizeDistributionKind::Bidisperse ? "ratio"
                           : sizes.kind == SizeDistributionKind::Uniform  ? "min"
                                                                          : "sigma";
    const double smallest = smallest_relative_diameter(sizes);  // [d]
    const double lightest = d.deposition.mass_rule == MassRule::Area ? d.pile.grain_mass * smallest * smallest
                                                                     : d.pile.grain_mass;
    try {
        validate_time_step(d.pile, d.pile.grain_mass);
    } catch (const InvalidParameter&) {
        return;  // the time step fails for every grain: validate(PointDef) names /system/time_step
    }
    try {
        validate_time_step(d.pile, lightest);
    } catch (const InvalidParameter& ex) {
        throw ScenarioError(source, std::string("/system/size_distribution/") + size_key,
                            describe(z[size_key]) + " makes the smallest grain " +
                                format_value(smallest) + " d of mass " + format_value(lightest) +
                                " m, too light for /system/time_step: " + ex.what());
    }
}

}  // namespace

Scenario parse_scenario(const json& raw, const std::string& source) {
    reject_unknown_keys(raw, source);
    json resolved = json::object();
    for (const Spec& s : specs()) {
        const json::json_pointer p(s.key.pointer);
        resolved[p] = raw.contains(p) ? checked_value(raw[p], s, source) : checked_value(s.key.default_value, s, source);
    }
    // A monodisperse pile has no sizes to record: the resolved scenario (and so its
    // hash) is that of a scenario without the key.
    const json::json_pointer kind_key("/system/size_distribution/kind");
    const bool monodisperse = resolved[kind_key].get<std::string>() == "monodisperse";
    if (monodisperse) resolved["system"].erase("size_distribution");
    // Likewise the default trigonometry (std::sin and std::cos): a scenario that does not
    // choose the portable one keeps the hash it had before the key existed.
    const bool libm = resolved[json::json_pointer("/protocol/trigonometry")].get<std::string>() == "libm";
    if (libm) resolved["protocol"].erase("trigonometry");
    Scenario sc;
    sc.source = source;
    sc.resolved = resolved;
    auto num = [&](const char* p) { return resolved[json::json_pointer(p)].get<double>(); };
    auto intg = [&](const char* p) { return resolved[json::json_pointer(p)].get<int64_t>(); };
    auto flag = [&](const char* p) { return resolved[json::json_pointer(p)].get<bool>(); };
    auto str = [&](const char* p) { return resolved[json::json_pointer(p)].get<std::string>(); };
    sc.name = str("/name");
    sc.description = str("/description");
    PointDef& d = sc.point;
    d.deposition.grain_count = static_cast<int32_t>(intg("/system/grains"));
    d.pile.box_width = num("/system/box_width");
    d.pile.time_step = num("/system/time_step");
    d.pile.max_overlap = num("/system/max_overlap");
    ContactLawDef& law = d.pile.contact_law;
    law.normal_stiffness = num("/contact_law/normal_stiffness");
    law.normal_damping = num("/contact_law/normal_damping");
    law.tangential_stiffness = num("/contact_law/tangential_stiffness");
    law.tangential_damping = num("/contact_law/tangential_damping");
    law.friction = num("/contact_law/friction");
    law.normal = normal_law_from_string(str("/contact_law/normal"));
    law.tangential = tangential_law_from_string(str("/contact_law/tangential"));
    d.deposition.packing_fraction = num("/deposition/packing_fraction");
    d.deposition.min_gap = num("/deposition/min_gap");
    d.deposition.max_speed = num("/deposition/max_speed");
    d.deposition.seed = resolved["deposition"]["seed"].get<uint64_t>();
    if (!monodisperse) read_size_distribution(resolved, source, d);
    for (const json& g : resolved["protocol"]["gamma"]) sc.gammas.push_back(g.get<double>());
    d.frequency = num("/protocol/frequency");
    d.trigonometry = libm ? BoxTrigonometry::libm : BoxTrigonometry::portable;
    d.taps_discard = static_cast<int32_t>(intg("/protocol/taps_discard"));
    d.taps_record = static_cast<int32_t>(intg("/protocol/taps_record"));
    sc.replicas = static_cast<int32_t>(intg("/protocol/replicas"));
    sc.start = str("/protocol/start") == "previous" ? StartMode::Previous : StartMode::Fresh;
    sc.convergence.max_rhat = num("/convergence/max_rhat");
    sc.convergence.max_drift_sigma = num("/convergence/max_drift_sigma");
    EquilibriumDef& e = d.equilibrium;
    e.window = num("/equilibrium/window");
    e.check_interval = num("/equilibrium/check_interval");
    e.max_net_force = num("/equilibrium/max_net_force");
    e.max_speed = num("/equilibrium/max_speed");
    e.require_no_sliding = flag("/equilibrium/require_no_sliding");
    e.require_stable_contacts = flag("/equilibrium/require_stable_contacts");
    e.require_at_rest = flag("/equilibrium/require_at_rest");
    e.min_contacts = static_cast<int32_t>(intg("/equilibrium/min_contacts"));
    e.min_bearing_force = num("/equilibrium/min_bearing_force");
    e.max_rattler_fraction = num("/equilibrium/max_rattler_fraction");
    e.max_kinetic_energy = num("/equilibrium/max_kinetic_energy");
    e.max_settle_time = num("/equilibrium/max_settle_time");
    d.packing.slab_fraction = num("/packing_fraction/slab_fraction");
    d.bond_order.neighbour_cutoff = num("/bond_order/neighbour_cutoff");
    d.bond_order.crystalline_threshold = num("/bond_order/crystalline_threshold");
    sc.output.configurations = flag("/output/configurations");
    sc.output.dump = str("/output/dump");
    sc.output.dump_every = static_cast<int32_t>(intg("/output/dump_every"));
    sc.output.checkpoint_interval = num("/output/checkpoint_interval");
    // Cross-key constraints, reported at the key a user would change.
    if (e.window < e.check_interval)
        throw ScenarioError(source, "/equilibrium/window",
                            format_value(e.window) + " is below /equilibrium/check_interval = " + format_value(e.check_interval));
    if (e.max_settle_time < e.window)
        throw ScenarioError(source, "/equilibrium/max_settle_time",
                            format_value(e.max_settle_time) + " is below /equilibrium/window = " + format_value(e.window));
    try {
        for (size_t k = 0; k < sc.gammas.size(); ++k) validate(sc.point_def(k));
    } catch (const InvalidParameter& ex) {
        throw ScenarioError(source, pointer_of_parameter(ex.parameter()), ex.what());
    }
    load_external_start(sc, str("/deposition/start"), str("/deposition/file"),
                        static_cast<int32_t>(intg("/deposition/tap")));
    return sc;
}

void load_external_start(Scenario& sc, const std::string& start, const std::string& file, int32_t tap) {
    const std::string& src = sc.source;
    if (start != "file") {
        if (!file.empty())
            throw ScenarioError(src, "/deposition/file", "is set, but /deposition/start is \"" + start +
                                                             "\": expected start = \"file\" to start from it");
        return;
    }
    if (file.empty()) throw ScenarioError(src, "/deposition/file", "expected the path of the start configuration");
    if (sc.replicas > 1)
        throw ScenarioError(src, "/protocol/replicas",
                            std::to_string(sc.replicas) + " replicas from one external start would be identical "
                            "chains (the run is deterministic): expected 1 with /deposition/start = \"file\"");
    if (sc.start == StartMode::Previous && sc.gammas.size() > 1)
        throw ScenarioError(src, "/protocol/start", "\"previous\" with an external start: expected \"fresh\" (every "
                            "point starts from the file)");
    // The grains' sizes are the file's (a polydisperse configuration carries each
    // grain's diameter and mass); a distribution to draw them from would be ignored.
    if (sc.point.deposition.sizes.kind != SizeDistributionKind::Monodisperse)
        throw ScenarioError(src, "/system/size_distribution",
                            std::string("kind \"") + size_distribution_name(sc.point.deposition.sizes.kind) +
                                "\" with /deposition/start = \"file\": the grains' sizes are the start file's; expected "
                                "no /system/size_distribution (monodisperse)");
    std::shared_ptr<Configuration> c;
    try {
        c = std::make_shared<Configuration>(load_start_configuration(file, tap, sc.point.pile));
        validate_start_configuration(*c, sc.point.pile, sc.point.deposition.grain_count, file);
    } catch (const std::exception& e) {
        throw ScenarioError(src, "/deposition/file", e.what());
    }
    sc.point.start_configuration = c;
    sc.start_source = file;
    std::ifstream in(file, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    sc.start_hash = detail::StateHasher::of_text(bytes.str());
}

PointDef Scenario::chain_def(const ChainId& chain) const {
    if (chain.replica < 0 || chain.replica >= replicas)
        throw InvalidParameter("replica", std::to_string(chain.replica), "0 <= replica < " + std::to_string(replicas));
    PointDef d = point;
    d.gamma = gammas.at(chain.point);
    d.deposition.seed = point.deposition.seed + chain.point + (static_cast<uint64_t>(chain.replica) << 32);
    return d;
}

std::string Scenario::hash() const { return hash_of(resolved); }

std::string Scenario::hash_of(const json& other_resolved) const {
    // An external start's bytes count too: a changed file is another scenario.
    const std::string start = start_source.empty() ? std::string() : "\nstart " + std::to_string(start_hash);
    const uint64_t h = detail::StateHasher::of_text(other_resolved.dump(2) + start);
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void apply_override(json& raw, const std::string& assignment) {
    const std::string src = "--set " + shortened(assignment, 120);  // a value may be 100 kB long
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw ScenarioError(src, "", "expected key=value, e.g. protocol.taps_record=20");
    std::string key = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    if (key[0] != '/') {
        for (char& c : key)
            if (c == '.') c = '/';
        key = "/" + key;
    }
    json::json_pointer ptr;
    try {
        ptr = json::json_pointer(key);
    } catch (const json::exception& e) {
        throw ScenarioError(src, key, std::string("cannot set this key: ") + e.what());
    }
    // The key's tokens (RFC 6901 escapes undone), checked as the reader checks a
    // file: nesting, key length, and array indices at most one past the end (the
    // library would pad the list with nulls up to any index, 4e9 included).
    std::vector<std::string> tokens;
    for (size_t at = 1; at <= key.size();) {
        const size_t next = std::min(key.find('/', at), key.size());
        std::string t = key.substr(at, next - at);
        for (size_t k = 0; (k = t.find("~1", k)) != std::string::npos; ++k) t.replace(k, 2, "/");
        for (size_t k = 0; (k = t.find("~0", k)) != std::string::npos; ++k) t.replace(k, 2, "~");
        tokens.push_back(t);
        at = next + 1;
    }
    if (tokens.size() > static_cast<size_t>(kMaxDepth))
        throw ScenarioError(src, "", "the key is " + std::to_string(tokens.size()) + " levels deep: expected at most " +
                                         std::to_string(kMaxDepth));
    const json* node = &raw;  // the existing value at the key's prefix, nullptr past it
    std::string at;
    for (const std::string& t : tokens) {
        if (t.size() > kMaxKeyBytes)
            throw ScenarioError(src, at, "a key of " + std::to_string(t.size()) + " bytes: expected at most " +
                                             std::to_string(kMaxKeyBytes) + " bytes");
        const std::string parent = at;
        at += "/" + escape_pointer_token(t);
        const bool digits = !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
        const bool index = digits && (t.size() == 1 || t[0] != '0');  // else the library refuses it
        // A missing value or null becomes a list if the token is an index.
        const bool list = node ? node->is_array() || (node->is_null() && index) : index;
        if (list && index) {
            const size_t size = node && node->is_array() ? node->size() : 0;
            if (t.size() > 18 || std::stoull(t) > size)
                throw ScenarioError(src, at, "index " + shortened(t, 40) + " is past the end of " +
                                                 (parent.empty() ? "/" : parent) + ", a list of " + std::to_string(size) +
                                                 " values: expected an index 0 to " + std::to_string(size) + " (" +
                                                 std::to_string(size) + " appends a value)");
            const size_t k = std::stoull(t);
            node = k < size ? &(*node)[k] : nullptr;
        } else if (node && node->is_object()) {
            const auto it = node->find(t);
            node = it != node->end() ? &*it : nullptr;
        } else {
            node = nullptr;
        }
    }
    json v;
    try {
        v = read_json(value, src, key, static_cast<int>(tokens.size()));
    } catch (const MalformedJson&) {
        v = value;  // a bare word is a string: --set protocol.start=previous
    }
    try {
        raw[ptr] = std::move(v);  // moved: no copy of the value
    } catch (const json::exception& e) {
        throw ScenarioError(src, key, std::string("cannot set this key: ") + e.what());
    }
}

json parse_scenario_json(const std::string& text, const std::string& source) {
    try {
        return read_json(text, source);
    } catch (const MalformedJson& e) {
        throw ScenarioError(source, "", std::string("malformed JSON: ") + e.what());
    }
}

namespace {

// /deposition/file made absolute: a relative path in the file is taken from the
// scenario file's directory, one given with --set from the working directory, so
// that scenario.resolved.json names the same file wherever a resume starts.
void absolute_start_file(json& raw, const std::filesystem::path& base) {
    const json::json_pointer key("/deposition/file");
    if (!raw.is_object() || !raw.contains(key) || !raw[key].is_string()) return;
    const std::filesystem::path p(raw[key].get<std::string>());
    if (p.empty() || p.is_absolute()) return;
    raw[key] = (std::filesystem::absolute(base) / p).lexically_normal().string();
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
    json raw = parse_scenario_json(read_scenario_file(path), path);
    absolute_start_file(raw, std::filesystem::path(path).parent_path());
    for (const std::string& o : overrides) apply_override(raw, o);
    absolute_start_file(raw, std::filesystem::current_path());
    return parse_scenario(raw, overrides.empty() ? path : path + " (with --set)");
}

}  // namespace arches
