// The sweep scheduler: run directory, workers, checkpoints, progress, summary.
#include "arches/sweep.h"

#include <atomic>
#include <cmath>
#include <map>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "arches/checkpoint.h"
#include "arches/errors.h"
#include "arches/run_outputs.h"
#include "arches/steady_state.h"

namespace arches {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kResolvedName = "scenario.resolved.json";

std::string point_dir_name(size_t k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "point_%03zu", k);
    return buf;
}

std::string format_duration(double s) {
    char buf[32];
    if (s < 0 || !std::isfinite(s)) return "?";
    if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
    else if (s < 7200) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
    else std::snprintf(buf, sizeof buf, "%.0fh%02.0fm", std::floor(s / 3600), std::fmod(s / 60, 60));
    return buf;
}

struct PointStatus {
    std::string status = "pending";  // pending, running, done, failed
    std::string message;
    int32_t taps_done = 0;           // settled taps incl. the deposition
    int32_t capped = 0;
    double wall_seconds = 0.0;
    json result;                     // steady-state report when done
};

class Sweep {
public:
    Sweep(const Scenario& sc, const RunOptions& opt) : sc_(sc), opt_(opt), dir_(opt.out_dir) {
        points_.resize(sc.gammas.size());
    }

    void run() {
        if (sc_.start == StartMode::Previous && (!opt_.shard.whole() || opt_.next_point))
            throw RunError("--shard " + shard_label() + ": the scenario key /protocol/start is \"previous\" (each "
                           "point starts from the pile of the point before), so the sweep cannot be split; use "
                           "start = \"fresh\" or run it whole");
        prepare_directory();
        start_ = Clock::now();
        std::vector<size_t> mine;  // this shard's points, in sweep order
        for (size_t k = 0; k < sc_.gammas.size(); ++k) {
            if (opt_.shard.contains(k) && !opt_.next_point) mine.push_back(k);
            else points_[k].status = "other shard";  // until next_point hands it out
        }
        write_summary("running");
        const size_t n = mine.size();
        if (sc_.start == StartMode::Previous) {
            for (size_t i = 0; i < n && !stop_; ++i) run_point_guarded(mine[i]);
        } else {
            const int jobs = std::max(1, opt_.next_point ? opt_.jobs : std::min<int>(opt_.jobs, static_cast<int>(n)));
            std::atomic<size_t> next{0};
            auto take = [&](size_t& k) {
                if (opt_.next_point) return take_next_point(k);
                const size_t i = next++;
                if (i >= n) return false;
                k = mine[i];
                return true;
            };
            auto worker = [&] {
                for (size_t k = 0; !stop_ && take(k);) run_point_guarded(k);
            };
            std::vector<std::thread> pool;
            for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
            worker();
            for (auto& t : pool) t.join();
        }
        if (!failure_.empty()) {
            write_summary("failed");
            throw RunError(failure_);
        }
        write_summary("complete");
        if (!opt_.quiet) std::fprintf(stderr, "arches: run complete: %s\n", (dir_ / "summary.json").c_str());
    }

private:
    // The label recorded as "shard" in summary.json: i/n, or the dynamic assignment's.
    std::string shard_label() const { return opt_.next_point ? opt_.assignment : opt_.shard.str(); }

    // One point from RunOptions::next_point (serialised). A throwing source, or a
    // point outside the sweep or handed out twice, stops the run like a failed point.
    bool take_next_point(size_t& k) {
        std::lock_guard<std::mutex> lock(mutex_);
        std::string error;
        try {
            if (!opt_.next_point(k)) return false;
            if (k >= points_.size() || points_[k].status != "other shard")
                error = "point " + std::to_string(k) + " was handed out, but it is not a free point of this sweep";
        } catch (const std::exception& e) {
            error = std::string("cannot get the next point: ") + e.what();
        }
        if (!error.empty()) {
            if (failure_.empty()) failure_ = error;
            stop_ = true;
            return false;
        }
        points_[k].status = "pending";
        return true;
    }

    void prepare_directory() {
        std::error_code ec;
        const bool exists = fs::exists(dir_, ec);
        if (exists && !fs::is_directory(dir_, ec)) throw RunError(dir_.string() + ": --out exists and is not a directory");
        const bool empty = !exists || fs::is_empty(dir_, ec);
        const std::string resolved = sc_.resolved.dump(2) + "\n";
        if (!empty) {
            if (!opt_.resume)
                throw RunError(dir_.string() + ": --out is not empty (add --resume to continue the run in it, or choose a new directory)");
            std::ifstream in(dir_ / kResolvedName, std::ios::binary);
            if (!in) throw RunError(dir_.string() + ": not an arches run directory (no " + kResolvedName + "), refusing to resume into it");
            std::stringstream have;
            have << in.rdbuf();
            if (have.str() != resolved)
                throw RunError(dir_.string() + ": the scenario differs from the one this run was started with (" +
                               kResolvedName + "); resume needs the same scenario and --set values");
            check_resumed_shard();
            return;
        }
        fs::create_directories(dir_, ec);
        if (ec) throw RunError(dir_.string() + ": cannot create --out directory: " + ec.message());
        try {
            write_file_atomically((dir_ / kResolvedName).string(), resolved);
        } catch (const std::exception& e) {
            throw RunError(dir_.string() + ": --out is not writable: " + e.what());
        }
    }

    // A shard's directory holds only its own points: resuming it as another shard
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

    void run_point_guarded(size_t k) {
        try {
            run_point(k);
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            char head[96];
            std::snprintf(head, sizeof head, "point %zu (Gamma = %g): ", k, sc_.gammas[k]);
            points_[k].status = "failed";
            points_[k].message = std::string(head) + e.what();
            if (failure_.empty()) failure_ = points_[k].message + "; the last good checkpoint is kept in " +
                                             (dir_ / point_dir_name(k) / "checkpoint.bin").string();
            stop_ = true;
        }
    }

    void run_point(size_t k) {
        const fs::path pdir = dir_ / point_dir_name(k);
        const fs::path ck_path = pdir / "checkpoint.bin";
        fs::create_directories(pdir);
        const PointDef def = sc_.point_def(k);
        PointRunner runner(def);
        PointCheckpoint ck;
        ck.scenario_hash = sc_.hash();
        ck.point = static_cast<int32_t>(k);
        if (fs::exists(ck_path)) {
            ck = read_checkpoint(ck_path.string());
            if (ck.scenario_hash != sc_.hash() || ck.point != static_cast<int32_t>(k))
                throw RunError(ck_path.string() + ": belongs to another scenario or point");
            runner.resume(ck.pile, ck.position);
            if (!opt_.quiet && !runner.done())
                std::fprintf(stderr, "arches: point %zu: resuming at tap %d, step %lld (%lld steps into the tap)\n", k,
                             runner.position().tap, static_cast<long long>(runner.pile().step_count()),
                             static_cast<long long>(runner.steps_into_tap()));
        } else if (sc_.start == StartMode::Previous && k > 0) {
            const PointCheckpoint prev = read_checkpoint((dir_ / point_dir_name(k - 1) / "checkpoint.bin").string());
            if (!prev.position.done) throw RunError("point " + std::to_string(k - 1) + " is not finished");
            runner.start_from(prev.pile);
        } else {
            runner.start_fresh();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            PointStatus& st = points_[k];
            st.status = runner.done() ? "done" : "running";
            st.taps_done = static_cast<int32_t>(ck.records.size());
            for (const TapRecord& r : ck.records) st.capped += r.capped ? 1 : 0;
            st.wall_seconds = ck.wall_seconds;
        }
        if (runner.done()) {
            finish_point(k, pdir, ck);
            return;
        }
        AppendFile taps, configs, dump;
        taps.open((pdir / "taps.csv").string(), ck.taps_csv_bytes);
        if (taps.size() == 0) taps.append(tap_table_header());
        if (sc_.output.configurations) configs.open((pdir / "configurations.bin").string(), ck.configurations_bytes);
        if (sc_.output.dump == "lammps") dump.open((pdir / "dump.lammpstrj").string(), ck.dump_bytes);
        if (sc_.output.dump == "vtk") fs::create_directories(pdir / "vtk");
        std::unique_ptr<RecordedTapObserver> observer = opt_.observer_factory ? opt_.observer_factory(static_cast<int>(k)) : nullptr;

        const int64_t n = runner.pile().grain_count();
        const int64_t chunk = std::max<int64_t>(1, 1000000 / std::max<int64_t>(n, 1));  // ~0.04 s of work
        auto last_ck = Clock::now();
        auto last_t = Clock::now();
        auto save = [&] {
            const auto now = Clock::now();
            ck.wall_seconds += std::chrono::duration<double>(now - last_t).count();
            last_t = now;
            ck.position = runner.position();
            ck.taps_csv_bytes = taps.size();
            ck.configurations_bytes = configs.size();
            ck.dump_bytes = dump.size();
            ck.pile = runner.pile().save_state();
            write_checkpoint(ck_path.string(), ck);
            last_ck = now;
        };
        while (!runner.done() && !stop_) {
            const int64_t before = runner.pile().step_count();
            const bool settled = runner.advance(chunk);
            ck.particle_steps += n * (runner.pile().step_count() - before);
            if (settled) {
                const TapRecord& r = runner.last_record();
                ck.records.push_back(r);
                if (r.capped && !opt_.quiet)
                    std::fprintf(stderr, "arches: warning: point %zu (Gamma = %g), tap %d hit the settling cap (%g); flagged in taps.csv\n",
                                 k, def.gamma, r.tap, def.equilibrium.max_settle_time);
                taps.append(tap_table_row(r));
                if (r.recorded) {
                    const Configuration& c = runner.last_configuration();
                    if (configs.is_open()) configs.append(configuration_frame(static_cast<int32_t>(k), r.tap, def.gamma, c));
                    const int32_t index = r.tap - def.taps_discard;  // 1-based among recorded taps
                    if ((index - 1) % sc_.output.dump_every == 0) {
                        if (sc_.output.dump == "lammps") dump.append(lammps_dump_frame(r.tap, c));
                        if (sc_.output.dump == "vtk") {
                            char name[32];
                            std::snprintf(name, sizeof name, "tap_%06d.vtk", r.tap);
                            write_file_atomically((pdir / "vtk" / name).string(), vtk_polydata(r.tap, c));
                        }
                    }
                    if (observer) observer->on_recorded_tap(static_cast<int>(k), r.tap, c);
                }
                save();
                std::lock_guard<std::mutex> lock(mutex_);
                points_[k].taps_done = static_cast<int32_t>(ck.records.size());
                points_[k].capped += r.capped ? 1 : 0;
                points_[k].wall_seconds = ck.wall_seconds;
                last_settle_ = r.settle_time;
            } else if (std::chrono::duration<double>(Clock::now() - last_ck).count() >= sc_.output.checkpoint_interval) {
                save();
            }
            report_progress(k, runner, ck.particle_steps);
        }
        if (stop_ && !runner.done()) {
            save();  // another point failed: keep this point's progress
            return;
        }
        finish_point(k, pdir, ck);
    }

    void finish_point(size_t k, const fs::path& pdir, const PointCheckpoint& ck) {
        std::vector<double> phi;
        int capped = 0;
        double settle = 0.0;
        int recorded = 0;
        for (const TapRecord& r : ck.records) {
            if (r.recorded) {
                phi.push_back(r.phi);
                settle += r.settle_time;
                ++recorded;
            }
            capped += r.capped ? 1 : 0;
        }
        const SteadyStateReport s = steady_state_report(phi, 4);
        json result = {{"gamma", sc_.gammas[k]},
                       {"seed", sc_.point_def(k).deposition.seed},
                       {"start", sc_.start == StartMode::Fresh || k == 0 ? "fresh deposition" : "previous point"},
                       {"taps_settled", ck.records.size()},
                       {"taps_recorded", recorded},
                       {"capped_taps", capped},
                       {"mean_settle_time_recorded", recorded ? settle / recorded : 0.0},
                       {"phi", {{"mean", s.mean}, {"std_dev", s.std_dev}, {"std_error", s.std_error},
                                {"autocorrelation_taps", s.tau}}},
                       {"steady_state", {{"block_means", s.block_means}, {"drift_sigma", s.drift_sigma},
                                         {"slope_per_tap", s.slope}, {"slope_sigma", s.slope_sigma},
                                         {"steady", s.steady}}}};
        write_file_atomically((pdir / "point.json").string(), result.dump(2) + "\n");
        std::lock_guard<std::mutex> lock(mutex_);
        points_[k].status = "done";
        points_[k].result = result;
        points_[k].wall_seconds = ck.wall_seconds;
        write_summary_locked("running");
    }

    void report_progress(size_t k, const PointRunner& runner, int64_t particle_steps) {
        std::lock_guard<std::mutex> lock(mutex_);
        session_particle_steps_[k] = particle_steps;
        const auto now = Clock::now();
        if (opt_.quiet || std::chrono::duration<double>(now - last_print_).count() < opt_.progress_interval) return;
        last_print_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        int64_t total = 0, done = 0;
        for (size_t p = 0; p < points_.size(); ++p) {
            if (points_[p].status == "other shard") continue;
            total += sc_.point.taps_discard + sc_.point.taps_record + (sc_.start == StartMode::Fresh || p == 0 ? 1 : 0);
            done += points_[p].taps_done;
        }
        if (done_at_start_ < 0) done_at_start_ = done;
        int64_t steps = 0;
        for (const auto& e : session_particle_steps_) steps += e.second;
        const int64_t session_done = done - done_at_start_;
        const double eta = session_done > 0 ? elapsed / session_done * (total - done) : -1.0;
        std::fprintf(stderr,
                     "arches: point %zu/%zu (Gamma = %g): tap %d/%d, last settle %.2f, %.2e particle-steps/s, ETA %s\n",
                     k + 1, points_.size(), sc_.gammas[k], runner.position().tap, runner.total_taps(), last_settle_,
                     elapsed > 0 ? steps / elapsed : 0.0, format_duration(eta).c_str());
    }

    void write_summary(const std::string& status) {
        std::lock_guard<std::mutex> lock(mutex_);
        write_summary_locked(status);
    }

    void write_summary_locked(const std::string& status) {
        json pts = json::array();
        for (size_t k = 0; k < points_.size(); ++k) {
            const PointStatus& p = points_[k];
            json j = {{"index", k}, {"gamma", sc_.gammas[k]}, {"directory", point_dir_name(k)},
                      {"seed", sc_.point_def(k).deposition.seed}, {"status", p.status},
                      {"taps_settled", p.taps_done}, {"capped_taps", p.capped}, {"wall_seconds", p.wall_seconds}};
            if (!p.message.empty()) j["message"] = p.message;
            if (!p.result.is_null()) j["result"] = p.result;
            pts.push_back(j);
        }
        json s = {{"program", "arches"},
                  {"version", ARCHES_VERSION},
                  {"scenario", sc_.name},
                  {"scenario_hash", sc_.hash()},
                  {"resolved_scenario", kResolvedName},
                  {"status", status},
                  {"start", sc_.start == StartMode::Fresh ? "fresh" : "previous"},
                  {"jobs", opt_.jobs},
                  {"shard", shard_label()},
                  {"session_wall_seconds", std::chrono::duration<double>(Clock::now() - start_).count()},
                  {"points", pts}};
        if (!failure_.empty()) s["message"] = failure_;
        write_file_atomically((dir_ / "summary.json").string(), s.dump(2) + "\n");
    }

    const Scenario& sc_;
    RunOptions opt_;
    fs::path dir_;
    std::vector<PointStatus> points_;
    std::mutex mutex_;
    std::atomic<bool> stop_{false};
    std::string failure_;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_print_ = Clock::now();
    std::map<size_t, int64_t> session_particle_steps_;
    int64_t done_at_start_ = -1;
    double last_settle_ = 0.0;
};

}  // namespace

std::string point_directory_name(size_t point) { return point_dir_name(point); }

void run_sweep(const Scenario& scenario, const RunOptions& options) {
    Sweep sweep(scenario, options);
    sweep.run();
}

}  // namespace arches
