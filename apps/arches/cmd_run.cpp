// `arches run SCENARIO --out DIR [--jobs K] [--shard i/n] [--resume [--extend]] [--set k=v]... [--quiet]`
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "arches/analysis_files.h"
#include "arches/errors.h"
#include "arches/run_analysis.h"
#include "arches/run_directory_analysis.h"
#include "arches/scenario.h"
#include "arches/sweep.h"
#include "commands.h"

namespace arches::cli {
namespace {

// SIGINT / SIGTERM: the sweep finishes its current equilibrium checks, writes a
// checkpoint for every running chain and stops (RunOptions::interrupt).
std::atomic<int> g_signal{0};
extern "C" void on_stop_signal(int sig) { g_signal.store(sig); }

void catch_stop_signals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

void add_run_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "run a scenario: a sweep of tapping experiments over Gamma and replicas");
    struct Args {
        std::string scenario, out;
        int jobs = 0;
        bool resume = false, extend = false, quiet = false, allow_other_physics = false;
        std::vector<std::string> sets;
        std::string shard = "0/1";  // i/n: only the units u with u % n == i (docs/scale_out.md)
        bool no_analysis = false;   // analysis: arches, forces, stresses (cmd_analyze.cpp)
        PointAnalysisDef analysis;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("scenario", a->scenario, "scenario file (JSON, docs/scenario.md)")->required();
    cmd->add_option("--out", a->out, "output directory (must be new or empty, unless --resume)")->required();
    cmd->add_option("--jobs,-j", a->jobs, "worker threads for independent chains (0: all cores, at most 4096)");
    cmd->add_option("--shard", a->shard, "i/n: run only the chains c with c % n == i (then `arches merge`)");
    cmd->add_flag("--resume", a->resume, "continue the run in --out (a new run if --out is empty)");
    cmd->add_flag("--extend", a->extend,
                  "with --resume: the scenario may raise protocol.taps_record; every chain continues to the new "
                  "count, as if planned so (docs/outputs.md, \"Extending a run\")");
    cmd->add_flag("--allow-other-physics", a->allow_other_physics,
                  "with --resume: go on although this build's physics (or this machine's box motion) fingerprint differs from the one the run "
                  "recorded (its chains would join two arithmetics; docs/outputs.md, summary.json)");
    cmd->add_option("--set", a->sets, "override a scenario key: --set protocol.taps_record=20 (repeatable)");
    cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
    cmd->add_flag("--no-analysis", a->no_analysis, "do not write analysis.json and the figure CSVs");
    add_analysis_options(cmd, a->analysis);
    cmd->callback([a]() {
        // Before anything is read or written, and in one line like every option error
        // (CLI11's check printed two, with its own exit code); RunOptions::jobs is the
        // count itself.
        if (a->jobs < 0 || a->jobs > 4096)
            throw InvalidParameter("--jobs", std::to_string(a->jobs), "an integer 0 <= jobs <= 4096 (0: all cores)");
        if (a->extend && !a->resume)
            throw InvalidParameter("--extend", "set without --resume",
                                   "--extend together with --resume (it lengthens the chains of an existing run)");
        const Scenario sc = load_scenario(a->scenario, a->sets);
        RunOptions opt;
        opt.shard = parse_shard(a->shard);
        opt.out_dir = a->out;
        opt.jobs = a->jobs > 0 ? a->jobs : std::max(1u, std::thread::hardware_concurrency());
        opt.resume = a->resume;
        opt.extend = a->extend;
        opt.allow_other_physics = a->allow_other_physics;
        opt.quiet = a->quiet;
        opt.interrupt = &g_signal;
        // The analysis is fed every recorded configuration as the run goes (one
        // observer per chain, on that chain's thread) and written before the run
        // is marked complete; a resumed run recomputes it from the saved frames,
        // which hold the taps recorded before the resume too.
        std::unique_ptr<RunAnalysis> analysis;
        PointAnalysisDef def = a->analysis;
        // The bounds are the scenario's (like the per-tap table's psi6), the rule the option's.
        const ConvergenceRule rule = def.convergence.rule;
        def.convergence = sc.convergence;
        def.convergence.rule = rule;
        def.bond_order = sc.point.bond_order;
        if (!a->no_analysis) {
            validate(def);
            analysis = std::make_unique<RunAnalysis>(sc.gammas, sc.replicas, def);
            opt.observer_factory = [&analysis](const ChainId& c) { return analysis->chain_observer(c); };
            opt.on_complete = [&](const std::string& dir) {
                if (opt.resume && sc.output.configurations) {
                    write_analysis(dir, analyze_run_directory(dir, def));
                } else {
                    if (opt.resume)
                        std::fprintf(stderr, "arches: warning: resumed without saved configurations: analysis.json "
                                             "covers only the taps recorded after the resume\n");
                    write_analysis(dir, analysis->summarize());
                }
            };
        }
        catch_stop_signals();
        try {
            run_sweep(sc, opt);
        } catch (const RunInterrupted& e) {
            throw ExitWith(128 + e.signal(), std::string("arches: ") + e.what());
        }
    });
}

}  // namespace arches::cli
