// A run directory's saved configurations analysed again (arches/run_directory_analysis.h).
#include "arches/run_directory_analysis.h"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "arches/configuration_frames.h"
#include "arches/json_file.h"
#include "arches/run_analysis.h"

namespace arches {
namespace fs = std::filesystem;

std::vector<PointResult> analyze_run_directory(
    const std::string& dir, const PointAnalysisDef& def_in,
    const std::function<void(const std::string& chain_dir, int64_t frames)>& progress) {
    if (!fs::is_directory(dir)) throw std::runtime_error("run directory " + dir + " does not exist");
    const fs::path resolved = fs::path(dir) / "scenario.resolved.json";
    if (!fs::exists(resolved)) throw std::runtime_error(dir + ": not an arches run directory (no scenario.resolved.json)");
    const nlohmann::json sc = read_json_object(resolved.string(), "the run's resolved scenario");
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
                const int64_t expected = read_json_object((cdir / "chain.json").string(), "the chain's result (docs/outputs.md)").value("taps_recorded", int64_t{-1});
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
