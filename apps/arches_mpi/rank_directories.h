// Where arches_mpi keeps the ranks' shards while a sweep runs, and the checks
// before a run (docs/scale_out.md, "MPI: one sweep point per rank"):
//
//   OUT/                  the merged run, written only when every point is done
//   OUT.ranks/mpi.json    number of ranks and scenario hash (checked on --resume)
//   OUT.ranks/rank_R/     rank R's run directory, a shard directory as written by
//                         `arches run --shard` (summary.json, point_NNN/replica_RRR/ of the
//                         chains rank R ran, "other shard" for the rest)
//
// OUT.ranks sits beside OUT, not inside it, so that OUT is exactly what a
// single-process `arches run` writes. No MPI in here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "arches/scenario.h"

namespace arches::mpi {

struct RankDirectories {
    std::filesystem::path out;    ///< --out, the merged run directory
    std::filesystem::path ranks;  ///< OUT.ranks
    int count = 1;                ///< number of ranks [-]

    std::filesystem::path rank_dir(int rank) const { return ranks / ("rank_" + std::to_string(rank)); }
    std::vector<std::string> all_rank_dirs() const;
};

RankDirectories rank_directories(const std::string& out, int ranks);

enum class Preparation {
    Run,            ///< run (or continue) the sweep, then merge
    AlreadyMerged,  ///< --resume of a finished run: OUT holds the merged sweep of this scenario
};

/// On rank 0 before any rank starts: OUT must be new or empty, and OUT.ranks new
/// or empty, unless --resume (then OUT.ranks must come from this scenario on
/// the same number of ranks). Creates OUT.ranks with its mpi.json. Throws
/// RunError naming the directory, what is wrong and what to do.
Preparation prepare_rank_directories(const RankDirectories& dirs, const Scenario& scenario, bool resume);

/// The chains (arches/chain.h: index c = r P + k) that have a directory in
/// `run_dir`: started there by an earlier session, so only the rank owning
/// run_dir can continue them.
std::vector<size_t> started_chains(const std::filesystem::path& run_dir, const Scenario& scenario);

/// The chains started in none of the rank directories, in chain order.
std::vector<size_t> unstarted_chains(const RankDirectories& dirs, const Scenario& scenario);

}  // namespace arches::mpi
