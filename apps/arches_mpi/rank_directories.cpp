// The rank directories of an MPI sweep: layout, checks before a run, resume scan.
#include "rank_directories.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arches/checkpoint.h"
#include "arches/sweep.h"

namespace arches::mpi {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kManifest = "mpi.json";

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool empty_or_missing(const fs::path& p) {
    std::error_code ec;
    return !fs::exists(p, ec) || (fs::is_directory(p, ec) && fs::is_empty(p, ec));
}

// OUT holds the finished merge of this very scenario (what a completed run leaves).
bool holds_merged_run(const fs::path& out, const Scenario& sc) {
    if (read_text(out / "scenario.resolved.json") != sc.resolved.dump(2) + "\n") return false;
    const json s = json::parse(read_text(out / "summary.json"), nullptr, false);
    return s.is_object() && s.value("status", std::string()) == "complete" && s.value("shard", std::string()) == "0/1";
}

void check_manifest(const RankDirectories& dirs, const Scenario& sc) {
    const fs::path p = dirs.ranks / kManifest;
    const json m = json::parse(read_text(p), nullptr, false);
    if (!m.is_object() || !m.contains("ranks") || !m["ranks"].is_number_integer() || !m.contains("scenario_hash") ||
        !m["scenario_hash"].is_string())
        throw RunError(dirs.ranks.string() + ": not the rank directory of an arches_mpi run (no valid " + kManifest +
                       "); remove it or choose another --out");
    const int ranks = m["ranks"].get<int>();
    if (ranks != dirs.count)
        throw RunError(dirs.ranks.string() + ": this run was started on " + std::to_string(ranks) +
                       " ranks, not " + std::to_string(dirs.count) + "; resume it with mpirun -n " +
                       std::to_string(ranks) + " (each rank continues the points in its own rank_R/)");
    const std::string hash = m["scenario_hash"].get<std::string>();
    if (hash != sc.hash())
        throw RunError(dirs.ranks.string() + ": this run was started with another scenario (scenario_hash " + hash +
                       ", now " + sc.hash() + "); resume needs the same scenario and --set values");
}

}  // namespace

std::vector<std::string> RankDirectories::all_rank_dirs() const {
    std::vector<std::string> v;
    for (int r = 0; r < count; ++r) v.push_back(rank_dir(r).string());
    return v;
}

RankDirectories rank_directories(const std::string& out, int ranks) {
    RankDirectories d;
    d.out = fs::path(out).lexically_normal();
    if (!d.out.has_filename() && d.out.has_parent_path()) d.out = d.out.parent_path();  // "res/n512/" -> "res/n512"
    d.ranks = d.out.string() + ".ranks";
    d.count = ranks;
    return d;
}

Preparation prepare_rank_directories(const RankDirectories& dirs, const Scenario& sc, bool resume) {
    std::error_code ec;
    if (fs::exists(dirs.out, ec) && !fs::is_directory(dirs.out, ec))
        throw RunError(dirs.out.string() + ": --out exists and is not a directory");
    if (!empty_or_missing(dirs.out)) {
        if (!resume)
            throw RunError(dirs.out.string() + ": --out is not empty (add --resume to continue the run, or choose a "
                           "new directory)");
        if (holds_merged_run(dirs.out, sc)) return Preparation::AlreadyMerged;
        throw RunError(dirs.out.string() + ": --out is not empty and does not hold a finished run of this scenario; "
                       "arches_mpi merges only into a new or empty directory");
    }
    if (!empty_or_missing(dirs.ranks)) {
        if (!resume)
            throw RunError(dirs.ranks.string() + ": holds the ranks of an earlier arches_mpi run into " +
                           dirs.out.string() + " (add --resume to continue it, or remove it)");
        check_manifest(dirs, sc);
        return Preparation::Run;
    }
    fs::create_directories(dirs.ranks, ec);
    if (ec) throw RunError(dirs.ranks.string() + ": cannot create the rank directory: " + ec.message());
    const json manifest = {{"program", "arches_mpi"}, {"ranks", dirs.count}, {"scenario_hash", sc.hash()},
                           {"out", dirs.out.string()}};
    try {
        write_file_atomically((dirs.ranks / kManifest).string(), manifest.dump(2) + "\n");
    } catch (const std::exception& e) {
        throw RunError(dirs.ranks.string() + ": not writable: " + e.what());
    }
    return Preparation::Run;
}

std::vector<size_t> started_chains(const fs::path& run_dir, const Scenario& sc) {
    std::vector<size_t> v;
    std::error_code ec;
    for (size_t c = 0; c < sc.chain_count(); ++c)
        if (fs::is_directory(run_dir / chain_directory_name(chain_at(c, sc.gammas.size())), ec)) v.push_back(c);
    return v;
}

std::vector<size_t> unstarted_chains(const RankDirectories& dirs, const Scenario& sc) {
    std::vector<bool> started(sc.chain_count(), false);
    for (int r = 0; r < dirs.count; ++r)
        for (size_t c : started_chains(dirs.rank_dir(r), sc)) started[c] = true;
    std::vector<size_t> v;
    for (size_t c = 0; c < sc.chain_count(); ++c)
        if (!started[c]) v.push_back(c);
    return v;
}

}  // namespace arches::mpi
