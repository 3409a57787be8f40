// The sweep scheduler: run directory, workers, checkpoints, progress, summary.
#include "arches/sweep.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <time.h>

#include "arches/checkpoint.h"
#include "arches/errors.h"
#include "arches/point_result.h"
#include "arches/physics_fingerprint.h"
#include "arches/run_extension.h"
#include "arches/run_lock.h"
#include "arches/run_outputs.h"

namespace arches {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kResolvedName = "scenario.resolved.json";
// A chain's checkpoint at the end of its discarded taps (resume_checkpoint).
constexpr const char* kDiscardedCheckpointName = "checkpoint.discarded.bin";
// summary.json shows the chains' progress (taps settled) at least this often while they run [s].
constexpr double kSummaryInterval = 10.0;

// CPU time of the calling thread [s].
double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string format_duration(double s) {
    char buf[32];
    if (s < 0 || !std::isfinite(s)) return "?";
    if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
    else if (s < 7200) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
    else std::snprintf(buf, sizeof buf, "%.0fh%02.0fm", std::floor(s / 3600), std::fmod(s / 60, 60));
    return buf;
}

// A directory counts as empty if it holds nothing but its own lock file.
bool empty_run_directory(const fs::path& dir) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().filename() != RunDirectoryLock::kFileName) return false;
    return true;
}

// A checkpoint that cannot be read (corrupt, truncated, another format): the
// failure message must not call it "the last good checkpoint".
class UnusableCheckpoint : public RunError {
public:
    using RunError::RunError;
};

struct ChainStatus {
    std::string status = "pending";  // pending, running, done, failed, other shard
    std::string message;
    int32_t taps_done = 0;           // settled taps incl. the deposition
    int32_t capped = 0;
    double wall_seconds = 0.0;
    double cpu_seconds = 0.0;        // negative: unknown (PointCheckpoint::cpu_seconds)
    json result;                     // chain.json when done

    // The chain's wall and CPU time so far, as its checkpoint counts them.
    void take_costs(const PointCheckpoint& ck) {
        wall_seconds = ck.wall_seconds;
        cpu_seconds = ck.cpu_seconds;
    }
};

// The status of a point from its replicas' (docs/outputs.md, summary.json).
std::string point_status(const std::vector<ChainStatus>& replicas) {
    std::map<std::string, int> n;
    for (const ChainStatus& c : replicas) ++n[c.status];
    const int m = static_cast<int>(replicas.size());
    if (n["failed"] > 0) return "failed";
    if (n["running"] > 0) return "running";
    for (const char* s : {"done", "pending", "other shard"})
        if (n[s] == m) return s;
    return "partial";
}

class Sweep {
public:
    Sweep(const Scenario& sc, const RunOptions& opt)
        : sc_(sc), opt_(opt), dir_(opt.out_dir), points_(sc.gammas.size(), std::vector<ChainStatus>(
                                                     static_cast<size_t>(sc.replicas))),
          pooled_(sc.gammas.size()) {}

    void run() {
        const bool chained = sc_.start == StartMode::Previous;
        if (chained && opt_.next_chain)
            throw RunError("the scenario key /protocol/start is \"previous\" (each chain starts from the pile of the "
                           "point before), so its chains cannot be handed out one by one; use start = \"fresh\"");
        if (chained && opt_.shard.count > sc_.replicas)
            throw RunError("--shard " + opt_.shard.str() + ": the scenario key /protocol/start is \"previous\" (each "
                           "chain starts from the pile of the same replica at the point before), so a shard runs "
                           "whole replicas, and /protocol/replicas = " + std::to_string(sc_.replicas) +
                           " cannot be split " + std::to_string(opt_.shard.count) + " ways");
        prepare_directory();
        RunDirectoryLock lock(dir_.string(), "arches run");
        check_physics();  // before check_resumable, which records an extension
        check_resumable();
        start_ = Clock::now();
        // The units of work: chains, or with start = "previous" whole replica sequences.
        const size_t units = chained ? static_cast<size_t>(sc_.replicas) : sc_.chain_count();
        std::vector<size_t> mine;
        for (size_t u = 0; u < units; ++u) {
            if (opt_.shard.contains(u) && !opt_.next_chain) {
                mine.push_back(u);
            } else {
                for (const ChainId& id : chains_of_unit(u)) status(id).status = "other shard";  // until handed out
            }
        }
        write_summary("running");
        const int jobs = std::max(1, opt_.next_chain ? opt_.jobs : std::min<int>(opt_.jobs, static_cast<int>(mine.size())));
        std::atomic<size_t> next{0};
        auto take = [&](size_t& u) {
            if (opt_.next_chain) return take_next_chain(u);
            const size_t i = next++;
            if (i >= mine.size()) return false;
            u = mine[i];
            return true;
        };
        auto worker = [&] {
            for (size_t u = 0; !stop_ && take(u);) run_unit_guarded(u);
        };
        std::vector<std::thread> pool;
        for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
        worker();
        for (auto& t : pool) t.join();
        if (!failure_.empty()) throw RunError(final_summary("failed", failure_));
        if (interrupted()) {
            const int sig = opt_.interrupt->load();
            throw RunInterrupted(final_summary("interrupted", interruption_message()), sig);
        }
        if (opt_.on_complete) {
            try {
                opt_.on_complete(dir_.string());
            } catch (const std::exception& e) {
                failure_ = std::string("the simulation finished, but writing its analysis failed: ") + e.what();
                throw RunError(final_summary("failed", failure_));
            }
        }
        write_summary("complete");
        if (!opt_.quiet) std::fprintf(stderr, "arches: run complete: %s\n", (dir_ / "summary.json").c_str());
    }

private:
    // Writes the summary of a run that stops with `message`, and returns the
    // message. On a full disk the summary often fails too; the stop's own
    // cause (e.g. the checkpoint that could not be written) must stay first
    // in what the user reads, followed by why summary.json is out of date.
    std::string final_summary(const std::string& status, std::string message) {
        try {
            write_summary(status);
        } catch (const std::exception& e) {
            message += "; summary.json could not be marked " + status + ": " + e.what();
        }
        return message;
    }

    ChainStatus& status(const ChainId& id) { return points_[id.point][static_cast<size_t>(id.replica)]; }
    double gamma(const ChainId& id) const { return sc_.gammas[id.point]; }
    bool interrupted() const { return opt_.interrupt && opt_.interrupt->load() != 0; }

    std::vector<ChainId> chains_of_unit(size_t u) const {
        if (sc_.start != StartMode::Previous) return {chain_at(u, sc_.gammas.size())};
        std::vector<ChainId> v;
        for (size_t k = 0; k < sc_.gammas.size(); ++k) v.push_back({k, static_cast<int32_t>(u)});
        return v;
    }

    // The label recorded as "shard" in summary.json: i/n, or the dynamic assignment's.
    std::string shard_label() const { return opt_.next_chain ? opt_.assignment : opt_.shard.str(); }

    std::string interruption_message() const {
        std::string where;
        for (size_t k = 0; k < points_.size(); ++k)
            for (size_t r = 0; r < points_[k].size(); ++r)
                if (points_[k][r].status == "running") {
                    char buf[128];
                    std::snprintf(buf, sizeof buf, "%spoint %zu replica %zu after %d settled taps",
                                  where.empty() ? "" : ", ", k, r, points_[k][r].taps_done);
                    where += buf;
                }
        return "interrupted" + (where.empty() ? std::string() : " at " + where) +
               "; every chain has its checkpoint: resume with `arches run SCENARIO --out " + dir_.string() +
               " --resume` and the same --set and --shard options";
    }

    // One chain from RunOptions::next_chain (serialised). A throwing source, or a
    // chain outside the sweep or handed out twice, stops the run like a failed chain.
    bool take_next_chain(size_t& c) {
        std::lock_guard<std::mutex> lock(mutex_);
        std::string error;
        try {
            if (!opt_.next_chain(c)) return false;
            if (c >= sc_.chain_count() || status(chain_at(c, sc_.gammas.size())).status != "other shard")
                error = "chain " + std::to_string(c) + " was handed out, but it is not a free chain of this sweep";
        } catch (const std::exception& e) {
            error = std::string("cannot get the next chain: ") + e.what();
        }
        if (!error.empty()) {
            if (failure_.empty()) failure_ = error;
            stop_ = true;
            return false;
        }
        status(chain_at(c, sc_.gammas.size())).status = "pending";
        return true;
    }

    void prepare_directory() {
        std::error_code ec;
        const bool exists = fs::exists(dir_, ec);
        if (exists && !fs::is_directory(dir_, ec)) throw RunError(dir_.string() + ": --out exists and is not a directory");
        if (exists && !empty_run_directory(dir_) && !opt_.resume)
            throw RunError(dir_.string() + ": --out is not empty (add --resume to continue the run in it, or choose a new directory)");
        fs::create_directories(dir_, ec);
        if (ec) throw RunError(dir_.string() + ": cannot create --out directory: " + ec.message());
    }

    // Under the lock: a new run writes its resolved scenario; a resumed one must
    // find the same scenario and the same shard.
    void check_resumable() {
        const std::string resolved = sc_.resolved.dump(2) + "\n";
        if (empty_run_directory(dir_)) {
            try {
                write_file_atomically((dir_ / kResolvedName).string(), resolved);
            } catch (const std::exception& e) {
                throw RunError(dir_.string() + ": --out is not writable: " + e.what());
            }
            return;
        }
        if (!opt_.resume)  // another process filled it between our check and the lock
            throw RunError(dir_.string() + ": --out is not empty (add --resume to continue the run in it, or choose a new directory)");
        std::ifstream in(dir_ / kResolvedName, std::ios::binary);
        if (!in) throw RunError(dir_.string() + ": not an arches run directory (no " + kResolvedName + "), refusing to resume into it");
        std::stringstream have;
        have << in.rdbuf();
        if (have.str() != resolved) {
            const json was = json::parse(have.str(), nullptr, false);
            if (was.is_discarded())
                throw RunError((dir_ / kResolvedName).string() + ": not valid JSON; it is the scenario this run was "
                               "started with, so the run cannot be resumed without it");
            const ExtensionPlan plan = plan_extension(dir_.string(), was, sc_, opt_.extend);
            check_resumed_shard();
            if (plan.extends) {
                record_extension(dir_.string(), was, plan);
                write_file_atomically((dir_ / kResolvedName).string(), resolved);
                if (!opt_.quiet)
                    std::fprintf(stderr, "arches: %s: extended from %d to %d recorded taps per chain\n",
                                 dir_.string().c_str(), plan.taps_record_before, plan.taps_record_after);
            }
        } else {
            check_resumed_shard();
        }
        earlier_hashes_ = earlier_scenario_hashes(dir_.string());
    }

    // This build's arithmetic on the scenario against the one that began the run
    // (arches/physics_fingerprint.h): a resume must not join two in one chain. A run
    // begun before fingerprints were recorded is checked from this sitting on; a
    // complete run resumed without --extend simulates nothing and keeps its own.
    void check_physics() {
        fingerprint_ = fingerprint_text(physics_fingerprint(sc_));
        box_motion_ = fingerprint_text(box_motion_fingerprint(sc_.point.trigonometry));
        std::ifstream in(dir_ / "summary.json", std::ios::binary);
        if (!in) return;  // a new run, or one killed before its first summary
        const json s = json::parse(in, nullptr, false);
        if (!s.is_object()) return;
        earlier_fingerprints_ = s.value("earlier_physics_fingerprints", json::array());
        earlier_box_motions_ = s.value("earlier_box_motion_fingerprints", json::array());
        check_fingerprint(s, "physics_fingerprint", fingerprint_, earlier_fingerprints_,
                          "this build computes the scenario's chains with other numbers than the build that began "
                          "the run");
        check_fingerprint(s, "box_motion_fingerprint", box_motion_, earlier_box_motions_,
                          "this machine's maths library computes the box's motion in a tap with other numbers than "
                          "the machine that began the run (glibc picks sin and cos by the CPU: "
                          "arches/physics_fingerprint.h; a run begun with /protocol/trigonometry = \"portable\" "
                          "does not depend on it)");
    }

    // One recorded fingerprint `key` against this build's and machine's `mine`: equal,
    // or not recorded (a run begun before it was: checked from this sitting on), is
    // fine; a complete run resumed without --extend simulates nothing and keeps its
    // own; otherwise refused unless --allow-other-physics, which records the replaced one.
    void check_fingerprint(const json& s, const char* key, std::string& mine, json& earlier, const char* why) {
        const auto it = s.find(key);
        if (it == s.end() || !it->is_string() || it->get<std::string>() == mine) return;
        const std::string was = it->get<std::string>();
        if (s.value("status", std::string()) == "complete" && !opt_.extend) {
            mine = was;  // nothing is simulated: the run stays the work of the build that made it
            return;
        }
        if (!opt_.allow_other_physics)
            throw RunError(dir_.string() + ": summary.json's " + key + " is " + was + ", but this build's is " + mine +
                           ": " + why + ", so a resumed chain would join the two. Resume it with that build (on such "
                           "a machine), or pass --allow-other-physics to go on with this one (recorded in summary.json)");
        earlier.push_back(was);
        if (!opt_.quiet)
            std::fprintf(stderr, "arches: %s: %s %s replaces %s (--allow-other-physics)\n", dir_.string().c_str(), key,
                         mine.c_str(), was.c_str());
    }

    // A shard's directory holds only its own chains: resuming it as another shard
    // would mix assignments. summary.json without "shard" is a whole run (0/1).
    void check_resumed_shard() const {
        std::ifstream in(dir_ / "summary.json", std::ios::binary);
        if (!in) return;  // killed before the first summary: nothing to compare
        const json s = json::parse(in, nullptr, false);
        const std::string was = s.is_object() && s.contains("shard") && s["shard"].is_string()
                                    ? s["shard"].get<std::string>() : "0/1";
        if (was != shard_label())
            throw RunError(dir_.string() + ": this run was started with --shard " + was + ", not --shard " +
                           shard_label() + "; resume it with the same --shard");
    }

    void run_unit_guarded(size_t u) {
        for (const ChainId& id : chains_of_unit(u)) {
            if (stop_ || interrupted()) return;
            try {
                run_chain(id);
            } catch (const UnusableCheckpoint& e) {
                fail(id, e.what(), false);
                return;
            } catch (const std::exception& e) {
                fail(id, e.what(), true);
                return;
            }
        }
    }

    // Marks chain `id` failed and stops the run; names its checkpoint only if
    // one exists and could be read (`checkpoint_good`).
    void fail(const ChainId& id, const std::string& what, bool checkpoint_good) {
        std::lock_guard<std::mutex> lock(mutex_);
        ChainStatus& st = status(id);
        st.status = "failed";
        st.message = chain_label(id, gamma(id)) + ": " + what;
        const fs::path ck = dir_ / chain_directory_name(id) / "checkpoint.bin";
        const fs::path discarded = dir_ / chain_directory_name(id) / kDiscardedCheckpointName;
        std::error_code ec;
        std::string where;
        if (checkpoint_good && fs::exists(ck, ec))
            where = "; its last good checkpoint is kept in " + ck.string() + " (resume with --resume)";
        else if (checkpoint_good && fs::exists(discarded, ec))
            where = "; its checkpoint at the end of its discarded taps is kept in " + discarded.string();
        else if (checkpoint_good)
            where = "; it had written no checkpoint yet";
        if (failure_.empty()) failure_ = st.message + where;
        stop_ = true;
    }

    // The checkpoint chain `id` resumes from: checkpoint.bin when the outputs it
    // continues (taps.csv, configurations.bin, the dump) hold at least the bytes it
    // counts; otherwise the chain's checkpoint at the end of its discarded taps
    // (checkpoint.discarded.bin), from which its recorded taps run again to the same
    // bytes. That is how a run directory copied without its large files (the
    // progress published between sittings, tools/publish_results.py --progress)
    // goes on on another machine. The chain's results (chain.json, point.json) are
    // then removed, as they are written again when it finishes.
    PointCheckpoint resume_checkpoint(const ChainId& id, const fs::path& cdir) {
        const fs::path ck_path = cdir / "checkpoint.bin";
        const fs::path discarded_path = cdir / kDiscardedCheckpointName;
        auto read = [&](const fs::path& path) {
            PointCheckpoint ck;
            try {
                ck = read_checkpoint(path.string());
            } catch (const std::exception& e) {
                // A damaged checkpoint.bin beside a good milestone: say how to go on from the
                // milestone rather than from the start, but leave the choice (and the file) to the user.
                const bool milestone = path == ck_path && fs::exists(discarded_path);
                throw UnusableCheckpoint(
                    std::string(e.what()) + "; the chain cannot be resumed from it (" +
                    (milestone ? "delete " + path.string() + " to run its recorded taps again from " +
                                     discarded_path.string() + ", or "
                               : std::string("")) +
                    "delete " + cdir.string() + " to run this chain again from its start)");
            }
            const bool earlier = earlier_hashes_.count(ck.scenario_hash) > 0;  // written before an extension
            if (ck.point != static_cast<int32_t>(id.point) || ck.replica != id.replica)
                throw RunError(path.string() + ": belongs to another chain");
            if (ck.scenario_hash != sc_.hash() && !earlier)
                throw RunError(path.string() + ": belongs to another scenario (written for scenario hash " +
                               ck.scenario_hash + ", this run's is " + sc_.hash() +
                               (fs::exists(dir_ / "extensions.json") ? ", and extensions.json names no such earlier one)"
                                                                      : "; a checkpoint written before an extension is "
                                                                        "this run's only with the run's extensions.json)"));
            return ck;
        };
        std::string gap = "it has no checkpoint.bin";
        if (fs::exists(ck_path)) {
            const PointCheckpoint ck = read(ck_path);
            gap = missing_output(cdir, ck);
            if (gap.empty()) return ck;
        }
        if (!fs::exists(discarded_path))
            throw RunError(cdir.string() + ": " + gap + ", and no " + kDiscardedCheckpointName +
                           " to run its recorded taps again from (delete the directory to run this chain again from "
                           "its start)");
        const PointCheckpoint ck = read(discarded_path);
        const std::string still = missing_output(cdir, ck);
        if (!still.empty()) throw RunError(cdir.string() + ": " + still);
        if (!opt_.quiet)
            std::fprintf(stderr, "arches: %s: %s; its recorded taps run again from %s (the end of tap %d)\n",
                         chain_label(id, gamma(id)).c_str(), gap.c_str(), kDiscardedCheckpointName,
                         ck.records.empty() ? 0 : ck.records.back().tap);
        std::error_code ec;
        fs::remove(cdir / "chain.json", ec);
        fs::remove(dir_ / point_directory_name(id.point) / "point.json", ec);
        return ck;
    }

    // What of the outputs checkpoint `ck` continues is missing or short in `cdir`
    // ("" when nothing is).
    std::string missing_output(const fs::path& cdir, const PointCheckpoint& ck) const {
        auto short_of = [&](const char* name, uint64_t bytes) -> std::string {
            const fs::path p = cdir / name;
            std::error_code ec;
            const bool there = fs::exists(p, ec);
            const uint64_t have = there ? fs::file_size(p, ec) : 0;
            if (bytes == 0 || (there && have >= bytes)) return "";
            return there ? p.string() + " is shorter (" + std::to_string(have) + " bytes) than its checkpoint says (" +
                               std::to_string(bytes) + ")"
                         : p.string() + " is missing (its checkpoint continues " + std::to_string(bytes) + " bytes of it)";
        };
        std::string gap = short_of("taps.csv", ck.taps_csv_bytes);
        if (gap.empty() && sc_.output.configurations) gap = short_of("configurations.bin", ck.configurations_bytes);
        if (gap.empty() && sc_.output.dump == "lammps") gap = short_of("dump.lammpstrj", ck.dump_bytes);
        return gap;
    }

    void run_chain(const ChainId& id) {
        // A chain runs on this one thread from here to its last save, so the thread's
        // CPU clock is the chain's cost, whatever else the machine runs (the deposition included).
        // wall_seconds is counted from the same moment.
        double last_cpu = thread_cpu_seconds();
        auto last_t = Clock::now();
        const fs::path cdir = dir_ / chain_directory_name(id);
        const fs::path ck_path = cdir / "checkpoint.bin";
        fs::create_directories(cdir);
        const PointDef def = sc_.chain_def(id);
        PointRunner runner(def);
        PointCheckpoint ck;
        ck.scenario_hash = sc_.hash();
        ck.point = static_cast<int32_t>(id.point);
        ck.replica = id.replica;
        const fs::path discarded_path = cdir / kDiscardedCheckpointName;
        if (fs::exists(ck_path) || fs::exists(discarded_path)) {
            ck = resume_checkpoint(id, cdir);
            ck.scenario_hash = sc_.hash();
            runner.resume(ck.pile, ck.position);
            if (!opt_.quiet && !runner.done())
                std::fprintf(stderr, "arches: %s: resuming at tap %d, step %lld (%lld steps into the tap)\n",
                             chain_label(id, def.gamma).c_str(), runner.position().tap,
                             static_cast<long long>(runner.pile().step_count()),
                             static_cast<long long>(runner.steps_into_tap()));
        } else if (sc_.start == StartMode::Previous && id.point > 0) {
            const ChainId before{id.point - 1, id.replica};
            const PointCheckpoint prev = read_checkpoint((dir_ / chain_directory_name(before) / "checkpoint.bin").string());
            if (!prev.position.done) throw RunError(chain_label(before, gamma(before)) + " is not finished");
            runner.start_from(prev.pile);
        } else {
            runner.start_fresh();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            ChainStatus& st = status(id);
            st.status = runner.done() ? "done" : "running";
            st.taps_done = static_cast<int32_t>(ck.records.size());
            st.capped = 0;
            for (const TapRecord& r : ck.records) st.capped += r.capped ? 1 : 0;
            st.take_costs(ck);
            if (!runner.done()) write_summary_locked("running");  // the chain is running now
        }
        if (runner.done()) {
            finish_chain(id, cdir, ck);
            return;
        }
        AppendFile taps, configs, dump;
        taps.open((cdir / "taps.csv").string(), ck.taps_csv_bytes);
        if (taps.size() == 0) taps.append(tap_table_header());
        if (sc_.output.configurations) configs.open((cdir / "configurations.bin").string(), ck.configurations_bytes);
        if (sc_.output.dump == "lammps") dump.open((cdir / "dump.lammpstrj").string(), ck.dump_bytes);
        if (sc_.output.dump == "vtk") fs::create_directories(cdir / "vtk");
        std::unique_ptr<RecordedTapObserver> observer = opt_.observer_factory ? opt_.observer_factory(id) : nullptr;

        const int64_t n = runner.pile().grain_count();
        const int64_t chunk = std::max<int64_t>(1, 1000000 / std::max<int64_t>(n, 1));  // ~0.04 s of work
        auto last_ck = Clock::now();
        // The rate in the progress line is this session's: a resumed chain's
        // checkpoint already counts the steps of the sessions before.
        const int64_t steps_at_start = ck.particle_steps;
        auto save = [&] {
            const auto now = Clock::now();
            ck.wall_seconds += std::chrono::duration<double>(now - last_t).count();
            last_t = now;
            const double cpu = thread_cpu_seconds();
            if (ck.cpu_seconds >= 0.0) ck.cpu_seconds += cpu - last_cpu;
            last_cpu = cpu;
            ck.position = runner.position();
            ck.taps_csv_bytes = taps.size();
            ck.configurations_bytes = configs.size();
            ck.dump_bytes = dump.size();
            ck.pile = runner.pile().save_state();
            write_checkpoint(ck_path.string(), ck);
            last_ck = now;
        };
        while (!runner.done() && !stop_ && !interrupted()) {
            const int64_t before = runner.pile().step_count();
            const bool settled = runner.advance(chunk);
            ck.particle_steps += n * (runner.pile().step_count() - before);
            if (settled) {
                const TapRecord& r = runner.last_record();
                ck.records.push_back(r);
                if (r.capped && !opt_.quiet)
                    std::fprintf(stderr, "arches: warning: %s, tap %d hit the settling cap (%g); flagged in taps.csv\n",
                                 chain_label(id, def.gamma).c_str(), r.tap, def.equilibrium.max_settle_time);
                taps.append(tap_table_row(r));
                if (r.recorded) {
                    const Configuration& c = runner.last_configuration();
                    if (configs.is_open()) configs.append(configuration_frame(static_cast<int32_t>(id.point), r.tap, def.gamma, c));
                    const int32_t index = r.tap - def.taps_discard;  // 1-based among recorded taps
                    if ((index - 1) % sc_.output.dump_every == 0) {
                        if (sc_.output.dump == "lammps") dump.append(lammps_dump_frame(r.tap, c));
                        if (sc_.output.dump == "vtk") {
                            char name[32];
                            std::snprintf(name, sizeof name, "tap_%06d.vtk", r.tap);
                            write_file_atomically((cdir / "vtk" / name).string(), vtk_polydata(r.tap, c));
                        }
                    }
                    if (observer) observer->on_recorded_tap(id, r.tap, c);
                }
                save();
                // The chain at the end of its discarded taps, kept for good: every output
                // but taps.csv is still empty here, so this file and taps.csv alone resume
                // the chain where its large files are gone (resume_checkpoint).
                if (!r.recorded && r.tap == def.taps_discard) write_checkpoint(discarded_path.string(), ck);
                std::lock_guard<std::mutex> lock(mutex_);
                ChainStatus& st = status(id);
                st.taps_done = static_cast<int32_t>(ck.records.size());
                st.capped += r.capped ? 1 : 0;
                st.take_costs(ck);
                last_settle_ = r.settle_time;
                // Progress in summary.json, at most every kSummaryInterval seconds.
                if (std::chrono::duration<double>(Clock::now() - last_summary_).count() >= kSummaryInterval)
                    write_summary_locked("running");
            } else if (std::chrono::duration<double>(Clock::now() - last_ck).count() >= sc_.output.checkpoint_interval) {
                save();
            }
            report_progress(id, runner, ck.particle_steps - steps_at_start);
        }
        if (!runner.done()) {
            save();  // stopped (another chain failed, or a signal): keep this chain's progress
            return;
        }
        finish_chain(id, cdir, ck);
    }

    void finish_chain(const ChainId& id, const fs::path& cdir, const PointCheckpoint& ck) {
        // A chain with no certified recorded tap is no result: no chain.json (which
        // says the chain is done, with a steady-state verdict on capped taps).
        const std::string capped = every_tap_capped(sc_, ck.records);
        if (!capped.empty()) {
            std::lock_guard<std::mutex> lock(mutex_);
            ChainStatus& st = status(id);
            st.take_costs(ck);
            st.status = "failed";
            st.message = chain_label(id, gamma(id)) + ": " + capped;
            if (failure_.empty()) failure_ = st.message;
            stop_ = true;
            write_summary_locked("running");
            return;
        }
        const json result = chain_result(sc_, id, ck.records);
        write_file_atomically((cdir / "chain.json").string(), result.dump(2) + "\n");
        std::lock_guard<std::mutex> lock(mutex_);
        ChainStatus& st = status(id);
        st.take_costs(ck);
        st.result = result;
        st.status = "done";
        // The point's pooled result, once all its replicas are here.
        std::vector<std::vector<TapRecord>> replicas;
        for (const ChainStatus& c : points_[id.point])
            if (c.status != "done") {
                write_summary_locked("running");
                return;
            }
        for (int32_t r = 0; r < sc_.replicas; ++r) {
            const ChainId other{id.point, r};
            replicas.push_back(other == id ? ck.records
                                           : read_checkpoint((dir_ / chain_directory_name(other) / "checkpoint.bin").string()).records);
        }
        pooled_[id.point] = pooled_point_result(sc_, id.point, replicas);
        write_file_atomically((dir_ / point_directory_name(id.point) / "point.json").string(),
                              pooled_[id.point].dump(2) + "\n");
        write_summary_locked("running");
    }

    void report_progress(const ChainId& id, const PointRunner& runner, int64_t particle_steps) {
        std::lock_guard<std::mutex> lock(mutex_);
        session_particle_steps_[chain_index(id, sc_.gammas.size())] = particle_steps;
        const auto now = Clock::now();
        if (opt_.quiet || std::chrono::duration<double>(now - last_print_).count() < opt_.progress_interval) return;
        last_print_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        int64_t total = 0, done = 0;
        for (size_t k = 0; k < points_.size(); ++k)
            for (const ChainStatus& c : points_[k]) {
                if (c.status == "other shard") continue;
                total += sc_.point.taps_discard + sc_.point.taps_record + (sc_.start == StartMode::Fresh || k == 0 ? 1 : 0);
                done += c.taps_done;
            }
        if (done_at_start_ < 0) done_at_start_ = done;
        int64_t steps = 0;
        for (const auto& e : session_particle_steps_) steps += e.second;
        const int64_t session_done = done - done_at_start_;
        const double eta = session_done > 0 ? elapsed / session_done * (total - done) : -1.0;
        std::fprintf(stderr,
                     "arches: point %zu/%zu (Gamma = %g) replica %d/%d: tap %d/%d, last settle %.2f, %.2e "
                     "particle-steps/s, ETA %s\n",
                     id.point + 1, points_.size(), gamma(id), id.replica + 1, sc_.replicas, runner.position().tap,
                     runner.total_taps(), last_settle_, elapsed > 0 ? steps / elapsed : 0.0,
                     format_duration(eta).c_str());
    }

    void write_summary(const std::string& status) {
        std::lock_guard<std::mutex> lock(mutex_);
        write_summary_locked(status);
    }

    void write_summary_locked(const std::string& status) {
        last_summary_ = Clock::now();
        json pts = json::array();
        double cpu_total = 0.0;
        bool cpu_known = true;
        for (size_t k = 0; k < points_.size(); ++k) {
            json reps = json::array();
            for (size_t r = 0; r < points_[k].size(); ++r) {
                const ChainStatus& c = points_[k][r];
                if (c.status != "other shard") {
                    cpu_known = cpu_known && c.cpu_seconds >= 0.0;
                    cpu_total += c.cpu_seconds;
                }
                const ChainId id{k, static_cast<int32_t>(r)};
                json j = {{"replica", r}, {"directory", chain_directory_name(id)},
                          {"seed", sc_.chain_def(id).deposition.seed}, {"status", c.status},
                          {"taps_settled", c.taps_done}, {"capped_taps", c.capped}, {"wall_seconds", c.wall_seconds},
                          {"cpu_seconds", c.cpu_seconds >= 0.0 ? json(c.cpu_seconds) : json(nullptr)}};
                if (!c.message.empty()) j["message"] = c.message;
                if (!c.result.is_null()) j["result"] = c.result;
                reps.push_back(j);
            }
            json p = {{"index", k}, {"gamma", sc_.gammas[k]}, {"directory", point_directory_name(k)},
                      {"status", point_status(points_[k])}, {"replicas", reps}};
            if (!pooled_[k].is_null()) p["result"] = pooled_[k];
            pts.push_back(p);
        }
        json s = {{"program", "arches"},
                  {"version", ARCHES_VERSION},
                  {"scenario", sc_.name},
                  {"scenario_hash", sc_.hash()},
                  {"physics_fingerprint", fingerprint_},
                  {"box_motion_fingerprint", box_motion_},
                  {"resolved_scenario", kResolvedName},
                  {"status", status},
                  {"start", sc_.start == StartMode::Fresh ? "fresh" : "previous"},
                  {"replicas", sc_.replicas},
                  {"jobs", opt_.jobs},
                  {"shard", shard_label()},
                  {"session_wall_seconds", std::chrono::duration<double>(Clock::now() - start_).count()},
                  {"cpu_seconds", cpu_known ? json(cpu_total) : json(nullptr)},
                  {"points", pts}};
        if (!earlier_fingerprints_.empty()) s["earlier_physics_fingerprints"] = earlier_fingerprints_;
        if (!earlier_box_motions_.empty()) s["earlier_box_motion_fingerprints"] = earlier_box_motions_;
        if (!failure_.empty()) s["message"] = failure_;
        if (status == "interrupted") s["message"] = interruption_message();
        write_file_atomically((dir_ / "summary.json").string(), s.dump(2) + "\n");
    }

    const Scenario& sc_;
    RunOptions opt_;
    fs::path dir_;
    std::vector<std::vector<ChainStatus>> points_;  // [point][replica]
    std::vector<json> pooled_;                       // point.json of finished points
    std::mutex mutex_;
    std::atomic<bool> stop_{false};
    std::string failure_;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_print_ = Clock::now();
    Clock::time_point last_summary_ = Clock::now();
    std::map<size_t, int64_t> session_particle_steps_;
    std::set<std::string> earlier_hashes_;  // the scenarios of the run before its extensions
    std::string fingerprint_;               // this build's physics fingerprint, as summary.json writes it
    json earlier_fingerprints_ = json::array();  // those --allow-other-physics replaced, oldest first
    std::string box_motion_;                // this machine's box_motion_fingerprint (arches/physics_fingerprint.h)
    json earlier_box_motions_ = json::array();   // likewise
    int64_t done_at_start_ = -1;
    double last_settle_ = 0.0;
};

}  // namespace

void run_sweep(const Scenario& scenario, const RunOptions& options) {
    Sweep sweep(scenario, options);
    sweep.run();
}

}  // namespace arches
