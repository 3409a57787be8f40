// The paired equilibrium study (docs/equilibrium.md): one chain of taps, settled
// by a driver criterion (by default today's default), watched at the same time by
// every candidate criterion. The dynamics after a tap does not depend on who
// watches it, so each candidate's decision is a moment of the same settle: at
// that moment we take its configuration A, start the strict criterion (the
// default with the window doubled and the force and speed thresholds x10
// tighter) from there, and when the strict one decides (or after --strict-cap
// more time units) take configuration S. This is exactly "keep settling a copy
// of A under the strict criterion", at the cost of one settle for all
// candidates. Per (tap, candidate) we write what a stop at A instead of S
// changes: phi, contacts, the supports (find_supports, chosen pairs compared by
// the grains they name), the in-arch fraction, the mean F_n (whole pile and the
// slab at --slab-depth), the wall loads and psi6. The chain continues from the
// driver's decision, so it is the chain `arches run` gives with the driver's
// criterion and the same seed.
//
// A tracer (the default thresholds with an endless window) also records, per tap,
// when each condition of the default criterion first holds for good (from then to
// the end of the observation), when KE/N falls for good below 1e-6, 1e-8 and 1e-10,
// and the longest quiet stretch that broke again; and for a tap the default caps,
// what the grain that holds it back is doing.
//
// Build: cmake --build build --target arches_equilibrium_paired
// Run:   build/bin/arches_equilibrium_paired --gamma 4.93 --taps 20 --out DIR
//        (--list prints the candidates; --candidate NAME:key=value,... adds one)
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <CLI/CLI.hpp>

#include "arches/arch_finder.h"
#include "arches/bond_order.h"
#include "arches/box_motion.h"
#include "arches/equilibrium.h"
#include "arches/packing_fraction.h"
#include "arches/pile_depth.h"
#include "arches/scene.h"
#include "arches/supports.h"
#include "arches/tapping.h"
#include "arches/wall_loads.h"

using namespace arches;

namespace {

struct Candidate {
    std::string name;
    EquilibriumDef def;
};

// key=value overrides of an EquilibriumDef (the scenario's /equilibrium keys).
void apply(EquilibriumDef& d, const std::string& key, const std::string& value) {
    auto num = [&] { return std::stod(value); };
    auto flag = [&] { return value == "true" || value == "1"; };
    if (key == "window") d.window = num();
    else if (key == "check_interval") d.check_interval = num();
    else if (key == "max_net_force") d.max_net_force = num();
    else if (key == "max_speed") d.max_speed = num();
    else if (key == "require_no_sliding") d.require_no_sliding = flag();
    else if (key == "require_stable_contacts") d.require_stable_contacts = flag();
    else if (key == "require_at_rest") d.require_at_rest = flag();
    else if (key == "min_contacts") d.min_contacts = std::stoi(value);
    else if (key == "min_bearing_force") d.min_bearing_force = num();
    else if (key == "max_rattler_fraction") d.max_rattler_fraction = num();
    else if (key == "max_kinetic_energy") d.max_kinetic_energy = num();
    else if (key == "max_settle_time") d.max_settle_time = num();
    else throw std::runtime_error("unknown equilibrium key '" + key + "'");
}

Candidate parse_candidate(const std::string& text, const EquilibriumDef& base) {
    const size_t colon = text.find(':');
    Candidate c{text.substr(0, colon), base};
    if (colon == std::string::npos) return c;
    std::stringstream ss(text.substr(colon + 1));
    std::string kv;
    while (std::getline(ss, kv, ',')) {
        const size_t eq = kv.find('=');
        if (eq == std::string::npos) throw std::runtime_error("expected key=value, got '" + kv + "'");
        apply(c.def, kv.substr(0, eq), kv.substr(eq + 1));
    }
    return c;
}

// The study's candidates, as overrides of the pre-study default (window 1, |F| <
// 1e-3 mg, |v| < 1e-4, no sliding, no births or deaths, any touching contact bears).
std::vector<std::string> builtin_candidates() {
    const std::string old = "window=1,max_net_force=1e-3,max_speed=1e-4,min_bearing_force=0,max_kinetic_energy=0,"
                            "require_no_sliding=true,require_stable_contacts=true,require_at_rest=true,min_contacts=2,"
                            "max_settle_time=100";
    return {
        "default:" + old,
        "window05:" + old + ",window=0.5",
        "window02:" + old + ",window=0.2",
        "thresh10:" + old + ",max_net_force=1e-2,max_speed=1e-3",
        "thresh10_w02:" + old + ",max_net_force=1e-2,max_speed=1e-3,window=0.2",
        "loose:" + old + ",window=0.2,max_speed=3e-3,max_net_force=0.05,require_no_sliding=false,"
                         "require_stable_contacts=false",
        "ke6:" + old + ",window=0.2,max_kinetic_energy=1e-6,max_net_force=10,max_speed=10,"
                       "require_no_sliding=false,require_stable_contacts=false,min_contacts=0",
        "bear01:" + old + ",min_bearing_force=0.01",
        "bear1:" + old + ",min_bearing_force=0.1",
        "bear01_w02:" + old + ",min_bearing_force=0.01,window=0.2",
        "bear01_w05:" + old + ",min_bearing_force=0.01,window=0.5",
        "bear01_t10_w02:" + old + ",min_bearing_force=0.01,max_net_force=1e-2,max_speed=1e-3,window=0.2",
        "bear01_t10_w05:" + old + ",min_bearing_force=0.01,max_net_force=1e-2,max_speed=1e-3,window=0.5",
        "bear1_t10_w02:" + old + ",min_bearing_force=0.1,max_net_force=1e-2,max_speed=1e-3,window=0.2",
        "speed10:" + old + ",max_speed=1e-3",
        "speed10_w05:" + old + ",max_speed=1e-3,window=0.5",
        "speed10_w02:" + old + ",max_speed=1e-3,window=0.2",
        "bear01_speed10:" + old + ",min_bearing_force=0.01,max_speed=1e-3",
        "bear01_speed10_w05:" + old + ",min_bearing_force=0.01,max_speed=1e-3,window=0.5",
        "bear01_speed10_w02:" + old + ",min_bearing_force=0.01,max_speed=1e-3,window=0.2",
        "nospeed:" + old + ",max_speed=10",
        "nospeed_w05:" + old + ",max_speed=10,window=0.5",
        "nospeed_w02:" + old + ",max_speed=10,window=0.2",
        "rolling:" + old + ",require_at_rest=false",
        "rolling_w05:" + old + ",require_at_rest=false,window=0.5",
        "bear01_nospeed_w05:" + old + ",min_bearing_force=0.01,max_speed=10,window=0.5",
        "bear01_nospeed_w02:" + old + ",min_bearing_force=0.01,max_speed=10,window=0.2",
        "noslide:" + old + ",require_no_sliding=false",
        "noslide_w05:" + old + ",require_no_sliding=false,window=0.5",
        "bear01_noslide_w05:" + old + ",min_bearing_force=0.01,require_no_sliding=false,window=0.5",
        "bear01_speed10_noslide_w05:" + old + ",min_bearing_force=0.01,max_speed=1e-3,require_no_sliding=false,window=0.5",
        "bear01_nospeed_ke6_w05:" + old + ",min_bearing_force=0.01,max_speed=10,window=0.5,max_kinetic_energy=1e-6",
    };
}

// What the paired comparison measures on one configuration.
struct Measure {
    double phi = 0, psi6 = 0, in_arch = 0, fn_all = 0, fn_slab = 0, column = 0;
    int32_t contacts = 0, grain_contacts = 0, slab_contacts = 0;
    WallLoads walls;
    std::vector<std::array<int32_t, 3>> supports;  // per grain: count, the two supporting ids (sorted)
};

Measure measure(const Configuration& config, const PointDef& def, double slab_depth, double slab_width) {
    Measure m;
    const PackingFraction p = measure_packing_fraction(config, def.packing);
    m.phi = p.phi;
    m.column = p.column_height;
    m.psi6 = measure_bond_order(config, def.bond_order, p.slab_bottom, p.slab_top).mean_modulus;
    const Supports s = find_supports(config);
    const ArchStructure a = find_arches(config, s);
    const double n = std::max<double>(1.0, static_cast<double>(config.grains.size()));
    m.in_arch = a.grains_in_arches / n;
    m.supports.resize(config.grains.size());
    for (size_t g = 0; g < config.grains.size(); ++g) {
        const GrainSupport& gs = s.grains[g];
        int32_t x = gs.count > 0 ? gs.other[0] : INT32_MIN, y = gs.count > 1 ? gs.other[1] : INT32_MIN;
        if (x > y) std::swap(x, y);
        m.supports[g] = {gs.stable ? gs.count : -1, x, y};
    }
    const double surface = free_surface_height(config);
    double sum_all = 0, sum_slab = 0;
    for (const ContactState& c : config.contacts) {
        ++m.contacts;
        sum_all += c.normal_force;
        if (is_wall(c.j)) continue;
        ++m.grain_contacts;
        if (std::fabs((surface - c.pz) - slab_depth) <= 0.5 * slab_width) {
            ++m.slab_contacts;
            sum_slab += c.normal_force;
        }
    }
    m.fn_all = m.contacts ? sum_all / m.contacts : 0.0;  // = taps.csv mean_normal_force
    m.fn_slab = m.slab_contacts ? sum_slab / m.slab_contacts : NAN;  // = analysis all_fn
    m.walls = measure_wall_loads(config);
    return m;
}

double changed_supports(const Measure& a, const Measure& b) {
    int32_t k = 0;
    for (size_t g = 0; g < a.supports.size(); ++g) k += a.supports[g] != b.supports[g] ? 1 : 0;
    return a.supports.empty() ? 0.0 : static_cast<double>(k) / a.supports.size();
}

// One candidate watching the current tap, then its strict continuation.
struct Watch {
    Candidate cand;
    std::unique_ptr<EquilibriumDetector> det, strict;
    int64_t every = 1;            // base checks per own check
    bool done = false, strict_done = false;
    int64_t accept_step = -1, strict_step = -1;
    SettleOutcome outcome = SettleOutcome::Settling, strict_outcome = SettleOutcome::Settling;
    Measure at_accept;
    EquilibriumCheck check_at_accept;
    int64_t births_at_accept = 0, deaths_at_accept = 0;
};

// Forwards the pile's contact events to every detector that is watching.
struct FanOut : ContactObserver {
    std::vector<ContactObserver*> to;
    void on_contact_event(const ContactEvent& e) override {
        for (ContactObserver* o : to) o->on_contact_event(e);
    }
};

// When a condition first holds for good: the check after its last failure.
struct ForGood {
    int64_t last_false = -1;   // steps after the tap's start
    bool holds_now = false;
    void see(bool ok, int64_t at) {
        holds_now = ok;
        if (!ok) last_false = at;
    }
    // -1: fails at the last check (never held for good); else the first check of the final stretch.
    int64_t since(int64_t first_check, int64_t interval) const {
        if (!holds_now) return -1;
        return last_false < 0 ? first_check : last_false + interval;
    }
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"paired equilibrium study: every candidate criterion on the same settles (docs/equilibrium.md)"};
    int32_t grains = 512, taps = 20;
    double gamma = 4.93, box_width = 0.0, strict_cap = 20.0, slab_depth = 35.0, slab_width = 10.0;
    uint64_t seed = 1;
    std::string out, driver = "default", only;
    std::vector<std::string> extra;
    bool list = false;
    app.add_option("--grains", grains, "N");
    app.add_option("--box-width", box_width, "L [d] (default 12.39 sqrt(N/512))");
    app.add_option("--gamma", gamma, "Gamma");
    app.add_option("--taps", taps, "taps after the deposition");
    app.add_option("--seed", seed, "deposition seed");
    app.add_option("--strict-cap", strict_cap, "longest strict continuation after a candidate's decision [sqrt(d/g)]");
    app.add_option("--slab-depth", slab_depth, "depth of the F_n slab centre below the surface [d]");
    app.add_option("--slab-width", slab_width, "full width of the F_n slab [d]");
    app.add_option("--driver", driver, "candidate whose decision starts the next tap");
    app.add_option("--only", only, "comma-separated candidates to watch (default: all)");
    app.add_option("--candidate", extra,
                   "NAME:key=value,... an extra candidate: keys of /equilibrium over the pre-study default");
    app.add_option("--out", out, "output directory (paired.csv, trace.csv, capped.csv)");
    app.add_flag("--list", list, "print the candidates and exit");
    CLI11_PARSE(app, argc, argv);

    PointDef def;
    def.deposition.grain_count = grains;
    def.pile.box_width = box_width > 0 ? box_width : 12.39 * std::sqrt(grains / 512.0);
    def.deposition.seed = seed;
    def.gamma = gamma;
    std::vector<Candidate> cands;
    for (const std::string& t : builtin_candidates()) cands.push_back(parse_candidate(t, def.equilibrium));
    // An extra candidate overrides the pre-study default, as the built-in ones do.
    const EquilibriumDef pre_study = parse_candidate(builtin_candidates()[0], def.equilibrium).def;
    for (const std::string& t : extra) cands.push_back(parse_candidate(t, pre_study));
    if (!only.empty()) {
        std::vector<Candidate> kept;
        std::stringstream ss(only);
        std::string name;
        while (std::getline(ss, name, ','))
            for (const Candidate& c : cands)
                if (c.name == name) kept.push_back(c);
        cands = kept;
    }
    if (list) {
        for (const Candidate& c : cands) {
            const EquilibriumDef& e = c.def;
            std::printf("%-16s window %g F %g v %g slide %d stable %d min_contacts %d bearing %g KE %g cap %g\n",
                        c.name.c_str(), e.window, e.max_net_force, e.max_speed, e.require_no_sliding,
                        e.require_stable_contacts, e.min_contacts, e.min_bearing_force, e.max_kinetic_energy,
                        e.max_settle_time);
        }
        return 0;
    }
    if (out.empty()) {
        std::fprintf(stderr, "--out is required\n");
        return 2;
    }
    ::mkdir(out.c_str(), 0755);
    const double dt = def.pile.time_step;
    const EquilibriumDef old = parse_candidate(builtin_candidates()[0], def.equilibrium).def;
    EquilibriumDef strict = old;
    strict.window *= 2.0;
    strict.max_net_force /= 10.0;
    strict.max_speed /= 10.0;
    strict.max_settle_time = strict_cap;
    // Tracers: the pre-study default's thresholds, and the same with bearing contacts > 0.01 mg,
    // with a window that never ends.
    EquilibriumDef trace_def = old;
    trace_def.window = 1e4;
    trace_def.max_settle_time = 1e6;
    EquilibriumDef trace_bear = trace_def;
    trace_bear.min_bearing_force = 0.01;

    std::vector<Watch> watches(cands.size());
    int driver_index = -1;
    int64_t base = INT64_MAX;
    for (size_t k = 0; k < cands.size(); ++k) {
        watches[k].cand = cands[k];
        watches[k].det = std::make_unique<EquilibriumDetector>(cands[k].def, dt);
        base = std::min(base, watches[k].det->steps_per_check());
        if (cands[k].name == driver) driver_index = static_cast<int>(k);
    }
    if (driver_index < 0) {
        std::fprintf(stderr, "driver '%s' is not among the candidates\n", driver.c_str());
        return 2;
    }
    EquilibriumDetector probe(strict, dt);
    if (probe.steps_per_check() != base) {
        std::fprintf(stderr, "every candidate must check every %lld steps\n", static_cast<long long>(base));
        return 2;
    }
    for (Watch& w : watches) {
        if (w.det->steps_per_check() % base != 0) {
            std::fprintf(stderr, "%s: check interval not a multiple of the base one\n", w.cand.name.c_str());
            return 2;
        }
        w.every = w.det->steps_per_check() / base;
    }

    std::FILE* paired = std::fopen((out + "/paired.csv").c_str(), "w");
    std::FILE* trace = std::fopen((out + "/trace.csv").c_str(), "w");
    std::FILE* capped = std::fopen((out + "/capped.csv").c_str(), "w");
    if (!paired || !trace || !capped) {
        std::fprintf(stderr, "cannot write into %s\n", out.c_str());
        return 2;
    }
    std::fprintf(paired,
                 "grains,gamma,tap,candidate,steps,capped,strict_steps,strict_capped,extra_births,extra_deaths,"
                 "phi,dphi,contacts,dcontacts,grain_contacts,dgrain_contacts,supports_changed,in_arch,din_arch,"
                 "fn_all,dfn_all,fn_slab,dfn_slab,slab_contacts,floor_normal,dfloor_normal,left_normal,dleft_normal,"
                 "right_normal,dright_normal,left_shear,dleft_shear,right_shear,dright_shear,psi6,dpsi6,"
                 "max_speed,max_net_force,kinetic_energy,column_height\n");
    std::fprintf(trace,
                 "grains,gamma,tap,horizon_steps,default_steps,default_capped,first_check,force,speed,no_sliding,"
                 "no_births_deaths,rattler_fraction,all,ke_1e-6,ke_1e-8,ke_1e-10,bear_force,bear_speed,"
                 "bear_no_sliding,bear_no_births_deaths,bear_all,longest_broken_quiet,bear_longest_broken_quiet,observed_steps,"
                 "late_break\n");
    std::fprintf(capped,
                 "grains,gamma,tap,candidate,grain,height,speed,v,r_omega,contacts,normal_forces,sliding,"
                 "net_force,kinetic_energy\n");

    Pile pile(def.pile);
    deposit_dilute(pile, def.deposition);
    FanOut fan;
    pile.set_contact_observer(&fan);
    EquilibriumDetector tracer(trace_def, dt), tracer_b(trace_bear, dt);
    for (int32_t tap = 0; tap <= taps; ++tap) {
        const int64_t start = pile.step_count();
        int64_t earliest = start;
        if (tap > 0) {
            const BoxPulse pulse = BoxPulse::tap(def.gamma, pile.time(), def.frequency);
            pile.set_box_pulse(pulse);
            earliest = start + static_cast<int64_t>(std::ceil(pulse.duration() / dt));
        }
        for (Watch& w : watches) {
            w.det->begin(start, earliest);
            w.strict.reset();
            w.done = w.strict_done = false;
            w.accept_step = w.strict_step = -1;
        }
        tracer.begin(start, earliest);
        tracer_b.begin(start, earliest);
        PileState driver_state;
        ForGood f_force, f_speed, f_slide, f_stable, f_ratt, f_all, f_ke6, f_ke8, f_ke10;
        ForGood b_force, b_speed, b_slide, b_stable, b_all;
        int64_t broken = 0, broken_b = 0, first_check = -1;
        // The trace covers the settle up to the end of the driver's strict continuation;
        // after it only the break of the quiet stretch that was on at the driver's decision is followed.
        bool horizon = false;
        int64_t quiet_at_decision = -2, late_break = -1;
        std::string trace_line;
        int64_t n_checks = 0;
        while (true) {
            pile.step(base);
            ++n_checks;
            const int64_t step = pile.step_count(), at = step - start;
            const Configuration config = pile.configuration();
            // The tracers.
            // A quiet stretch that breaks again lasted from its first quiet check to the previous check.
            const int64_t s0 = tracer.state().quiet_since_step, s0b = tracer_b.state().quiet_since_step;
            tracer.evaluate(pile, config);
            tracer_b.evaluate(pile, config);
            if (!horizon) {
                if (s0 >= 0 && tracer.state().quiet_since_step < 0) broken = std::max(broken, step - base - s0);
                if (s0b >= 0 && tracer_b.state().quiet_since_step < 0) broken_b = std::max(broken_b, step - base - s0b);
            }
            if (quiet_at_decision >= 0 && late_break < 0 && tracer.state().quiet_since_step != quiet_at_decision)
                late_break = at;
            if (step >= earliest && !horizon) {
                if (first_check < 0) first_check = at;
                const EquilibriumCheck& c = tracer.last_check();
                const double n = static_cast<double>(config.grains.size());
                f_force.see(c.max_net_force < old.max_net_force, at);
                f_speed.see(c.max_speed < old.max_speed, at);
                f_slide.see(c.sliding_contacts == 0, at);
                f_stable.see(c.contact_changes == 0, at);
                f_ratt.see(c.rattlers <= old.max_rattler_fraction * n, at);
                f_all.see(c.quiet, at);
                f_ke6.see(c.kinetic_energy < 1e-6, at);
                f_ke8.see(c.kinetic_energy < 1e-8, at);
                f_ke10.see(c.kinetic_energy < 1e-10, at);
                const EquilibriumCheck& b = tracer_b.last_check();
                b_force.see(b.max_net_force < old.max_net_force, at);
                b_speed.see(b.max_speed < old.max_speed, at);
                b_slide.see(b.sliding_contacts == 0, at);
                b_stable.see(b.contact_changes == 0, at);
                b_all.see(b.quiet, at);
            }
            // The candidates and their strict continuations.
            bool all_done = true;
            for (size_t k = 0; k < watches.size(); ++k) {
                Watch& w = watches[k];
                if (!w.done && n_checks % w.every == 0) {
                    const SettleOutcome o = w.det->evaluate(pile, config);
                    if (o != SettleOutcome::Settling) {
                        w.done = true;
                        w.outcome = o;
                        w.accept_step = step;
                        w.at_accept = measure(config, def, slab_depth, slab_width);
                        w.check_at_accept = w.det->last_check();
                        const PileStats st = pile.stats();
                        w.births_at_accept = st.births_total;
                        w.deaths_at_accept = st.deaths_total;
                        w.strict = std::make_unique<EquilibriumDetector>(strict, dt);
                        w.strict->begin(step, step);
                        if (static_cast<int>(k) == driver_index) {
                            driver_state = pile.save_state();
                            quiet_at_decision = tracer.state().quiet_since_step;
                        }
                        if (o == SettleOutcome::Capped) {
                            const int32_t g = w.check_at_accept.fastest_grain;
                            if (g >= 0) {
                                const GrainState& gs = config.grains[static_cast<size_t>(g)];
                                std::string forces, slides;
                                int32_t nc = 0;
                                for (const ContactState& cs : config.contacts)
                                    if (cs.i == g || cs.j == g) {
                                        ++nc;
                                        char buf[48];
                                        std::snprintf(buf, sizeof buf, "%s%.3g", forces.empty() ? "" : ";",
                                                      cs.normal_force);
                                        forces += buf;
                                        slides += cs.sliding ? "1" : "0";
                                    }
                                double fx, fz, tq;
                                pile.net_force(g, fx, fz, tq);
                                std::fprintf(capped, "%d,%g,%d,%s,%d,%.3f,%.3e,%.3e,%.3e,%d,%s,%s,%.3e,%.3e\n",
                                             grains, gamma, tap, w.cand.name.c_str(), g, gs.z - config.box_z,
                                             w.check_at_accept.max_speed, std::hypot(gs.vx, gs.vz),
                                             0.5 * config.grain_diameter * std::fabs(gs.omega), nc, forces.c_str(),
                                             slides.c_str(), std::hypot(fx, fz), w.check_at_accept.kinetic_energy);
                                std::fflush(capped);
                            }
                        }
                    }
                }
                // The strict detector's first check is the one after the decision.
                if (w.done && !w.strict_done && w.accept_step < step) {
                    const SettleOutcome o = w.strict->evaluate(pile, config);
                    if (o != SettleOutcome::Settling) {
                        w.strict_done = true;
                        w.strict_outcome = o;
                        w.strict_step = step;
                        const Measure s = measure(config, def, slab_depth, slab_width);
                        const Measure& a = w.at_accept;
                        const PileStats st = pile.stats();
                        std::fprintf(
                            paired,
                            "%d,%g,%d,%s,%lld,%d,%lld,%d,%lld,%lld,%.10f,%.3e,%d,%d,%d,%d,%.6f,%.6f,%.3e,%.6f,%.3e,"
                            "%.6f,%.3e,%d,%.6f,%.3e,%.6f,%.3e,%.6f,%.3e,%.6f,%.3e,%.6f,%.3e,%.6f,%.3e,%.3e,%.3e,%.3e,"
                            "%.4f\n",
                            grains, gamma, tap, w.cand.name.c_str(), static_cast<long long>(w.accept_step - start),
                            w.outcome == SettleOutcome::Capped ? 1 : 0, static_cast<long long>(step - w.accept_step),
                            o == SettleOutcome::Capped ? 1 : 0,
                            static_cast<long long>(st.births_total - w.births_at_accept),
                            static_cast<long long>(st.deaths_total - w.deaths_at_accept), a.phi, s.phi - a.phi,
                            a.contacts, s.contacts - a.contacts, a.grain_contacts, s.grain_contacts - a.grain_contacts,
                            changed_supports(a, s), a.in_arch, s.in_arch - a.in_arch, a.fn_all, s.fn_all - a.fn_all,
                            a.fn_slab, s.fn_slab - a.fn_slab, a.slab_contacts, a.walls.floor.normal,
                            s.walls.floor.normal - a.walls.floor.normal, a.walls.left.normal,
                            s.walls.left.normal - a.walls.left.normal, a.walls.right.normal,
                            s.walls.right.normal - a.walls.right.normal, a.walls.left.shear,
                            s.walls.left.shear - a.walls.left.shear, a.walls.right.shear,
                            s.walls.right.shear - a.walls.right.shear, a.psi6, s.psi6 - a.psi6,
                            w.check_at_accept.max_speed, w.check_at_accept.max_net_force,
                            w.check_at_accept.kinetic_energy, a.column);
                        std::fflush(paired);
                    }
                }
                all_done = all_done && w.strict_done;
            }
            // Who receives contact events from now on: the detectors still deciding.
            fan.to.clear();
            fan.to.push_back(&tracer);
            fan.to.push_back(&tracer_b);
            for (Watch& w : watches) {
                if (!w.done) fan.to.push_back(w.det.get());
                else if (!w.strict_done) fan.to.push_back(w.strict.get());
            }
            const Watch& dw = watches[static_cast<size_t>(driver_index)];
            if (!horizon && dw.strict_done) {
                const Watch& d = dw;
                const int64_t iv = base;
            char line[1024];
            std::snprintf(line, sizeof line, "%d,%g,%d,%lld,%lld,%d,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,"
                                "%lld,%lld,%lld,%lld,",
                         grains, gamma, tap, static_cast<long long>(at),
                         static_cast<long long>(d.accept_step - start), d.outcome == SettleOutcome::Capped ? 1 : 0,
                         static_cast<long long>(first_check),
                         static_cast<long long>(f_force.since(first_check, iv)),
                         static_cast<long long>(f_speed.since(first_check, iv)),
                         static_cast<long long>(f_slide.since(first_check, iv)),
                         static_cast<long long>(f_stable.since(first_check, iv)),
                         static_cast<long long>(f_ratt.since(first_check, iv)),
                         static_cast<long long>(f_all.since(first_check, iv)),
                         static_cast<long long>(f_ke6.since(first_check, iv)),
                         static_cast<long long>(f_ke8.since(first_check, iv)),
                         static_cast<long long>(f_ke10.since(first_check, iv)),
                         static_cast<long long>(b_force.since(first_check, iv)),
                         static_cast<long long>(b_speed.since(first_check, iv)),
                         static_cast<long long>(b_slide.since(first_check, iv)),
                         static_cast<long long>(b_stable.since(first_check, iv)),
                         static_cast<long long>(b_all.since(first_check, iv)), static_cast<long long>(broken),
                         static_cast<long long>(broken_b));
            trace_line = line;
                horizon = true;
            }
            if (all_done) break;
        }
        std::fprintf(trace, "%s%lld,%lld\n", trace_line.c_str(), static_cast<long long>(pile.step_count() - start),
                     static_cast<long long>(late_break));
        std::fflush(trace);
        const Watch& d = watches[static_cast<size_t>(driver_index)];
        std::fprintf(stderr, "tap %d: observed %lld steps, driver %lld%s\n", tap,
                     static_cast<long long>(pile.step_count() - start), static_cast<long long>(d.accept_step - start),
                     d.outcome == SettleOutcome::Capped ? " (capped)" : "");
        // The chain goes on from the driver's decision.
        PileState s = driver_state;
        pile.restore_state(s);
    }
    pile.set_contact_observer(nullptr);
    std::fclose(paired);
    std::fclose(trace);
    std::fclose(capped);
    return 0;
}
