// The scenario's key table and its checks (see scenario_keys.h).
#include "scenario_keys.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "arches/contact_law.h"
#include "arches/errors.h"
#include "scenario_json.h"

namespace arches {
namespace detail {

using nlohmann::json;

namespace {

constexpr size_t kMaxTextBytes = 65536;   // a string value (/name, /description)
constexpr size_t kMaxGammaPoints = 1000;  // a Gamma list, or the points of a range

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


// Objects that may appear, and the keys each allows.
std::map<std::string, std::set<std::string>> allowed_children() {
    std::map<std::string, std::set<std::string>> m;
    // Every object on the way to a key, e.g. "" -> system -> size_distribution -> kind.
    for (const Spec& s : specs()) {
        const std::string& p = s.key.pointer;
        for (size_t cut = p.rfind('/'); cut != std::string::npos; cut = cut == 0 ? std::string::npos : p.rfind('/', cut - 1)) {
            const size_t next = p.find('/', cut + 1);
            m[p.substr(0, cut)].insert(p.substr(cut + 1, next == std::string::npos ? std::string::npos : next - cut - 1));
        }
    }
    return m;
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
        {
            const SizeDistributionDef z;
            t.push_back(choice("/system/size_distribution/kind", "monodisperse",
                               {"monodisperse", "bidisperse", "uniform", "lognormal"},
                               "grain diameters, drawn with the deposition's seed and scaled to mean d; with "
                               "\"monodisperse\" the resolved scenario has no /system/size_distribution"));
            t.push_back(number("/system/size_distribution/ratio", z.ratio, "-", 1.0, true, 10.0, false,
                               "bidisperse: large / small diameter"));
            t.push_back(number("/system/size_distribution/fraction", z.fraction, "-", 0.0, false, 1.0, false,
                               "bidisperse: probability that a grain is large (number fraction)"));
            t.push_back(number("/system/size_distribution/min", z.min, "d", 0.0, true, 100.0, false,
                               "uniform: smallest diameter, before the mean is scaled to d"));
            t.push_back(number("/system/size_distribution/max", z.max, "d", 0.0, true, 100.0, false,
                               "uniform: largest diameter (>= min), before the mean is scaled to d"));
            t.push_back(number("/system/size_distribution/sigma", z.sigma, "-", 0.0, false, 2.0, false,
                               "lognormal: standard deviation of ln(diameter)"));
            t.push_back(number("/system/size_distribution/cut", z.cut, "-", 0.0, true, 10.0, false,
                               "lognormal: truncation at median exp(+-cut sigma)"));
            t.push_back(choice("/system/size_distribution/mass", "area", {"area", "constant"},
                               "grain mass: proportional to d_i^2 (a grain of diameter d has mass m), or m for "
                               "every grain"));
        }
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
                            "random seed; chain (k, r) deposits with seed + k + 2^32 r"));
        t.push_back(choice("/deposition/start", "dilute", {"dilute", "file"},
                           "a fresh dilute deposition, or the static configuration in /deposition/file"));
        t.push_back(text("/deposition/file", "",
                         "with start = \"file\": a LAMMPS data file (atom_style sphere, 2D) or a run's "
                         "configurations.bin; a relative path is taken from the scenario file's directory"));
        t.push_back(integer("/deposition/tap", -1, -1, 1e7,
                            "with a configurations.bin: the recorded tap to start from (-1: the last)"));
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
        t.push_back(choice("/protocol/trigonometry", "libm", {"libm", "portable"},
                           "how the tap's sin and cos are evaluated: \"libm\" (std::sin, std::cos: the published "
                           "studies' bits, which glibc makes depend on the CPU) or \"portable\" (+ - * alone: the "
                           "same bits on every machine); with \"libm\" the resolved scenario has no "
                           "/protocol/trigonometry"));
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
        {
            const BondOrderDef b;
            t.push_back(number("/bond_order/neighbour_cutoff", b.neighbour_cutoff, "d", 0.0, true, 10.0, false,
                               "psi6 neighbours: centres closer than this (between the first and second "
                               "neighbour shells of a hexagonal crystal)"));
            t.push_back(number("/bond_order/crystalline_threshold", b.crystalline_threshold, "-", 0.0, false, 1.0,
                               true, "a grain with |psi6| above this counts as crystalline"));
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
        const size_t bytes = v.get_ref<const std::string&>().size();
        if (bytes > kMaxTextBytes)
            throw ScenarioError(src, ptr, describe(v) + " is " + std::to_string(bytes) + " bytes long: expected at most " +
                                              std::to_string(kMaxTextBytes) + " bytes");
        // The parser checks a file's strings; a --set bare word or an in-process value
        // is checked here, before the resolved scenario is dumped.
        std::string not_utf8;
        try {
            (void)v.dump();
        } catch (const json::type_error& e) {
            not_utf8 = e.what();
            not_utf8 = not_utf8.substr(not_utf8.find("] ") + 2);
        }
        if (!not_utf8.empty())
            throw ScenarioError(src, ptr, describe(v) + " is not UTF-8 text: " + not_utf8);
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
        if (v.size() > kMaxGammaPoints)
            throw ScenarioError(src, ptr, "a list of " + std::to_string(v.size()) + " Gamma values: expected at most " +
                                              std::to_string(kMaxGammaPoints) + " (as for a range)");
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
            if (!c.is_number_integer() || c.get<int64_t>() < 1 || c.get<int64_t>() > static_cast<int64_t>(kMaxGammaPoints))
                throw ScenarioError(src, ptr + "/count", describe(c) + ": expected an integer 1 <= count <= " +
                                                             std::to_string(kMaxGammaPoints));
            const int64_t n = c.get<int64_t>();
            for (int64_t k = 0; k < n; ++k)
                list.push_back(n == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(n - 1));
        } else {
            const json& st = v["step"];
            if (!st.is_number() || !(st.get<double>() > 0.0) || (to - from) / st.get<double>() > kMaxGammaPoints)
                throw ScenarioError(src, ptr + "/step", describe(st) + ": expected a step > 0 giving at most " +
                                                            std::to_string(kMaxGammaPoints) + " points");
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

void reject_unknown_keys(const json& raw, const std::string& src) { reject_unknown(raw, "", src, allowed_children()); }

// The scenario key of a parameter named by validate(): "protocol.frequency" ->
// "/protocol/frequency", "time_step" (a PileDef field) -> "/system/time_step"; ""
// if no key matches.
std::string pointer_of_parameter(const std::string& parameter) {
    std::string dotted = "/" + parameter;
    std::replace(dotted.begin(), dotted.end(), '.', '/');
    std::string match;
    int matches = 0;
    for (const Spec& s : specs()) {
        const std::string& p = s.key.pointer;
        if (p == dotted) return p;
        if (p.size() > parameter.size() && p.compare(p.size() - parameter.size(), parameter.size(), parameter) == 0 &&
            p[p.size() - parameter.size() - 1] == '/') {
            match = p;
            ++matches;
        }
    }
    return matches == 1 ? match : "";
}

}  // namespace detail

const std::vector<ScenarioKey>& scenario_keys() {
    static const std::vector<ScenarioKey> keys = [] {
        std::vector<ScenarioKey> k;
        for (const detail::Spec& s : detail::specs()) k.push_back(s.key);
        return k;
    }();
    return keys;
}

}  // namespace arches
