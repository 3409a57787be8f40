// `arches analyze DIR [--out DIR2] [...]`: recomputes every measurement of the
// paper from the configurations a run saved (DIR/point_*/configurations.bin),
// so a new analysis option needs no new simulation. Writes analysis.json and
// the figure CSVs (docs/outputs.md, "Analysis") into DIR or --out.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "arches/analysis_files.h"
#include "arches/run_directory_analysis.h"
#include "arches/run_lock.h"
#include "commands.h"

namespace arches::cli {

/// The analysis options shared by `arches analyze` (and usable by other commands).
void add_analysis_options(CLI::App* cmd, PointAnalysisDef& def) {
    cmd->add_option("--slab-depth", def.slab_depth, "depth of the force/stress slab centre below the surface [d]")
        ->capture_default_str();
    cmd->add_option("--slab-width", def.slab_width, "full width of the force/stress slab [d]")->capture_default_str();
    cmd->add_option("--depth-bin", def.depth_bin, "bin of the <F_n>(depth) profile [d]")->capture_default_str();
    cmd->add_option("--bootstrap", def.tail.bootstrap_replicates, "bootstrap replicates of the tail exponent (0: none)")
        ->capture_default_str();
    cmd->add_option("--bootstrap-block", def.tail.block_length, "taps per bootstrap block (0: from tau_int)")
        ->capture_default_str();
    cmd->add_option("--tail-threshold", def.tail.threshold, "tail starts at this multiple of the mean force")
        ->capture_default_str();
    cmd->add_option("--snapshot-tap", def.snapshot_tap, "tap kept for the Fig. 1 snapshot (-1: the last recorded)")
        ->capture_default_str();
    cmd->add_option("--phi-slab-fraction", def.packing.slab_fraction, "phi slab height / column height")
        ->capture_default_str();
    cmd->add_option("--skip-taps", def.skip_taps,
                    "recorded taps of every chain left out of the analysis (a further discard)")
        ->capture_default_str();
    cmd->add_option("--support-margin", def.support_margin_overlaps,
                    "near-tie margin of the supports, in mean grain-grain overlaps (0: the literal rule)")
        ->capture_default_str();
    cmd->add_option("--sample-bin-width", def.sample_bin_width,
                    "relative width of the log bins of the force/stress samples (a value moves by <= half of it)")
        ->capture_default_str();
    cmd->add_option("--sample-blocks", def.sample_blocks,
                    "tap blocks kept per force population for the tail bootstrap (even >= 2; 0: no interval)")
        ->capture_default_str();
    cmd->add_option_function<std::string>(
           "--convergence",
           [&def](const std::string& name) { def.convergence.rule = parse_convergence_rule(name, "--convergence"); },
           "when a point is steady: ensemble-no-resolved-drift (the replicas' mean change over the recorded "
           "taps is insignificant by a t-test over replicas, and not both resolved at 95 % and above the mean's "
           "sem), ensemble-stationary (insignificant and its estimate below the mean's sem), replicas-agree "
           "(split-R-hat below /convergence/max_rhat and no drift of the replica average) or "
           "each-replica-stationary (every replica's own drift test); docs/outputs.md, Convergence")
        ->check(CLI::IsMember(
            {"ensemble-no-resolved-drift", "ensemble-stationary", "replicas-agree", "each-replica-stationary"}))
        ->default_str(convergence_rule_name(def.convergence.rule));
    cmd->add_option("--series-capacity", def.series_capacity,
                    "entries kept per tap series (even >= 2); beyond it neighbouring taps merge")
        ->capture_default_str();
}

void add_analyze_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("analyze", "recompute arches, forces and stresses from a run's saved configurations");
    struct Args {
        std::string dir, out;
        bool quiet = false;
        PointAnalysisDef def;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("dir", a->dir, "run directory (written by `arches run` with output.configurations = true)")
        ->required();
    cmd->add_option("--out", a->out, "where to write analysis.json and the CSVs (default: DIR)");
    cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
    add_analysis_options(cmd, a->def);
    cmd->callback([a]() {
        validate(a->def);
        const std::string out = a->out.empty() ? a->dir : a->out;
        // A run being written is neither read (its chains are being appended to)
        // nor written into: the lock of a run directory (arches/run_lock.h), held
        // exclusive when the analysis goes into DIR, shared when it only reads DIR.
        // Only a run directory gets a lock file; anything else is refused below.
        namespace fs = std::filesystem;
        std::error_code ec;
        std::unique_ptr<RunDirectoryLock> lock;
        if (fs::exists(fs::path(a->dir) / "scenario.resolved.json", ec)) {
            const bool into_run = a->out.empty() || fs::equivalent(a->out, a->dir, ec);
            lock = std::make_unique<RunDirectoryLock>(
                a->dir, "arches analyze", into_run ? RunDirectoryLock::Mode::Exclusive : RunDirectoryLock::Mode::Shared);
        }
        const std::vector<PointResult> points =
            analyze_run_directory(a->dir, a->def, [&](const std::string& point_dir, int64_t frames) {
                if (!a->quiet)
                    std::fprintf(stderr, "arches analyze: %s: %lld configurations\n", point_dir.c_str(),
                                 static_cast<long long>(frames));
            });
        write_analysis(out, points);
        if (!a->quiet) std::fprintf(stderr, "arches analyze: wrote %s/analysis.json\n", out.c_str());
    });
}

}  // namespace arches::cli
