// Scenario parsing and validation driven by one key table.
#include "arches/scenario.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "arches/contact_law.h"
#include "arches/errors.h"
#include "arches/size_distribution.h"
#include "arches/start_configuration.h"
#include "arches/state_hash.h"

namespace arches {
namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Parsing limits (docs/scenario.md, "Parsing limits"). Every one is far above what a
// scenario needs and bounds the memory, the time and the recursion that a bad file
// can cost.
constexpr size_t kMaxFileBytes = size_t{1} << 20;  // a scenario file: 1 MiB
constexpr int kMaxDepth = 64;                      // arrays and objects nested; a scenario needs 3
constexpr size_t kMaxKeyBytes = 256;               // an object member name; known keys are a few dozen
constexpr size_t kMaxTextBytes = 65536;            // a string value (/name, /description)
constexpr size_t kMaxGammaPoints = 1000;           // a Gamma list, or the points of a range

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

// Appends the compact serialization of `v` (what v.dump() gives) to `out`, stopping
// once `out` is longer than `limit`: a bad value may be megabytes long or nested
// deeply (an in-process caller's JSON has no depth limit), and only its first
// characters are shown. Each level appends at least one character, so the recursion
// is at most `limit` deep.
void append_preview(const json& v, std::string& out, size_t limit) {
    if (out.size() > limit) return;
    if (v.is_array() || v.is_object()) {
        const bool object = v.is_object();
        out += object ? '{' : '[';
        for (auto it = v.begin(); it != v.end() && out.size() <= limit; ++it) {
            if (it != v.begin()) out += ',';
            if (object) {
                append_preview(json(it.key()), out, limit);
                out += ':';
            }
            append_preview(*it, out, limit);
        }
        out += object ? '}' : ']';
    } else if (v.is_string()) {
        // Only the first limit + 1 bytes can be shown; cut there, on a UTF-8 boundary.
        const std::string& text = v.get_ref<const std::string&>();
        size_t cut = std::min(text.size(), limit + 1);
        while (cut < text.size() && cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
        out += json(text.substr(0, cut)).dump(-1, ' ', false, json::error_handler_t::replace);
    } else {
        out += v.dump();
    }
}

std::string describe(const json& v) {
    std::string s;
    append_preview(v, s, 60);
    if (s.size() > 60) {
        size_t cut = 57;  // not inside a UTF-8 sequence
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
        s = s.substr(0, cut) + "...";
    }
    return s;
}

std::string type_name(const json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
    if (v.is_number()) return "a number";
    if (v.is_array() || v.is_object()) return std::string("an ") + v.type_name();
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

// JSON text that is not JSON (a syntax error, bytes after the document); the
// message says where. load_scenario reports it as "malformed JSON", apply_override
// takes such a value as a bare word.
class MalformedJson : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `text` shortened to about `keep` bytes for a message (the middle replaced by "...").
std::string shortened(const std::string& text, size_t keep = 60) {
    if (text.size() <= keep) return text;
    size_t head = keep - 20, tail = text.size() - 17;  // cut between UTF-8 sequences
    auto continuation = [&](size_t i) { return (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80; };
    while (head > 0 && continuation(head)) --head;
    while (tail < text.size() && continuation(tail)) ++tail;
    return text.substr(0, head) + "..." + text.substr(tail);
}

// "0x00", or "0x67 'g'" for a printable byte.
std::string byte_text(unsigned char c) {
    char buf[16];
    if (c > 0x20 && c < 0x7f)
        std::snprintf(buf, sizeof buf, "0x%02x '%c'", c, c);
    else
        std::snprintf(buf, sizeof buf, "0x%02x", c);
    return buf;
}

// The offset just past the top-level value of `text`, which the parser has accepted
// as one complete JSON value (so brackets balance and strings close).
size_t end_of_value(const std::string& text) {
    size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // the parser skips a UTF-8 byte order mark
    i = text.find_first_not_of(" \t\n\r", i);
    if (i == std::string::npos) return text.size();
    const char first = text[i];
    if (first == '{' || first == '[' || first == '"') {
        int depth = 0;
        for (bool in_string = false; i < text.size(); ++i) {
            const char c = text[i];
            if (in_string) {
                if (c == '\\') ++i;
                else if (c == '"') in_string = false;
            } else if (c == '"') {
                in_string = true;
            } else if (c == '{' || c == '[') {
                ++depth;
            } else if (c == '}' || c == ']') {
                --depth;
            }
            if (!in_string && depth == 0) return i + 1;
        }
        return text.size();
    }
    // A number or a literal.
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '.' ||
                               text[i] == '+' || text[i] == '-'))
        ++i;
    return i;
}

// Builds the DOM of one JSON text as json::parse does, and enforces the parsing
// limits as it goes, naming the JSON pointer of the offending value. It never
// recurses (nor does nlohmann's parser); nesting is bounded before a value deeper
// than kMaxDepth exists, so nothing downstream (dump, copies, comparisons) recurses
// deeply either. `base` and `base_depth` place the text inside a document (a --set
// value at its key).
class LimitedReader final : public json::json_sax_t {
public:
    LimitedReader(const std::string& source, const std::string& base, int base_depth)
        : source_(source), pointer_(base), depth_(base_depth) {}

    json take() { return std::move(root_); }

    bool null() override { return put(nullptr); }
    bool boolean(bool b) override { return put(b); }
    bool number_integer(number_integer_t x) override { return put(x); }
    bool number_unsigned(number_unsigned_t x) override { return put(x); }
    bool number_float(number_float_t x, const string_t& text) override {
        // A number too large is reported by the parser (parse_error below); one too
        // small for a double would silently become 0.
        if (x == 0.0 && text.find_first_of("123456789") < text.find_first_of("eE"))
            throw ScenarioError(source_, child_pointer(),
                                shortened(text) + " is outside the range of a double (it is not 0 but would be read as 0)");
        return put(x);
    }
    bool string(string_t& s) override { return put(std::move(s)); }
    bool binary(binary_t& b) override { return put(json::binary(std::move(b))); }  // not in JSON text
    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        if (k.size() > kMaxKeyBytes)
            throw ScenarioError(source_, pointer_,
                                "a key of " + std::to_string(k.size()) + " bytes (" + json(shortened(k, 40)).dump() +
                                    "): expected at most " + std::to_string(kMaxKeyBytes) + " bytes");
        key_ = std::move(k);
        if (stack_.back()->contains(key_))
            throw ScenarioError(source_, child_pointer(),
                                "duplicate key: the object already has " + json(key_).dump() +
                                    " (only one of the two values could be used)");
        return true;
    }
    bool parse_error(std::size_t, const std::string& token, const json::exception& e) override {
        if (e.id == 406)  // number overflow
            throw ScenarioError(source_, child_pointer(), shortened(token) + " is outside the range of a double");
        // The parser quotes the token it stopped at, which may be a whole long string.
        std::string what = e.what();
        const std::string quoted = "last read: '" + token + "'";
        const size_t at = what.find(quoted);
        if (at != std::string::npos && token.size() > 60)
            what.replace(at, quoted.size(), "last read: '" + shortened(token) + "'");
        throw MalformedJson(what);
    }

private:
    // The pointer of the value the parser reads next.
    std::string child_pointer() const {
        if (stack_.empty()) return pointer_;
        const json& top = *stack_.back();
        return pointer_ + "/" + (top.is_array() ? std::to_string(top.size()) : escape_pointer_token(key_));
    }
    json* place(json&& v) {
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        json& top = *stack_.back();
        if (top.is_array()) {
            top.push_back(std::move(v));
            return &top.back();
        }
        json& slot = top[key_];
        slot = std::move(v);
        return &slot;
    }
    bool put(json&& v) {
        place(std::move(v));
        return true;
    }
    bool open(json&& container) {
        const std::string ptr = child_pointer();
        if (depth_ + 1 > kMaxDepth)
            throw ScenarioError(source_, ptr,
                                "arrays and objects nested deeper than " + std::to_string(kMaxDepth) +
                                    " levels: expected at most " + std::to_string(kMaxDepth) + " (a scenario needs 3)");
        stack_.push_back(place(std::move(container)));
        cut_.push_back(pointer_.size());
        pointer_ = ptr;
        ++depth_;
        return true;
    }
    bool close() {
        stack_.pop_back();
        pointer_.resize(cut_.back());
        cut_.pop_back();
        --depth_;
        return true;
    }

    const std::string& source_;
    std::string pointer_;        // of the innermost open array or object
    int depth_;                  // arrays and objects open, the base included
    std::vector<json*> stack_;   // the open arrays and objects, innermost last
    std::vector<size_t> cut_;    // pointer_.size() before each was opened
    std::string key_;            // the member being read in the innermost object
    json root_;
};

// Parses one JSON text within the limits; throws ScenarioError (a limit) or
// MalformedJson (not JSON).
json read_json(const std::string& text, const std::string& source, const std::string& base = "", int base_depth = 0) {
    LimitedReader reader(source, base, base_depth);
    // Not strict: the parser stops after the value, and the test below finds any
    // bytes after it. (Strict parsing treats a NUL byte as the end of the input.)
    json::sax_parse(text, &reader, json::input_format_t::json, false);
    const size_t end = end_of_value(text);
    const size_t extra = text.find_first_not_of(" \t\n\r", end);
    if (extra != std::string::npos)
        throw MalformedJson(std::to_string(text.size() - extra) + " byte(s) after the end of the document, from byte offset " +
                            std::to_string(extra) + " (" + byte_text(static_cast<unsigned char>(text[extra])) +
                            "): expected nothing but whitespace after the top-level value (bytes 0 to " +
                            std::to_string(end - 1) + ")");
    return reader.take();
}

// The whole file, at most kMaxFileBytes, read before parsing (so the checks do not
// depend on how a stream delivers bytes, and /dev/zero is refused, not read for ever).
std::string read_scenario_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in) throw ScenarioError(path, "", "cannot open the scenario file");
    if (std::filesystem::is_directory(path, ec))
        throw ScenarioError(path, "", "cannot read the scenario file: it is a directory");
    std::string text;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<size_t>(in.gcount()));
        if (text.size() > kMaxFileBytes) {
            // The size if it is known (not for a pipe or /dev/zero): nothing more is read.
            std::string size = "more than " + std::to_string(kMaxFileBytes);
            const auto bytes = std::filesystem::file_size(path, ec);
            if (!ec && bytes > kMaxFileBytes) size = std::to_string(bytes);
            throw ScenarioError(path, "",
                                "the file is " + size + " bytes long: expected a scenario file of at most " +
                                    std::to_string(kMaxFileBytes) + " bytes (1 MiB)");
        }
    }
    if (in.bad()) throw ScenarioError(path, "", "cannot read the scenario file");
    return text;
}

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

}  // namespace

const std::vector<ScenarioKey>& scenario_keys() {
    static const std::vector<ScenarioKey> keys = [] {
        std::vector<ScenarioKey> k;
        for (const Spec& s : specs()) k.push_back(s.key);
        return k;
    }();
    return keys;
}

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
    reject_unknown(raw, "", source, allowed_children());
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
