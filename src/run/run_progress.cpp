// How far a run directory has got (see arches/run_progress.h).
#include "arches/run_progress.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "arches/json_file.h"
#include "arches/physics_fingerprint.h"
#include "arches/run_lock.h"
#include "arches/scenario.h"

namespace arches {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A file of the run directory that must be a JSON object; `what` says which file it is.
json run_file(const fs::path& dir, const char* name, const char* what) {
    return read_json_object((dir / name).string(), std::string(what) + " (is " + dir.string() +
                                                       " a run directory of `arches run`?)");
}

// Rows of a chain's taps.csv after its header: the settles it has written, the
// deposition's included (a chain checkpoints less often than it writes a row, so
// summary.json's count lags behind; a killed chain's rows after its last
// checkpoint are settled again by --resume).
int64_t rows_written(const fs::path& taps_csv) {
    std::ifstream in(taps_csv, std::ios::binary);
    if (!in) return 0;
    int64_t lines = 0;
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) ++lines;
    return lines > 0 ? lines - 1 : 0;
}

int64_t integer_at(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<int64_t>() : 0;
}

template <class T>
T sum_over(const std::vector<ChainProgress>& chains, T ChainProgress::*field) {
    T sum{};
    for (const ChainProgress& c : chains) sum += c.*field;
    return sum;
}

}  // namespace

int64_t RunProgress::settled() const { return sum_over(chains, &ChainProgress::settled); }
int64_t RunProgress::planned() const { return sum_over(chains, &ChainProgress::planned); }
int64_t RunProgress::capped() const { return sum_over(chains, &ChainProgress::capped); }
double RunProgress::cpu_seconds() const { return sum_over(chains, &ChainProgress::cpu_seconds); }

int64_t RunProgress::timed_taps() const {
    int64_t taps = 0;
    for (const ChainProgress& c : chains)
        if (c.cpu_seconds > 0.0) taps += c.timed;
    return taps;
}

double RunProgress::cpu_per_tap() const {
    const int64_t taps = timed_taps();
    return taps > 0 ? cpu_seconds() / static_cast<double>(taps) : 0.0;  // untimed chains add 0 CPU s
}

RunProgress read_run_progress(const std::string& dir, bool fingerprint) {
    const json summary = run_file(dir, "summary.json", "the run's summary (docs/outputs.md)");
    const json resolved = run_file(dir, "scenario.resolved.json", "the run's resolved scenario");
    const json protocol = resolved.value("protocol", json::object());
    const int64_t unrecorded = 1 + integer_at(protocol, "taps_discard");  // the deposition and the discarded taps
    const int64_t planned = unrecorded + integer_at(protocol, "taps_record");

    RunProgress p;
    p.directory = dir;
    p.shard = summary.value("shard", std::string());
    if (p.shard == "0/1") p.shard.clear();  // a whole run
    p.message = summary.value("message", std::string());
    for (const json& point : summary.value("points", json::array())) {
        const double gamma = point.value("gamma", 0.0);
        for (const json& r : point.value("replicas", json::array())) {
            const std::string status = r.value("status", std::string());
            if (status == "other shard") continue;
            ChainProgress c;
            c.gamma = gamma;
            c.replica = static_cast<int32_t>(integer_at(r, "replica"));
            c.status = status;
            c.settled = c.timed = integer_at(r, "taps_settled");
            const bool named = r.contains("directory") && r["directory"].is_string();
            const fs::path cdir = named ? fs::path(dir) / r["directory"].get<std::string>() : fs::path();
            if (status != "done" && named) c.settled = std::max(c.settled, rows_written(cdir / "taps.csv"));
            c.movable = c.settled <= unrecorded || (named && fs::exists(cdir / "checkpoint.discarded.bin"));
            c.planned = planned;
            c.capped = integer_at(r, "capped_taps");
            const auto cpu = r.find("cpu_seconds");
            c.cpu_seconds = cpu != r.end() && cpu->is_number() ? cpu->get<double>() : 0.0;
            p.chains.push_back(c);
        }
    }
    const std::string status = summary.value("status", std::string());
    p.recorded_fingerprint = summary.value("physics_fingerprint", std::string());
    p.recorded_box_motion = summary.value("box_motion_fingerprint", std::string());
    if (fingerprint && status != "complete") {
        const bool portable = resolved.contains("protocol") && resolved["protocol"].is_object() &&
                              resolved["protocol"].value("trigonometry", std::string("libm")) == "portable";
        p.build_box_motion = fingerprint_text(
            box_motion_fingerprint(portable ? BoxTrigonometry::portable : BoxTrigonometry::libm));
        try {
            p.build_fingerprint =
                fingerprint_text(physics_fingerprint(parse_scenario(resolved, (fs::path(dir) / "scenario.resolved.json").string())));
        } catch (const std::exception&) {
            // e.g. an external start file moved away: the resume would say so itself
        }
    }
    const RunDirectoryLock::Writer w = RunDirectoryLock::current_writer(dir);
    if (w.pid != 0) {
        p.state = "running";  // whatever summary.json says: it is rewritten as the run goes
        p.writer_pid = w.pid;
        p.writer_command = w.command;
    } else if (status == "running") {
        p.state = "stopped";
    } else if (status == "complete" || status == "interrupted" || status == "failed") {
        p.state = status;
    } else {
        throw std::runtime_error(dir + "/summary.json: status \"" + status +
                                 "\"; expected running, complete, interrupted or failed");
    }
    return p;
}

}  // namespace arches
