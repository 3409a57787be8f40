// Between-replica mean and standard error (see arches/replica_statistics.h).
#include "arches/replica_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arches/errors.h"

namespace arches {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void validate(const SeriesSummary& s, size_t r) {
    const std::string p = "summarize_replicas replicas[" + std::to_string(r) + "].";
    if (std::isinf(s.mean))
        throw InvalidParameter(p + "mean", format_value(s.mean), "a finite number, or NaN for no data");
    if (s.sem < 0.0) throw InvalidParameter(p + "sem", format_value(s.sem), ">= 0, or NaN for fewer than 2 taps");
    if (s.taps < 0) throw InvalidParameter(p + "taps", std::to_string(s.taps), ">= 0");
    if (!std::isnan(s.mean) && !(std::isfinite(s.tau_int) && s.tau_int >= 0.0))
        throw InvalidParameter(p + "tau_int", format_value(s.tau_int), "a finite number >= 0 [taps]");
}

}  // namespace

ReplicaSummary summarize_replicas(const std::vector<SeriesSummary>& replicas) {
    ReplicaSummary out;
    double sum = 0.0, sum_sem2 = 0.0;
    for (size_t r = 0; r < replicas.size(); ++r) {
        const SeriesSummary& s = replicas[r];
        validate(s, r);
        if (std::isnan(s.mean)) {
            ++out.empty_replicas;
            continue;
        }
        ++out.replicas;
        sum += s.mean;
        sum_sem2 += s.sem * s.sem;  // NaN propagates: sem_within unknown
        out.taps += s.taps;
        // tau below 1/2 (anticorrelated taps, or 0 for a constant series) would count
        // more independent taps than there are: n_eff never exceeds the taps.
        out.n_eff += static_cast<double>(s.taps) / (2.0 * std::max(s.tau_int, 0.5));
    }
    const int32_t m = out.replicas;
    out.dof = m > 0 ? m - 1 : 0;
    out.sem_is_lower_bound = m == 1;
    if (m == 0) {
        out.mean = out.sem = out.sem_between = out.sem_within = out.sd_between = kNaN;
        return out;
    }
    const double md = static_cast<double>(m);
    out.mean = sum / md;
    out.sem_within = std::sqrt(sum_sem2) / md;
    if (m == 1) {
        out.sd_between = out.sem_between = kNaN;
        out.sem = out.sem_within;
        return out;
    }
    double ss = 0.0;
    for (const SeriesSummary& s : replicas)
        if (!std::isnan(s.mean)) ss += (s.mean - out.mean) * (s.mean - out.mean);
    out.sd_between = std::sqrt(ss / (md - 1.0));
    out.sem_between = out.sd_between / std::sqrt(md);
    out.sem = std::isnan(out.sem_within) ? out.sem_between : std::max(out.sem_between, out.sem_within);
    return out;
}

ReplicaSummary summarize_replica_series(const std::vector<std::vector<double>>& series) {
    std::vector<SeriesSummary> summaries;
    summaries.reserve(series.size());
    for (const std::vector<double>& s : series) summaries.push_back(summarize_series(s));
    return summarize_replicas(summaries);
}

nlohmann::json to_json(const ReplicaSummary& s) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    return {{"mean", num(s.mean)},
            {"sem", num(s.sem)},
            {"sem_between", num(s.sem_between)},
            {"sem_within", num(s.sem_within)},
            {"sem_is_lower_bound", s.sem_is_lower_bound},
            {"replicas", s.replicas},
            {"empty_replicas", s.empty_replicas},
            {"dof", s.dof},
            {"n_eff", num(s.n_eff)},
            {"taps", s.taps}};
}

SeriesSummary pool_summaries(const std::vector<SeriesSummary>& replicas) {
    const ReplicaSummary rs = summarize_replicas(replicas);
    SeriesSummary out;
    for (const SeriesSummary& r : replicas) {
        out.replicas.means.push_back(r.mean);
        // An extreme replaces the initial NaN or a larger (smaller) one; a NaN extreme never counts.
        if (std::isfinite(r.min) && !(r.min >= out.min)) out.min = r.min;
        if (std::isfinite(r.max) && !(r.max <= out.max)) out.max = r.max;
    }
    out.replicas.count = rs.replicas;
    out.replicas.sem_is_lower_bound = rs.sem_is_lower_bound;
    out.replicas.sem_between = rs.sem_between;
    out.replicas.sd_between = rs.sd_between;
    out.replicas.sem_within = rs.sem_within;
    out.replicas.n_eff = rs.n_eff;
    out.replicas.dof = rs.dof;
    if (rs.replicas == 0) {
        out.mean = out.sem = out.std = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    if (rs.replicas == 1) {  // the chain's own summary, bit for bit
        for (const SeriesSummary& r : replicas)
            if (std::isfinite(r.mean)) {
                const SeriesSummary::Replicas keep = out.replicas;
                out = r;
                out.replicas = keep;  // min and max are this replica's own
            }
        return out;
    }
    out.mean = rs.mean;
    out.sem = rs.sem;
    out.taps = rs.taps;
    double std_sum = 0.0, tau_sum = 0.0;
    int32_t window = 0;
    for (const SeriesSummary& r : replicas)
        if (std::isfinite(r.mean)) {
            std_sum += r.std;
            tau_sum += r.tau_int;
            window = std::max(window, r.window);
        }
    out.std = std_sum / rs.replicas;
    out.tau_int = tau_sum / rs.replicas;
    out.window = window;
    return out;
}

}  // namespace arches
