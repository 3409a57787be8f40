// One PointAnalysis per chain, pooled per point (see arches/run_analysis.h).
#include "arches/run_analysis.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "arches/analysis_report.h"
#include "arches/configuration_frames.h"
#include "arches/errors.h"

namespace arches {
namespace fs = std::filesystem;

RunAnalysis::RunAnalysis(std::vector<double> gammas, int32_t replicas, const PointAnalysisDef& def)
    : replicas_(replicas) {
    if (replicas < 1) throw InvalidParameter("replicas", std::to_string(replicas), "an integer >= 1");
    chains_.resize(gammas.size());
    for (size_t k = 0; k < gammas.size(); ++k) {
        chains_[k].reserve(static_cast<size_t>(replicas));
        for (int32_t r = 0; r < replicas; ++r) chains_[k].emplace_back(gammas[k], def);
    }
}

PointAnalysis& RunAnalysis::at(const ChainId& chain) {
    if (chain.point >= chains_.size() || chain.replica < 0 || chain.replica >= replicas_)
        throw InvalidParameter("recorded tap chain", chain_directory_name(chain),
                               "a point below " + std::to_string(chains_.size()) + " and a replica below " +
                                   std::to_string(replicas_));
    return chains_[chain.point][static_cast<size_t>(chain.replica)];
}

const PointAnalysis& RunAnalysis::chain(const ChainId& chain) const { return const_cast<RunAnalysis*>(this)->at(chain); }

void RunAnalysis::on_recorded_tap(const ChainId& chain, int tap, const Configuration& config) {
    at(chain).add(config, tap);
}

std::vector<PointResult> RunAnalysis::summarize() const {
    std::vector<PointResult> out;
    for (const auto& replicas : chains_) {
        std::vector<const PointAnalysis*> with_taps;
        for (const PointAnalysis& p : replicas)
            if (p.taps() > 0) with_taps.push_back(&p);
        if (!with_taps.empty()) out.push_back(PointAnalysis::pool(with_taps));
    }
    return out;
}

void RunAnalysis::write(const std::string& dir) const { write_analysis(dir, summarize()); }

namespace {

class ForwardingObserver : public RecordedTapObserver {
public:
    ForwardingObserver(RunAnalysis& run, const ChainId& chain) : run_(run), chain_(chain) {}
    void on_recorded_tap(const ChainId& chain, int tap, const Configuration& config) override {
        if (chain != chain_)
            throw InvalidParameter("recorded tap chain", chain_directory_name(chain),
                                   chain_directory_name(chain_) + " (this observer's chain)");
        run_.on_recorded_tap(chain, tap, config);
    }

private:
    RunAnalysis& run_;
    ChainId chain_;
};

nlohmann::json read_json(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot open");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw std::runtime_error(p.string() + ": malformed JSON");
    return j;
}

}  // namespace

std::unique_ptr<RecordedTapObserver> RunAnalysis::chain_observer(const ChainId& chain) {
    at(chain);  // validates
    return std::make_unique<ForwardingObserver>(*this, chain);
}

std::vector<PointResult> analyze_run_directory(
    const std::string& dir, const PointAnalysisDef& def_in,
    const std::function<void(const std::string& chain_dir, int64_t frames)>& progress) {
    if (!fs::is_directory(dir)) throw std::runtime_error("run directory " + dir + " does not exist");
    const fs::path resolved = fs::path(dir) / "scenario.resolved.json";
    if (!fs::exists(resolved)) throw std::runtime_error(dir + ": not an arches run directory (no scenario.resolved.json)");
    const nlohmann::json sc = read_json(resolved);
    std::vector<double> gammas;
    for (const auto& g : sc.at("protocol").at("gamma")) gammas.push_back(g.get<double>());
    const int32_t replicas = sc.at("protocol").value("replicas", 1);
    PointAnalysisDef def = def_in;
    if (sc.contains("convergence")) {
        def.convergence.max_rhat = sc["convergence"].value("max_rhat", def.convergence.max_rhat);
        def.convergence.max_drift_sigma = sc["convergence"].value("max_drift_sigma", def.convergence.max_drift_sigma);
    }
    if (sc.contains("bond_order")) {
        def.bond_order.neighbour_cutoff = sc["bond_order"].value("neighbour_cutoff", def.bond_order.neighbour_cutoff);
        def.bond_order.crystalline_threshold =
            sc["bond_order"].value("crystalline_threshold", def.bond_order.crystalline_threshold);
    }
    if (sc.contains("output") && sc["output"].value("configurations", true) == false)
        throw std::runtime_error(dir + ": the run saved no configurations (output.configurations = false), so they "
                                       "cannot be analysed again");
    RunAnalysis run(gammas, replicas, def);
    int64_t total = 0;
    for (size_t k = 0; k < gammas.size(); ++k)
        for (int32_t r = 0; r < replicas; ++r) {
            const ChainId id{k, r};
            const fs::path cdir = fs::path(dir) / chain_directory_name(id);
            const fs::path frames_path = cdir / "configurations.bin";
            const bool finished = fs::exists(cdir / "chain.json");
            if (!fs::exists(frames_path)) {
                if (finished)
                    throw std::runtime_error(frames_path.string() + ": missing, but " + (cdir / "chain.json").string() +
                                             " says the chain finished (the run directory is damaged)");
                continue;  // not run here (another shard's chain) or not started
            }
            PointAnalysis& chain = const_cast<PointAnalysis&>(run.chain(id));
            const int64_t frames = read_configuration_frames(frames_path.string(), [&](const ConfigurationFrame& f) {
                chain.add(f.config, f.tap);
            });
            if (finished) {
                const int64_t expected = read_json(cdir / "chain.json").value("taps_recorded", int64_t{-1});
                if (frames != expected)
                    throw std::runtime_error(frames_path.string() + ": holds " + std::to_string(frames) +
                                             " configurations, but its chain.json records " + std::to_string(expected) +
                                             " recorded taps (a missing or extra frame: the run directory is damaged)");
            }
            total += frames;
            if (progress) progress(cdir.string(), frames);
        }
    if (total == 0)
        throw std::runtime_error(dir + ": no point_*/replica_*/configurations.bin holds a configuration (nothing to analyse)");
    return run.summarize();
}

}  // namespace arches
