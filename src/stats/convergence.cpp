// The convergence rules of a Gamma point (arches/convergence.h).
#include "arches/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "arches/errors.h"
#include "arches/split_rhat.h"
#include "arches/student_t.h"

namespace arches {

namespace {

const std::pair<ConvergenceRule, const char*> kRules[] = {
    {ConvergenceRule::EnsembleNoResolvedDrift, "ensemble-no-resolved-drift"},
    {ConvergenceRule::EnsembleStationary, "ensemble-stationary"},
    {ConvergenceRule::ReplicasAgree, "replicas-agree"},
    {ConvergenceRule::EachReplicaStationary, "each-replica-stationary"}};

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

void append(std::string& reason, const std::string& part) { reason += (reason.empty() ? "" : "; ") + part; }

double mean_of(const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x / static_cast<double>(v.size());
    return m;
}

// Between-replica standard error of the mean of v: sd / sqrt(size).
double sem_of(const std::vector<double>& v) {
    if (v.size() < 2) return std::numeric_limits<double>::infinity();
    const double m = mean_of(v);
    double ss = 0.0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}

// From each replica's own drift test (its slope and mean).
ConvergenceReport::EnsembleDrift ensemble_drift(const std::vector<SteadyStateReport>& own, double max_sigma) {
    ConvergenceReport::EnsembleDrift e;
    std::vector<double> changes, means;
    for (const SteadyStateReport& r : own) {
        if (r.n < 3) continue;
        changes.push_back(r.slope * (r.n - 1));
        means.push_back(r.mean);
    }
    e.replicas = static_cast<int>(changes.size());
    if (e.replicas < 2) {
        e.t_bound = e.t_resolved = std::numeric_limits<double>::infinity();
        e.change = changes.empty() ? 0.0 : changes.front();
        e.change_sem = e.mean_sem = std::numeric_limits<double>::infinity();
        return e;  // not steady: nothing to compare the change with
    }
    e.change = mean_of(changes);
    e.change_sem = sem_of(changes);
    e.mean_sem = sem_of(means);
    e.t = e.change == 0.0 ? 0.0 : e.change / e.change_sem;
    // The normal's two-sided probability at max_sigma, as a t bound with M - 1 dof.
    e.t_bound = student_t_quantile(0.5 + 0.5 * std::erf(max_sigma / std::sqrt(2.0)), e.replicas - 1.0);
    e.t_resolved = student_t_quantile(0.975, e.replicas - 1.0);
    const bool significant = !(std::fabs(e.t) < e.t_bound);
    e.steady = !significant && std::fabs(e.change) <= e.mean_sem;
    e.no_resolved_drift = !significant && !(std::fabs(e.t) >= e.t_resolved && std::fabs(e.change) > e.mean_sem);
    return e;
}

}  // namespace

const char* convergence_rule_name(ConvergenceRule rule) {
    for (const auto& [r, name] : kRules)
        if (r == rule) return name;
    return "unknown";
}

ConvergenceRule parse_convergence_rule(const std::string& name, const std::string& parameter) {
    std::string choices;
    for (const auto& [r, n] : kRules) {
        if (name == n) return r;
        choices += (choices.empty() ? "" : " or ") + std::string(n);
    }
    throw InvalidParameter(parameter, "'" + name + "'", choices);
}

void validate(const ConvergenceDef& def) {
    if (std::string(convergence_rule_name(def.rule)) == "unknown")
        throw InvalidParameter("convergence.rule", std::to_string(static_cast<int>(def.rule)),
                               "ensemble-no-resolved-drift, ensemble-stationary, replicas-agree or "
                               "each-replica-stationary");
    if (!(def.max_rhat > 1.0 && def.max_rhat <= 10.0))
        throw InvalidParameter("convergence.max_rhat", format_value(def.max_rhat), "1 < max_rhat <= 10");
    if (!(def.max_drift_sigma > 0.0 && std::isfinite(def.max_drift_sigma)))
        throw InvalidParameter("convergence.max_drift_sigma", format_value(def.max_drift_sigma), "a finite number > 0");
}

ConvergenceReport assess_convergence(const std::map<std::string, std::vector<std::vector<double>>>& series,
                                     const ConvergenceDef& def) {
    const auto phi_it = series.find("phi");
    if (phi_it == series.end())
        throw InvalidParameter("convergence series", "no \"phi\"", "the per-tap phi series of every replica");
    ConvergenceReport c;
    std::string rhat_reason, drift_reason, ensemble_reason, resolved_reason;
    for (const auto& [name, chains] : series) {
        const double r = split_rhat_or_nan(chains);
        c.rhat[name] = r;
        if (!(r < def.max_rhat))
            append(rhat_reason, "R-hat of " + name + " " + (std::isfinite(r) ? number(r) : std::string("undefined")) +
                                    " >= " + number(def.max_rhat));
        std::vector<SteadyStateReport>& own = c.replica_drift[name];
        for (size_t k = 0; k < chains.size(); ++k) {
            own.push_back(steady_state_report(chains[k], 4, def.max_drift_sigma));
            if (own.back().n < 2)
                append(drift_reason, "replica " + std::to_string(k) + ": " + name + " has " +
                                         std::to_string(own.back().n) + " recorded taps, the drift test needs 2");
            else if (!own.back().steady)
                append(drift_reason, "replica " + std::to_string(k) + ": " + name + " drifts by " +
                                         number(own.back().drift_sigma) + " sigma (slope " +
                                         number(own.back().slope_sigma) + " sigma)");
        }
        const ConvergenceReport::EnsembleDrift e = ensemble_drift(own, def.max_drift_sigma);
        c.ensemble_drift[name] = e;
        const std::string drift_numbers = "the replicas' " + name + " changes by " + number(e.change) +
                                          " over the window (t = " + number(e.t) + ", bound " + number(e.t_bound);
        if (e.replicas < 2) {
            const std::string few = name + ": " + std::to_string(e.replicas) +
                                    " replicas with >= 3 taps, the ensemble drift needs 2";
            append(ensemble_reason, few);
            append(resolved_reason, few);
        } else {
            if (!e.steady) append(ensemble_reason, drift_numbers + ", the mean's sem " + number(e.mean_sem) + ")");
            if (!e.no_resolved_drift)
                append(resolved_reason, drift_numbers + (std::fabs(e.t) < e.t_bound
                                                             ? ", resolved beyond t = " + number(e.t_resolved) +
                                                                   " and above the mean's sem " + number(e.mean_sem)
                                                             : std::string()) +
                                            ")");
        }
    }
    // The replica-averaged phi over the taps every replica has.
    const auto& phi = phi_it->second;
    size_t n = std::numeric_limits<size_t>::max();
    for (const auto& chain : phi) n = std::min(n, chain.size());
    std::vector<double> average(phi.empty() ? 0 : n, 0.0);
    for (const auto& chain : phi)
        for (size_t t = 0; t < average.size(); ++t) average[t] += chain[t] / static_cast<double>(phi.size());
    c.drift = steady_state_report(average, 4, def.max_drift_sigma);

    if (def.rule == ConvergenceRule::ReplicasAgree) {
        c.reason = rhat_reason;
        if (!c.drift.steady)
            append(c.reason, "the replica-averaged phi drifts by " + number(c.drift.drift_sigma) + " sigma (slope " +
                                 number(c.drift.slope_sigma) + " sigma)");
        c.steady = rhat_reason.empty() && c.drift.steady;
    } else if (def.rule == ConvergenceRule::EachReplicaStationary) {
        c.reason = phi.empty() ? std::string("no replicas") : drift_reason;
        c.steady = !phi.empty() && drift_reason.empty();
    } else if (def.rule == ConvergenceRule::EnsembleStationary) {
        c.reason = ensemble_reason;
        c.steady = ensemble_reason.empty();
    } else {
        c.reason = resolved_reason;
        c.steady = resolved_reason.empty();
    }
    return c;
}

}  // namespace arches
