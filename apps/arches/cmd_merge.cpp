// `arches merge --out OUT DIR1 DIR2 ...`: joins the directories of a sweep run
// as shards (`arches run --shard i/n`) into one run directory, then recomputes
// the analysis from the saved configurations exactly as `arches analyze` does
// (docs/scale_out.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arches/merged_analysis.h"
#include "arches/run_merge.h"
#include "commands.h"

namespace arches::cli {

void add_merge_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("merge", "join the directories of a sharded sweep (run --shard i/n) into one run");
    struct Args {
        std::vector<std::string> inputs;
        std::string out;
        bool quiet = false, no_analysis = false;
        PointAnalysisDef analysis;  // pass the options the shards were run with
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("dirs", a->inputs, "the shards' run directories (every point exactly once)")->required();
    cmd->add_option("--out", a->out, "merged run directory (must be new or empty)")->required();
    cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
    cmd->add_flag("--no-analysis", a->no_analysis, "do not write analysis.json and the figure CSVs");
    add_analysis_options(cmd, a->analysis);
    cmd->callback([a]() {
        if (!a->no_analysis) validate(a->analysis);
        merge_runs(a->inputs, a->out, [&](const std::string& stage) {
            if (!a->no_analysis) write_merged_analysis(stage, a->analysis, "arches merge");
        });
        if (!a->quiet)
            std::fprintf(stderr, "arches merge: %zu directories merged into %s\n", a->inputs.size(), a->out.c_str());
    });
}

}  // namespace arches::cli
