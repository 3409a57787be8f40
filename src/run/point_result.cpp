// chain.json and the pooled point.json (see arches/point_result.h).
#include "arches/point_result.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "arches/convergence.h"
#include "arches/replica_statistics.h"
#include "arches/split_rhat.h"
#include "arches/steady_state.h"
#include "arches/tap_series.h"

namespace arches {
namespace {

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A number for a message, 4 significant digits.
std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

// One per-tap quantity of the recorded taps.
std::vector<double> recorded(const std::vector<TapRecord>& records, double TapRecord::*field) {
    std::vector<double> v;
    for (const TapRecord& r : records)
        if (r.recorded) v.push_back(r.*field);
    return v;
}

struct Quantity {
    const char* name;
    double TapRecord::*field;
};
// The per-tap quantities pooled over replicas, and tested for convergence.
const Quantity kPooled[] = {{"phi", &TapRecord::phi},
                            {"coordination", &TapRecord::mean_coordination},
                            {"psi6", &TapRecord::psi6}};

}  // namespace

json chain_result(const Scenario& sc, const ChainId& id, const std::vector<TapRecord>& records) {
    const PointDef def = sc.chain_def(id);
    const std::vector<double> phi = recorded(records, &TapRecord::phi);
    int capped = 0;
    double settle = 0.0;
    for (const TapRecord& r : records) {
        capped += r.capped ? 1 : 0;
        if (r.recorded) settle += r.settle_time;
    }
    const SteadyStateReport s = steady_state_report(phi, 4, sc.convergence.max_drift_sigma);
    json j = {{"gamma", def.gamma},
              {"replica", id.replica},
              {"seed", def.deposition.seed},
              {"start", sc.start == StartMode::Fresh || id.point == 0 ? "fresh deposition" : "previous point"},
              {"taps_settled", records.size()},
              {"taps_recorded", phi.size()},
              {"capped_taps", capped},
              {"mean_settle_time_recorded", phi.empty() ? 0.0 : settle / static_cast<double>(phi.size())},
              {"phi", {{"mean", s.mean}, {"std_dev", s.std_dev}, {"std_error", s.std_error},
                       {"autocorrelation_taps", s.tau}}},
              {"steady_state", {{"block_means", s.block_means}, {"drift_sigma", s.drift_sigma},
                                {"slope_per_tap", s.slope}, {"slope_sigma", s.slope_sigma}, {"steady", s.steady}}}};
    for (const Quantity& q : kPooled) {
        if (q.field == &TapRecord::phi) continue;
        j[q.name] = to_json(summarize_series(recorded(records, q.field)));
    }
    return j;
}

json pooled_point_result(const Scenario& sc, size_t point, const std::vector<std::vector<TapRecord>>& replicas) {
    json j = {{"gamma", sc.gammas.at(point)}, {"replicas", replicas.size()},
              {"start", sc.start == StartMode::Fresh || point == 0 ? "fresh deposition" : "previous point"}};
    int64_t recorded_taps = 0, capped = 0;
    double settle = 0.0;
    for (const auto& chain : replicas)
        for (const TapRecord& r : chain) {
            capped += r.capped ? 1 : 0;
            if (r.recorded) {
                ++recorded_taps;
                settle += r.settle_time;
            }
        }
    j["taps_recorded"] = recorded_taps;
    j["capped_taps"] = capped;
    j["mean_settle_time_recorded"] = recorded_taps ? settle / static_cast<double>(recorded_taps) : 0.0;
    json rhat = json::object();
    // The point's verdict reads phi alone (the analysis adds the in-arch fraction).
    std::map<std::string, std::vector<std::vector<double>>> phi;
    for (const Quantity& q : kPooled) {
        std::vector<std::vector<double>> chains;
        for (const auto& chain : replicas) chains.push_back(recorded(chain, q.field));
        j[q.name] = to_json(summarize_replica_series(chains));
        rhat[q.name] = num(split_rhat_or_nan(chains));
        if (q.field == &TapRecord::phi) phi["phi"] = std::move(chains);
    }
    j["rhat"] = rhat;
    const ConvergenceReport c = assess_convergence(phi, sc.convergence);
    const SteadyStateReport& d = c.drift;
    j["steady_state"] = {{"rule", convergence_rule_name(sc.convergence.rule)},
                         {"max_rhat", sc.convergence.max_rhat},
                         {"max_drift_sigma", sc.convergence.max_drift_sigma},
                         {"rhat_phi", num(c.rhat.at("phi"))},
                         {"replica_averaged_phi",
                          {{"block_means", d.block_means}, {"drift_sigma", d.drift_sigma},
                           {"slope_per_tap", d.slope}, {"slope_sigma", d.slope_sigma}, {"steady", d.steady}}},
                         {"steady", c.steady},
                         {"reason", c.reason}};
    return j;
}

std::string every_tap_capped(const Scenario& sc, const std::vector<TapRecord>& records) {
    // The recorded taps are the chain's results: a deposition (or a discarded
    // tap) that settled does not certify them.
    size_t recorded_taps = 0, capped = 0;
    for (const TapRecord& r : records) {
        capped += r.capped ? 1 : 0;
        if (!r.recorded) continue;
        ++recorded_taps;
        if (!r.capped) return "";
    }
    if (recorded_taps == 0) return "";
    return "every recorded tap (" + std::to_string(recorded_taps) +
           ") hit the settling cap /equilibrium/max_settle_time = " + short_number(sc.point.equilibrium.max_settle_time) +
           " (" + std::to_string(capped) + " of the chain's " + std::to_string(records.size()) +
           " settles did), so no configuration of this chain is certified static (check /system/time_step and "
           "/equilibrium)";
}

}  // namespace arches
