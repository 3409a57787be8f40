// The three phases of an MPI sweep: set-up (agreed by all ranks), the points,
// the merge on rank 0.
#include "mpi_run.h"

#include <mpi.h>

#include <cstdio>
#include <deque>
#include <memory>

#include "arches/errors.h"
#include "arches/merged_analysis.h"
#include "arches/run_merge.h"
#include "arches/scenario.h"
#include "arches/sweep.h"
#include "mpi_collective.h"
#include "point_dispatch.h"
#include "rank_directories.h"

namespace arches::mpi {
namespace {

struct World {
    int rank = 0, size = 1;
};

// This rank's share of the sweep, in its own rank directory: first the points
// an earlier session started there (only this rank has their checkpoints),
// then free points from rank 0's pool until none is left. Returns false (after
// printing why) if this rank's sweep failed.
bool run_points(const Scenario& sc, const RankDirectories& dirs, const MpiRunArgs& a, const World& w,
                const std::vector<size_t>& free_points) {
    // Rank 0 must serve the pool even if its own sweep fails at once, or the
    // other ranks would wait for an answer forever.
    std::unique_ptr<PointPool> pool;
    std::unique_ptr<Dispatcher> dispatcher;
    if (w.rank == 0) {
        pool = std::make_unique<PointPool>(free_points);
        if (w.size > 1) dispatcher = std::make_unique<Dispatcher>(*pool, w.size);
    }
    bool ok = true;
    try {
        RunOptions opt;
        opt.out_dir = dirs.rank_dir(w.rank).string();
        opt.jobs = 1;  // one point per rank at a time: run one rank per core
        opt.resume = a.resume;
        opt.quiet = a.quiet;
        opt.assignment = "mpi rank " + std::to_string(w.rank) + " of " + std::to_string(w.size);
        const std::vector<size_t> started = started_chains(opt.out_dir, sc);
        std::deque<size_t> own(started.begin(), started.end());
        opt.next_chain = [&](size_t& k) {
            if (!own.empty()) {
                k = own.front();
                own.pop_front();
                return true;
            }
            return w.rank == 0 ? pool->take(k) : request_point(k);
        };
        run_sweep(sc, opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "arches_mpi: error: rank %d: %s\n", w.rank, e.what());
        ok = false;
    }
    if (w.rank == 0) {
        if (!ok) pool->fail();  // the others stop after their current point
        if (dispatcher) dispatcher->join();
    } else {
        report_finished(ok);
    }
    return ok;
}

}  // namespace

int run_on_ranks(const MpiRunArgs& a) {
    World w;
    MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &w.size);

    // 1. Set-up: every rank reads the scenario (the same file, so the same
    // error); rank 0 alone checks and creates the directories.
    Scenario sc;
    const RankDirectories dirs = rank_directories(a.out, w.size);
    Preparation prep = Preparation::Run;
    std::vector<size_t> free_points;
    int code = 0;
    std::string message;
    try {
        sc = load_scenario(a.scenario, a.sets);
        if (!a.no_analysis) validate(a.analysis);
        if (sc.start == StartMode::Previous)
            throw RunError(sc.source + ": the scenario key /protocol/start is \"previous\" (each point starts from "
                           "the pile of the point before), so the sweep cannot be split over MPI ranks; use start = "
                           "\"fresh\" or run it with `arches run`");
        if (w.rank == 0) {
            prep = prepare_rank_directories(dirs, sc, a.resume);
            if (prep == Preparation::Run) free_points = unstarted_chains(dirs, sc);
        }
    } catch (const InvalidParameter& e) {
        code = 2;
        message = e.what();
    } catch (const std::exception& e) {
        code = 1;
        message = e.what();
    }
    if (const int c = agree_on_exit_code(code, message)) return c;
    int merged = prep == Preparation::AlreadyMerged ? 1 : 0;
    MPI_Request req;
    MPI_Ibcast(&merged, 1, MPI_INT, 0, MPI_COMM_WORLD, &req);
    wait_politely(req);
    if (merged) {
        if (w.rank == 0 && !a.quiet)
            std::fprintf(stderr, "arches_mpi: nothing to do: %s holds the finished run of this scenario\n",
                         dirs.out.c_str());
        return 0;
    }

    // 2. The points.
    const bool ok = run_points(sc, dirs, a, w, free_points);
    if (const int failed = count_failed_ranks(!ok)) {
        if (w.rank == 0)
            std::fprintf(stderr, "arches_mpi: error: the sweep failed on %d of %d ranks (see above); nothing was "
                                 "merged into %s; finished points and checkpoints are kept in %s: fix the cause and "
                                 "run again with --resume\n", failed, w.size, dirs.out.c_str(), dirs.ranks.c_str());
        return 1;
    }

    // 3. The merge, with the code of `arches merge` (every point exactly once,
    // staged, published by rename; OUT is never overwritten).
    code = 0;
    message.clear();
    if (w.rank == 0) {
        try {
            merge_runs(dirs.all_rank_dirs(), dirs.out.string(), [&](const std::string& stage) {
                if (!a.no_analysis) write_merged_analysis(stage, a.analysis, "arches_mpi");
            });
        } catch (const std::exception& e) {
            code = 1;
            message = e.what();
        }
    }
    if (const int c = agree_on_exit_code(code, message)) return c;
    if (w.rank == 0 && !a.quiet)
        std::fprintf(stderr, "arches_mpi: %zu chains on %d ranks merged into %s (rank directories kept in %s)\n",
                     sc.chain_count(), w.size, dirs.out.c_str(), dirs.ranks.c_str());
    return 0;
}

}  // namespace arches::mpi
