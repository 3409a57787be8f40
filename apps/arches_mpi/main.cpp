// arches_mpi: `mpirun -n R arches_mpi run SCENARIO --out DIR ...` runs the
// sweep of `arches run` over R MPI ranks, one point per rank at a time, and
// merges the result into DIR (docs/scale_out.md, "MPI: one sweep point per
// rank"). Kept out of the `arches` CLI so that the library and `arches` never
// link MPI.
#include <mpi.h>

#include <cstdio>
#include <sstream>

#include "commands.h"  // add_analysis_options, shared with `arches run`
#include "mpi_run.h"

namespace {

int parse_and_run(int argc, char** argv, int rank) {
    CLI::App app{"arches_mpi: an arches sweep over MPI ranks (one Gamma point per rank at a time), merged at the end"};
    app.set_version_flag("--version", std::string("arches_mpi ") + ARCHES_VERSION);
    app.require_subcommand(1);
    auto* cmd = app.add_subcommand("run", "run a scenario's sweep over all ranks, then merge it into --out");
    arches::mpi::MpiRunArgs a;
    cmd->add_option("scenario", a.scenario, "scenario file (JSON, docs/scenario.md)")->required();
    cmd->add_option("--out", a.out, "merged run directory (new or empty; the ranks write into OUT.ranks/)")
        ->required();
    cmd->add_flag("--resume", a.resume, "continue an interrupted run (OUT.ranks/), or do nothing if OUT is finished");
    cmd->add_option("--set", a.sets, "override a scenario key: --set protocol.taps_record=20 (repeatable)");
    cmd->add_flag("--quiet,-q", a.quiet, "no progress on stderr");
    cmd->add_flag("--no-analysis", a.no_analysis, "do not write analysis.json and the figure CSVs into OUT");
    arches::cli::add_analysis_options(cmd, a.analysis);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (rank == 0) return app.exit(e);
        std::ostringstream sink;  // every rank parses the same argv: one copy of the message is enough
        return app.exit(e, sink, sink);
    }
    return arches::mpi::run_on_ranks(a);
}

}  // namespace

int main(int argc, char** argv) {
    // Rank 0 answers the other ranks from a second thread while its main thread
    // simulates; only one thread calls MPI at a time.
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    int code = 1;
    if (provided < MPI_THREAD_SERIALIZED) {
        if (rank == 0)
            std::fprintf(stderr, "arches_mpi: error: this MPI library does not provide MPI_THREAD_SERIALIZED, "
                                 "which arches_mpi needs (rank 0 hands out points from a second thread)\n");
    } else {
        code = parse_and_run(argc, argv, rank);
    }
    MPI_Finalize();
    return code;
}
