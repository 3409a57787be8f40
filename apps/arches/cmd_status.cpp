// `arches status DIR...`: how far run directories (a study's shards, say) have got,
// whether a process is running each one or it was stopped and waits for --resume,
// and what the rest will cost at the CPU time per tap measured so far. Reads only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "arches/run_progress.h"
#include "commands.h"

namespace arches::cli {
namespace {

std::string percent(int64_t part, int64_t whole) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f %%", whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
    return buf;
}

// Whether this build may resume it (arches/physics_fingerprint.h).
std::string resume_build(const RunProgress& p) {
    if (p.build_fingerprint.empty()) return "";
    if (p.recorded_fingerprint.empty()) return " (it recorded no physics fingerprint: use the build that began it)";
    if (p.recorded_fingerprint != p.build_fingerprint)
        return " with the build that began it: this build's physics fingerprint " + p.build_fingerprint +
               " is not its " + p.recorded_fingerprint;
    if (!p.recorded_box_motion.empty() && p.recorded_box_motion != p.build_box_motion)
        return " on a machine like the one that began it: this machine's box_motion_fingerprint " + p.build_box_motion +
               " is not its " + p.recorded_box_motion + " (its maths library moves the box by other numbers)";
    return " (this build computes its chains the same way)";
}

std::string state_text(const RunProgress& p) {
    if (p.state == "running")
        return p.writer_pid > 0 ? "running (PID " + std::to_string(p.writer_pid) +
                                      (p.writer_command.empty() || p.writer_command == "arches run"
                                           ? std::string()
                                           : ", " + p.writer_command) +
                                      ")"
                                : "running";
    if ((p.state == "stopped" || p.state == "interrupted") && p.shard.rfind("mpi ", 0) == 0)
        return p.state + " (" + p.shard + "), resume the sweep with `arches_mpi ... --resume`" + resume_build(p);
    if (p.state == "stopped" || p.state == "interrupted")
        return p.state + ", resume it with `arches run SCENARIO --out " + p.directory + " --resume" +
               (p.shard.empty() ? std::string() : " --shard " + p.shard) + "`" + resume_build(p);
    if (p.state == "failed") return "failed: " + p.message;
    return p.state;
}

// "Gamma = 2.19: 1 done, replica 1 at 118 of 201 taps, 2 pending" for each point.
void print_points(const RunProgress& p) {
    for (size_t k = 0; k < p.chains.size();) {
        const double gamma = p.chains[k].gamma;
        int done = 0, pending = 0, failed = 0;
        std::string running;
        for (; k < p.chains.size() && p.chains[k].gamma == gamma; ++k) {
            const ChainProgress& c = p.chains[k];
            if (c.status == "done") ++done;
            else if (c.status == "pending" && c.settled == 0) ++pending;
            else if (c.status == "pending")  // begun, then waiting: an extended run's chains until their turn
                running += (running.empty() ? "" : ", ") + std::string("replica ") + std::to_string(c.replica) +
                           " waiting at " + std::to_string(c.settled) + " of " + std::to_string(c.planned) + " taps";
            else if (c.status == "failed") ++failed;
            else
                running += (running.empty() ? "" : ", ") + std::string("replica ") + std::to_string(c.replica) +
                           " at " + std::to_string(c.settled) + " of " + std::to_string(c.planned) + " taps";
        }
        std::string line;
        auto add = [&](int n, const char* what) {
            if (n > 0) line += (line.empty() ? "" : ", ") + std::to_string(n) + " " + what;
        };
        add(done, "done");
        if (!running.empty()) line += (line.empty() ? "" : ", ") + running;
        add(pending, "pending");
        add(failed, "failed");
        std::printf("  Gamma = %g: %s\n", gamma, line.c_str());
    }
}

nlohmann::json to_json(const RunProgress& p) {
    nlohmann::json chains = nlohmann::json::array();
    for (const ChainProgress& c : p.chains)
        chains.push_back({{"gamma", c.gamma}, {"replica", c.replica}, {"status", c.status}, {"taps_settled", c.settled},
                          {"taps_planned", c.planned}, {"capped_taps", c.capped}, {"cpu_seconds", c.cpu_seconds},
                          {"movable", c.movable}});
    return {{"directory", p.directory}, {"state", p.state}, {"writer_pid", p.writer_pid}, {"shard", p.shard},
            {"message", p.message}, {"physics_fingerprint", p.recorded_fingerprint},
            {"build_fingerprint", p.build_fingerprint}, {"box_motion_fingerprint", p.recorded_box_motion},
            {"build_box_motion_fingerprint", p.build_box_motion}, {"taps_settled", p.settled()}, {"taps_planned", p.planned()},
            {"capped_taps", p.capped()}, {"cpu_seconds", p.cpu_seconds()}, {"chains", chains}};
}

}  // namespace

void add_status_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("status", "how far run directories have got, and whether each is running or stopped");
    struct Args {
        std::vector<std::string> dirs;
        int cores = 0;
        bool json = false;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("dirs", a->dirs, "run directories (e.g. a study's shards)")->required();
    cmd->add_option("--cores", a->cores, "cores for the remaining-time estimate (default: this machine's)")
        ->check(CLI::Range(1, 100000));
    cmd->add_flag("--json", a->json, "one JSON object per directory, in an array, instead of text");
    cmd->callback([a]() {
        std::vector<RunProgress> runs;
        for (const std::string& d : a->dirs) runs.push_back(read_run_progress(d));
        if (a->json) {
            nlohmann::json out = nlohmann::json::array();
            for (const RunProgress& p : runs) out.push_back(to_json(p));
            std::printf("%s\n", out.dump(1).c_str());
            return;
        }
        int64_t settled = 0, planned = 0, timed_taps = 0;
        double cpu = 0.0, timed_cpu = 0.0;
        int running = 0, stopped = 0;
        for (const RunProgress& p : runs) {
            std::printf("%s: %s%s: %lld of %lld taps settled (%s)", p.directory.c_str(), state_text(p).c_str(),
                        p.shard.empty() ? "" : (", shard " + p.shard).c_str(), static_cast<long long>(p.settled()),
                        static_cast<long long>(p.planned()), percent(p.settled(), p.planned()).c_str());
            if (p.capped() > 0) std::printf(", %lld capped", static_cast<long long>(p.capped()));
            if (p.cpu_seconds() > 0.0) {
                std::printf(", %.2f CPU-h", p.cpu_seconds() / 3600.0);
                // Chains begun by builds that did not count CPU time (checkpoint format 3) add none.
                int64_t counted = 0;  // the taps summary.json counts (its CPU times are as of then)
                for (const ChainProgress& c : p.chains) counted += c.timed;
                if (p.timed_taps() < counted)
                    std::printf(" (over the %lld taps that recorded it)", static_cast<long long>(p.timed_taps()));
            }
            if (p.cpu_per_tap() > 0.0) std::printf(", %.1f CPU s a tap", p.cpu_per_tap());
            std::printf("\n");
            print_points(p);
            int64_t fixed = 0;  // chains whose small outputs cannot resume them elsewhere
            for (const ChainProgress& c : p.chains) fixed += c.movable ? 0 : 1;
            if (fixed > 0)
                std::printf("  %lld chain%s recorded taps without keeping checkpoint.discarded.bin (a build before "
                            "62008ab): copied without configurations.bin, %s again from the deposition\n",
                            static_cast<long long>(fixed), fixed == 1 ? "" : "s", fixed == 1 ? "it runs" : "they run");
            settled += p.settled();
            planned += p.planned();
            cpu += p.cpu_seconds();
            timed_cpu += p.cpu_per_tap() * static_cast<double>(p.timed_taps());
            timed_taps += p.timed_taps();
            running += p.state == "running";
            stopped += p.state == "stopped" || p.state == "interrupted";
        }
        if (runs.size() < 2) return;  // the directory's own line says it all
        std::printf("all %zu: %d running, %d to resume: %lld of %lld taps (%s), %.2f CPU-h", runs.size(), running,
                    stopped, static_cast<long long>(settled), static_cast<long long>(planned),
                    percent(settled, planned).c_str(), cpu / 3600.0);
        const int64_t left = planned - settled;
        if (left > 0 && timed_taps > 0) {
            const double per_tap = timed_cpu / static_cast<double>(timed_taps);
            const int cores = a->cores > 0 ? a->cores : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            const double cpu_h = per_tap * static_cast<double>(left) / 3600.0;
            // The shards run one chain each: fewer unfinished directories than cores leave cores idle.
            int unfinished = 0;
            for (const RunProgress& p : runs) unfinished += p.settled() < p.planned();
            const int busy = std::max(1, std::min(cores, unfinished));
            std::printf("; at %.1f CPU s a tap the other %lld need %.1f CPU-h, %.1f h on %d core%s", per_tap,
                        static_cast<long long>(left), cpu_h, cpu_h / busy, busy, busy == 1 ? "" : "s");
        }
        std::printf("\n");
    });
}

}  // namespace arches::cli
