// Merge of shard directories: validation, staging, merged summary, publish.
#include "arches/run_merge.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arches/checkpoint.h"
#include "arches/point_result.h"
#include "arches/run_lock.h"
#include "arches/scenario.h"

namespace arches {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kResolvedName = "scenario.resolved.json";

std::string read_text(const fs::path& p, const std::string& what) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw MergeError(p.parent_path().string() + ": not an arches run directory (no " + what + ")");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// One input: its resolved scenario (bytes) and summary.json.
struct ShardDir {
    fs::path dir;
    std::string resolved;
    json summary;
};

ShardDir load_input(const std::string& dir) {
    ShardDir in;
    in.dir = dir;
    std::error_code ec;
    if (!fs::is_directory(in.dir, ec)) throw MergeError(dir + ": not a directory");
    in.resolved = read_text(in.dir / kResolvedName, kResolvedName);
    const std::string text = read_text(in.dir / "summary.json", "summary.json");
    in.summary = json::parse(text, nullptr, false);
    if (!in.summary.is_object() || !in.summary.contains("points") || !in.summary["points"].is_array() ||
        !in.summary.contains("scenario_hash"))
        throw MergeError((in.dir / "summary.json").string() + ": malformed (expected the summary.json of `arches run`)");
    return in;
}

std::string chain_text(const json& point_entry, size_t replica) {
    std::ostringstream os;
    os << "point " << point_entry.value("index", -1) << " (Gamma = " << point_entry.value("gamma", 0.0)
       << "), replica " << replica;
    return os.str();
}

std::string point_label(const json& entry) {
    std::ostringstream os;
    os << "point " << entry.value("index", -1) << " (Gamma = " << entry.value("gamma", 0.0) << ", "
       << entry.value("directory", std::string("?")) << ")";
    return os.str();
}

/// The staging directory beside `out` (same file system, so the final rename is atomic).
fs::path staging_path(const fs::path& out) {
    const fs::path abs = fs::absolute(out).lexically_normal();
    const fs::path parent = abs.has_filename() ? abs.parent_path() : abs.parent_path().parent_path();
    const std::string name = abs.has_filename() ? abs.filename().string() : abs.parent_path().filename().string();
    return parent / ("." + name + ".merging-" + std::to_string(::getpid()));
}

}  // namespace

void merge_runs(const std::vector<std::string>& inputs, const std::string& out_name,
                const std::function<void(const std::string& staging_dir)>& finish) {
    const fs::path out(out_name);
    std::error_code ec;
    if (fs::exists(out, ec) && (!fs::is_directory(out, ec) || !fs::is_empty(out, ec)))
        throw MergeError(out_name + ": --out exists and is not empty; merge never overwrites (choose a new directory)");
    if (inputs.empty()) throw MergeError("no input directories to merge");

    // 1. Same resolved scenario everywhere.
    std::vector<ShardDir> shards;
    std::vector<std::unique_ptr<RunDirectoryLock>> locks;  // no input may change while it is merged
    for (const std::string& d : inputs) {
        // Locked before it is read, so that a run still writing it is reported as
        // such whatever it has written so far (a run that has just started has no
        // summary.json yet). A directory with neither file is no run: load_input
        // refuses it without leaving a lock file in it.
        if (fs::exists(fs::path(d) / kResolvedName, ec) || fs::exists(fs::path(d) / RunDirectoryLock::kFileName, ec)) {
            try {
                locks.push_back(std::make_unique<RunDirectoryLock>(d, "arches merge", RunDirectoryLock::Mode::Shared));
            } catch (const RunLockError& e) {
                throw MergeError(e.what());
            }
        }
        shards.push_back(load_input(d));
    }
    const ShardDir& first = shards.front();
    const std::string hash = first.summary["scenario_hash"].get<std::string>();
    const size_t n_points = first.summary["points"].size();
    for (const ShardDir& s : shards) {
        const std::string h = s.summary["scenario_hash"].get<std::string>();
        if (h != hash || s.resolved != first.resolved || s.summary["points"].size() != n_points)
            throw MergeError(s.dir.string() + ": comes from another scenario (scenario_hash " + h + ", but " +
                             first.dir.string() + " has " + hash +
                             "); merge needs shards of one scenario run with the same --set values");
    }

    // 2. Every chain (point, replica) finished in exactly one input.
    const size_t n_replicas = first.summary.value("replicas", 1);
    std::vector<std::vector<int>> owner(n_points, std::vector<int>(n_replicas, -1));
    auto replica_entry = [&](const ShardDir& s, size_t k, size_t r) -> const json& {
        const json& reps = s.summary["points"][k]["replicas"];
        if (!reps.is_array() || reps.size() != n_replicas)
            throw MergeError((s.dir / "summary.json").string() + ": " + point_label(s.summary["points"][k]) +
                             " does not list its " + std::to_string(n_replicas) + " replicas");
        return reps[r];
    };
    for (size_t s = 0; s < shards.size(); ++s) {
        const json& pts = shards[s].summary["points"];
        for (size_t k = 0; k < n_points; ++k)
            for (size_t r = 0; r < n_replicas; ++r) {
                const json& e = replica_entry(shards[s], k, r);
                if (e.value("status", std::string()) != "done") continue;
                const fs::path cdir = shards[s].dir / e.value("directory", std::string());
                if (!fs::exists(cdir / "chain.json", ec) || !fs::exists(cdir / "checkpoint.bin", ec))
                    throw MergeError(cdir.string() + ": summary.json says " + chain_text(pts[k], r) +
                                     " is done, but its chain.json or checkpoint.bin is missing");
                if (owner[k][r] >= 0)
                    throw MergeError(chain_text(pts[k], r) + " is in both " + shards[owner[k][r]].dir.string() +
                                     " and " + shards[s].dir.string() + "; each chain must come from exactly one input");
                owner[k][r] = static_cast<int>(s);
            }
    }
    for (size_t k = 0; k < n_points; ++k)
        for (size_t r = 0; r < n_replicas; ++r) {
            if (owner[k][r] >= 0) continue;
            std::string where;
            for (const ShardDir& s : shards) {
                const std::string st = replica_entry(s, k, r).value("status", std::string());
                if (st != "other shard" && st != "pending")
                    where += "; " + s.dir.string() + " has it " + st + " (finish it with `arches run ... --resume`)";
            }
            throw MergeError(chain_text(first.summary["points"][k], r) + " is finished in none of the inputs" + where);
        }

    // 3. Assemble in a staging directory, then publish by rename.
    const fs::path stage = staging_path(out);
    fs::remove_all(stage, ec);
    try {
        fs::create_directories(stage);
        write_file_atomically((stage / kResolvedName).string(), first.resolved);
        const Scenario sc = parse_scenario(json::parse(first.resolved), (first.dir / kResolvedName).string());
        json points = json::array();
        double wall = 0.0, cpu = 0.0;
        bool cpu_known = true;
        json from = json::array();
        for (const ShardDir& s : shards) {
            from.push_back(s.dir.string());
            wall += s.summary.value("session_wall_seconds", 0.0);
        }
        for (size_t k = 0; k < n_points; ++k) {
            json entry = first.summary["points"][k];
            json reps = json::array();
            std::vector<std::vector<TapRecord>> records;
            for (size_t r = 0; r < n_replicas; ++r) {
                const ShardDir& s = shards[static_cast<size_t>(owner[k][r])];
                const json& e = replica_entry(s, k, r);
                const std::string name = e.value("directory", std::string());
                fs::create_directories((stage / name).parent_path());
                fs::copy(s.dir / name, stage / name, fs::copy_options::recursive);
                fs::remove(stage / name / RunDirectoryLock::kFileName, ec);
                records.push_back(read_checkpoint((stage / name / "checkpoint.bin").string()).records);
                const json c = e.value("cpu_seconds", json(nullptr));
                cpu_known = cpu_known && c.is_number();
                if (c.is_number()) cpu += c.get<double>();
                reps.push_back(e);
            }
            const json pooled = pooled_point_result(sc, k, records);
            write_file_atomically((stage / entry.value("directory", std::string()) / "point.json").string(),
                                  pooled.dump(2) + "\n");
            entry["status"] = "done";
            entry["replicas"] = reps;
            entry["result"] = pooled;
            points.push_back(entry);
        }
        json summary = first.summary;
        summary["status"] = "complete";
        summary["shard"] = "0/1";  // the merged directory is a whole run (it can be resumed as one)
        summary["points"] = points;
        summary["merged_from"] = from;
        summary["session_wall_seconds"] = wall;  // sum over the inputs' sessions [s]
        summary["cpu_seconds"] = cpu_known ? json(cpu) : json(nullptr);  // sum over the chains [s]
        // One build's arithmetic (and one machine's box motion) for all, or each input's
        // (arches/physics_fingerprint.h).
        for (const char* key : {"physics_fingerprint", "box_motion_fingerprint"}) {
            json prints = json::array();
            for (const ShardDir& d : shards) prints.push_back(d.summary.value(key, json(nullptr)));
            if (std::any_of(prints.begin(), prints.end(), [&](const json& p) { return p != prints.front(); })) {
                summary.erase(key);
                summary[std::string(key) + "s"] = prints;  // in the order of merged_from
            }
        }
        summary.erase("message");
        write_file_atomically((stage / "summary.json").string(), summary.dump(2) + "\n");
        if (finish) finish(stage.string());
        if (fs::exists(out, ec)) fs::remove(out);  // empty (checked above)
        fs::rename(stage, out);
    } catch (const MergeError&) {
        fs::remove_all(stage, ec);
        throw;
    } catch (const std::exception& e) {
        fs::remove_all(stage, ec);
        throw MergeError(out_name + ": merge failed, nothing written: " + e.what());
    }
}

}  // namespace arches
