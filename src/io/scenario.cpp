// Scenario parsing and validation driven by one key table.
#include "arches/scenario.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "arches/contact_law.h"
#include "arches/errors.h"
#include "engine/state_hash.h"

namespace arches {
namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Spec {
    ScenarioKey key;
    double lo = -kInf, hi = kInf;
    bool lo_open = false, hi_open = false;
    std::vector<std::string> choices;
};

std::string range_text(double lo, double hi, bool lo_open, bool hi_open) {
    std::ostringstream os;
    os.precision(10);
    if (lo > -kInf && hi < kInf)
        os << lo << (lo_open ? " < x " : " <= x ") << (hi_open ? "< " : "<= ") << hi;
    else if (lo > -kInf)
        os << (lo_open ? "x > " : "x >= ") << lo;
    else if (hi < kInf)
        os << (hi_open ? "x < " : "x <= ") << hi;
    else
        os << "any";
    return os.str();
}

Spec number(const char* ptr, double def, const char* unit, double lo, bool lo_open, double hi, bool hi_open,
            const char* what, const char* type = "number") {
    Spec s;
    s.key = {ptr, type, def, unit, range_text(lo, hi, lo_open, hi_open), what};
    if (std::string(type) == "integer") s.key.default_value = static_cast<int64_t>(def);
    s.lo = lo, s.hi = hi, s.lo_open = lo_open, s.hi_open = hi_open;
    return s;
}
Spec integer(const char* ptr, int64_t def, double lo, double hi, const char* what) {
    return number(ptr, static_cast<double>(def), "-", lo, false, hi, false, what, "integer");
}
Spec boolean(const char* ptr, bool def, const char* what) {
    Spec s;
    s.key = {ptr, "boolean", def, "-", "true or false", what};
    return s;
}
Spec choice(const char* ptr, const char* def, std::vector<std::string> choices, const char* what) {
    Spec s;
    std::string r;
    for (const auto& c : choices) r += (r.empty() ? "" : ", ") + ("\"" + c + "\"");
    s.key = {ptr, "string", def, "-", "one of " + r, what};
    s.choices = std::move(choices);
    return s;
}
Spec text(const char* ptr, const char* def, const char* what) {
    Spec s;
    s.key = {ptr, "string", def, "-", "any text", what};
    return s;
}

std::vector<std::string> law_names(const std::vector<LawFamilyInfo>& table) {
    std::vector<std::string> out;
    for (const auto& row : table) out.push_back(row.name);
    return out;
}

const std::vector<Spec>& specs() {
    static const std::vector<Spec> table = [] {
        const PointDef d;
        const EquilibriumDef e;
        const OutputDef o;
        std::vector<Spec> t;
        t.push_back(text("/name", "unnamed", "label copied into summary.json"));
        t.push_back(text("/description", "", "free text"));
        t.push_back(integer("/system/grains", d.deposition.grain_count, 1, 100000, "N, number of disks"));
        t.push_back(number("/system/box_width", d.pile.box_width, "d", 1.0, false, 10000.0, false,
                           "L, inner width of the box (paper: 12.39 for N=512, 24.78 for N=2048)"));
        t.push_back(number("/system/time_step", d.pile.time_step, "sqrt(d/g)", 0.0, true, 1e-2, false,
                           "dt, velocity-Verlet step"));
        t.push_back(number("/system/max_overlap", d.pile.max_overlap, "d", 0.0, true, 0.5, false,
                           "an overlap above this stops the run as blown up"));
        t.push_back(number("/contact_law/normal_stiffness", d.pile.contact_law.normal_stiffness, "mg/d", 0.0,
                           true, kInf, false, "k_n"));
        t.push_back(number("/contact_law/normal_damping", d.pile.contact_law.normal_damping, "m sqrt(g/d)", 0.0,
                           false, kInf, false, "gamma_n, absolute (force per velocity)"));
        t.push_back(number("/contact_law/tangential_stiffness", d.pile.contact_law.tangential_stiffness, "mg/d",
                           0.0, false, kInf, false, "k_s (paper: 2/7 k_n)"));
        t.push_back(number("/contact_law/tangential_damping", d.pile.contact_law.tangential_damping,
                           "m sqrt(g/d)", 0.0, false, kInf, false, "gamma_s, absolute"));
        t.push_back(number("/contact_law/friction", d.pile.contact_law.friction, "-", 0.0, false, 10.0, false,
                           "mu, Coulomb coefficient"));
        t.push_back(choice("/contact_law/normal", "linear_dashpot", law_names(normal_law_table()),
                           "normal-force family (docs/model.md)"));
        t.push_back(choice("/contact_law/tangential", "truncated_spring_dashpot",
                           law_names(tangential_law_table()), "tangential-force family (docs/model.md)"));
        t.push_back(number("/deposition/packing_fraction", d.deposition.packing_fraction, "-", 0.0, true, 0.5,
                           false, "area fraction of the dilute random start"));
        t.push_back(number("/deposition/min_gap", d.deposition.min_gap, "d", 0.0, false, 1.0, true,
                           "minimum surface gap in the dilute start"));
        t.push_back(number("/deposition/max_speed", d.deposition.max_speed, "sqrt(gd)", 0.0, false, 10.0, false,
                           "initial velocity components uniform in +-max_speed"));
        t.push_back(integer("/deposition/seed", 1, 0, 9007199254740991.0,
                            "random seed; sweep point k deposits with seed + k"));
        {
            Spec g;
            g.key = {"/protocol/gamma", "gamma", json::array({4.93}), "-",
                     "a list of numbers 0 < x <= 100, or {\"from\", \"to\", \"count\"} or {\"from\", \"to\", \"step\"}",
                     "Gamma = A (2 pi nu)^2 / g of each sweep point, in run order"};
            g.lo = 0.0, g.lo_open = true, g.hi = 100.0;
            t.push_back(g);
        }
        t.push_back(number("/protocol/frequency", d.frequency, "sqrt(g/d)", 0.0, true, 100.0, false,
                           "nu, the tap is one half sine of duration 1/(2 nu)"));
        t.push_back(integer("/protocol/taps_discard", d.taps_discard, 0, 1e7, "taps before sampling (paper: 500)"));
        t.push_back(integer("/protocol/taps_record", d.taps_record, 1, 1e7, "sampled taps (paper: 500)"));
        t.push_back(integer("/protocol/replicas", 1, 1, 10000,
                            "M independent chains per Gamma point, each from its own deposition (seed + k + 2^32 r)"));
        t.push_back(choice("/protocol/start", "fresh", {"fresh", "previous"},
                           "each chain starts from a fresh deposition, or from the same replica's chain at the "
                           "previous point"));
        t.push_back(number("/equilibrium/window", e.window, "sqrt(d/g)", 0.0, true, 1e4, false,
                           "the criterion must hold this long"));
        t.push_back(number("/equilibrium/check_interval", e.check_interval, "sqrt(d/g)", 0.0, true, 10.0, false,
                           "time between checks"));
        t.push_back(number("/equilibrium/max_net_force", e.max_net_force, "mg", 0.0, true, 10.0, false,
                           "largest |net force| on a load-bearing grain"));
        t.push_back(number("/equilibrium/max_speed", e.max_speed, "sqrt(gd)", 0.0, true, 10.0, false,
                           "largest |v| and R|omega| of a load-bearing grain, if require_at_rest"));
        t.push_back(boolean("/equilibrium/require_no_sliding", e.require_no_sliding,
                            "no load-bearing contact at the Coulomb limit"));
        t.push_back(boolean("/equilibrium/require_stable_contacts", e.require_stable_contacts,
                            "no load-bearing contact created or destroyed during the window"));
        t.push_back(boolean("/equilibrium/require_at_rest", e.require_at_rest,
                            "every load-bearing grain slower than max_speed (false: a cluster rolling without "
                            "sliding, its contacts stable and its forces balanced, does not hold the decision back)"));
        t.push_back(integer("/equilibrium/min_contacts", e.min_contacts, 0, 6,
                            "a grain with fewer bearing contacts is a rattler"));
        t.push_back(number("/equilibrium/min_bearing_force", e.min_bearing_force, "mg", 0.0, false, 10.0, false,
                           "a contact bears load if its F_n exceeds this (0: every touching contact); "
                           "rattlers and their light contacts do not hold the decision back"));
        t.push_back(number("/equilibrium/max_rattler_fraction", e.max_rattler_fraction, "-", 0.0, false, 1.0,
                           false, "rattlers / N allowed at equilibrium (rejects a pile in free flight)"));
        t.push_back(number("/equilibrium/max_kinetic_energy", e.max_kinetic_energy, "mgd", 0.0, false, 10.0, false,
                           "kinetic energy per grain, over all grains, must stay below this (0: no such condition)"));
        t.push_back(number("/equilibrium/max_settle_time", e.max_settle_time, "sqrt(d/g)", 0.0, true, 1e6, false,
                           "cap on one settle, from the tap's start; capped taps are flagged"));
        {
            const ConvergenceDef c;
            t.push_back(number("/convergence/max_rhat", c.max_rhat, "-", 1.0, true, 10.0, false,
                               "a point is steady only if the rank-normalised split-R-hat of its replicas is below this"));
            t.push_back(number("/convergence/max_drift_sigma", c.max_drift_sigma, "-", 0.0, true, 1e3, false,
                               "and the replica-averaged phi drifts by less than this many standard errors"));
        }
        t.push_back(number("/packing_fraction/slab_fraction", d.packing.slab_fraction, "-", 0.0, true, 1.0, false,
                           "height of the phi slab / column height (paper: 0.5)"));
        t.push_back(boolean("/output/configurations", o.configurations,
                            "write every recorded static configuration (configurations.bin)"));
        t.push_back(choice("/output/dump", "none", {"none", "lammps", "vtk"},
                           "snapshots for OVITO (lammps) or ParaView (vtk) of recorded taps"));
        t.push_back(integer("/output/dump_every", o.dump_every, 1, 1e7, "dump every k-th recorded tap"));
        t.push_back(number("/output/checkpoint_interval", o.checkpoint_interval, "s (wall clock)", 0.0, true,
                           86400.0, false, "longest time between checkpoints while a tap settles"));
        return t;
    }();
    return table;
}

std::string describe(const json& v) {
    std::string s = v.dump();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

std::string type_name(const json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
    if (v.is_number()) return "a number";
    return std::string("a ") + v.type_name();
}

double checked_number(const json& v, const Spec& s, const std::string& ptr, const std::string& src) {
    if (!v.is_number()) throw ScenarioError(src, ptr, "expected a number, got " + type_name(v) + " " + describe(v));
    const double x = v.get<double>();
    const bool ok = std::isfinite(x) && (s.lo_open ? x > s.lo : x >= s.lo) && (s.hi_open ? x < s.hi : x <= s.hi);
    if (!ok)
        throw ScenarioError(src, ptr,
                            describe(v) + " is out of range: expected " + range_text(s.lo, s.hi, s.lo_open, s.hi_open) +
                                (s.key.unit == "-" ? "" : " [" + s.key.unit + "]"));
    return x;
}

json checked_value(const json& v, const Spec& s, const std::string& src) {
    const std::string& ptr = s.key.pointer;
    const std::string& type = s.key.type;
    if (type == "number") return checked_number(v, s, ptr, src);
    if (type == "integer") {
        if (!(v.is_number_integer() || v.is_number_unsigned() ||
              (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>())))
            throw ScenarioError(src, ptr, "expected an integer, got " + type_name(v) + " " + describe(v));
        checked_number(v, s, ptr, src);
        return v.is_number_unsigned() ? json(v.get<uint64_t>()) : json(static_cast<int64_t>(v.get<double>()));
    }
    if (type == "boolean") {
        if (!v.is_boolean()) throw ScenarioError(src, ptr, "expected true or false, got " + describe(v));
        return v;
    }
    if (type == "string") {
        if (!v.is_string()) throw ScenarioError(src, ptr, "expected a string, got " + type_name(v) + " " + describe(v));
        if (!s.choices.empty()) {
            bool found = false;
            for (const auto& c : s.choices) found = found || c == v.get<std::string>();
            if (!found) throw ScenarioError(src, ptr, describe(v) + " is not " + s.key.range);
        }
        return v;
    }
    // gamma: a list or a range object, expanded to a list.
    json list = json::array();
    if (v.is_array()) {
        if (v.empty()) throw ScenarioError(src, ptr, "expected at least one Gamma value");
        for (size_t k = 0; k < v.size(); ++k) list.push_back(checked_number(v[k], s, ptr + "/" + std::to_string(k), src));
    } else if (v.is_object()) {
        for (auto it = v.begin(); it != v.end(); ++it)
            if (it.key() != "from" && it.key() != "to" && it.key() != "count" && it.key() != "step")
                throw ScenarioError(src, ptr + "/" + it.key(), "unknown key: expected from, to, and count or step");
        for (const char* k : {"from", "to"})
            if (!v.contains(k)) throw ScenarioError(src, ptr, std::string("a Gamma range needs \"") + k + "\"");
        if (v.contains("count") == v.contains("step"))
            throw ScenarioError(src, ptr, "a Gamma range needs exactly one of \"count\" or \"step\"");
        const double from = checked_number(v["from"], s, ptr + "/from", src);
        const double to = checked_number(v["to"], s, ptr + "/to", src);
        if (!(to >= from)) throw ScenarioError(src, ptr + "/to", describe(v["to"]) + " is below from = " + describe(v["from"]));
        if (v.contains("count")) {
            const json& c = v["count"];
            if (!c.is_number_integer() || c.get<int64_t>() < 1 || c.get<int64_t>() > 1000)
                throw ScenarioError(src, ptr + "/count", describe(c) + ": expected an integer 1 <= count <= 1000");
            const int64_t n = c.get<int64_t>();
            for (int64_t k = 0; k < n; ++k)
                list.push_back(n == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(n - 1));
        } else {
            const json& st = v["step"];
            if (!st.is_number() || !(st.get<double>() > 0.0) || (to - from) / st.get<double>() > 1000)
                throw ScenarioError(src, ptr + "/step", describe(st) + ": expected a step > 0 giving at most 1000 points");
            const double step = st.get<double>();
            // Points from + k step up to `to`, tolerating rounding at the end.
            for (int64_t k = 0; from + k * step <= to + 1e-9 * step; ++k) list.push_back(from + k * step);
        }
    } else {
        throw ScenarioError(src, ptr, "expected a list of Gamma values or a {from, to, count|step} object, got " +
                                          type_name(v));
    }
    return list;
}

// Objects that may appear, and the keys each allows.
std::map<std::string, std::set<std::string>> allowed_children() {
    std::map<std::string, std::set<std::string>> m;
    for (const Spec& s : specs()) {
        const std::string& p = s.key.pointer;
        const size_t cut = p.rfind('/');
        const std::string parent = p.substr(0, cut), leaf = p.substr(cut + 1);
        m[parent].insert(leaf);
        if (!parent.empty()) m[""].insert(parent.substr(1));
    }
    return m;
}

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string escape_pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : (c == '/' ? "~1" : std::string(1, c));
    return out;
}

void reject_unknown(const json& node, const std::string& ptr, const std::string& src,
                    const std::map<std::string, std::set<std::string>>& allowed) {
    if (!node.is_object()) throw ScenarioError(src, ptr, "expected an object, got " + type_name(node));
    const auto& keys = allowed.at(ptr);
    for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string child = ptr + "/" + escape_pointer_token(it.key());
        if (!keys.count(it.key())) {
            std::string list;
            for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
            throw ScenarioError(src, child, "unknown key: expected one of " + list);
        }
        if (allowed.count(child)) reject_unknown(it.value(), child, src, allowed);
    }
}

}  // namespace

const std::vector<ScenarioKey>& scenario_keys() {
    static const std::vector<ScenarioKey> keys = [] {
        std::vector<ScenarioKey> k;
        for (const Spec& s : specs()) k.push_back(s.key);
        return k;
    }();
    return keys;
}

Scenario parse_scenario(const json& raw, const std::string& source) {
    reject_unknown(raw, "", source, allowed_children());
    json resolved = json::object();
    for (const Spec& s : specs()) {
        const json::json_pointer p(s.key.pointer);
        resolved[p] = raw.contains(p) ? checked_value(raw[p], s, source) : checked_value(s.key.default_value, s, source);
    }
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
    for (const json& g : resolved["protocol"]["gamma"]) sc.gammas.push_back(g.get<double>());
    d.frequency = num("/protocol/frequency");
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
        throw ScenarioError(source, "", ex.what());
    }
    return sc;
}

PointDef Scenario::chain_def(const ChainId& chain) const {
    if (chain.replica < 0 || chain.replica >= replicas)
        throw InvalidParameter("replica", std::to_string(chain.replica), "0 <= replica < " + std::to_string(replicas));
    PointDef d = point;
    d.gamma = gammas.at(chain.point);
    d.deposition.seed = point.deposition.seed + chain.point + (static_cast<uint64_t>(chain.replica) << 32);
    return d;
}

std::string Scenario::hash() const {
    const uint64_t h = detail::StateHasher::of_text(resolved.dump(2));
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void apply_override(json& raw, const std::string& assignment) {
    const std::string src = "--set " + assignment;
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw ScenarioError(src, "", "expected key=value, e.g. protocol.taps_record=20");
    std::string key = assignment.substr(0, eq);
    const std::string value = assignment.substr(eq + 1);
    if (key[0] != '/') {
        for (char& c : key)
            if (c == '.') c = '/';
        key = "/" + key;
    }
    json v;
    try {
        v = json::parse(value);
    } catch (const json::parse_error&) {
        v = value;  // a bare word is a string: --set protocol.start=previous
    }
    try {
        raw[json::json_pointer(key)] = v;
    } catch (const json::exception& e) {
        throw ScenarioError(src, key, std::string("cannot set this key: ") + e.what());
    }
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ScenarioError(path, "", "cannot open the scenario file");
    json raw;
    try {
        raw = json::parse(in);
    } catch (const json::parse_error& e) {
        throw ScenarioError(path, "", std::string("malformed JSON: ") + e.what());
    }
    for (const std::string& o : overrides) apply_override(raw, o);
    return parse_scenario(raw, overrides.empty() ? path : path + " (with --set)");
}

json scenario_schema() {
    json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                   {"title", "arches scenario"},
                   {"description", "Generated from the key table in src/io/scenario.cpp (arches validate --schema)."},
                   {"type", "object"},
                   {"additionalProperties", false},
                   {"properties", json::object()}};
    for (const Spec& s : specs()) {
        const std::string& p = s.key.pointer;
        const size_t cut = p.rfind('/');
        json* parent = &schema;
        if (cut > 0) {
            const std::string group = p.substr(1, cut - 1);
            json& g = schema["properties"][group];
            if (g.is_null()) g = {{"type", "object"}, {"additionalProperties", false}, {"properties", json::object()}};
            parent = &g;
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
