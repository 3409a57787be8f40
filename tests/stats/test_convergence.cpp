// The two convergence rules of a point on synthetic replica series whose
// answers are known: chains parked at different levels (the crystallized
// monodisperse pile), chains of one level, and one chain still compacting.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "arches/convergence.h"
#include "arches/errors.h"
#include "arches/normal_distribution.h"
#include "arches/rng.h"

using namespace arches;

namespace {

using Series = std::map<std::string, std::vector<std::vector<double>>>;

// A chain of `taps` values: level + slope * tap + uniform noise of standard
// deviation 0.002 / sqrt(12) = 5.8e-4 (the pilot's tap-to-tap phi scatter is 1e-4 to 8e-3).
std::vector<double> chain(Rng& rng, double level, double slope, int taps) {
    std::vector<double> x;
    for (int k = 0; k < taps; ++k) x.push_back(level + slope * k + 0.002 * (rng.uniform() - 0.5));
    return x;
}

ConvergenceDef rule(ConvergenceRule r) {
    ConvergenceDef d;
    d.rule = r;
    return d;
}

}  // namespace

TEST(Convergence, ChainsParkedAtDifferentLevelsAreStationaryButDoNotAgree) {
    // Two replicas 0.04 apart in phi (the pilot's 0.83 / 0.87 at Gamma = 2.19), each flat.
    Rng rng(11);
    Series s{{"phi", {chain(rng, 0.83, 0.0, 50), chain(rng, 0.87, 0.0, 50)}}};
    const ConvergenceReport agree = assess_convergence(s, rule(ConvergenceRule::ReplicasAgree));
    // Rank-normalised R-hat saturates when chains do not overlap: every rank of
    // one chain is below every rank of the other, whatever the gap, which gives
    // 1.8 for two chains split in halves (plain R-hat would be 0.02 / 5.8e-4 = 34).
    EXPECT_GT(agree.rhat.at("phi"), 1.5);
    EXPECT_FALSE(agree.steady);
    EXPECT_EQ(agree.reason.rfind("R-hat of phi ", 0), 0u) << agree.reason;
    const ConvergenceReport own = assess_convergence(s, rule(ConvergenceRule::EachReplicaStationary));
    EXPECT_TRUE(own.steady) << own.reason;
    EXPECT_EQ(own.reason, "");
    EXPECT_DOUBLE_EQ(own.rhat.at("phi"), agree.rhat.at("phi"));  // reported either way
    ASSERT_EQ(own.replica_drift.at("phi").size(), 2u);
    for (const SteadyStateReport& r : own.replica_drift.at("phi")) EXPECT_LT(std::fabs(r.drift_sigma), 3.0);
}

TEST(Convergence, ChainsOfOneLevelPassBothRules) {
    // Four replicas of 200 taps at one level: R-hat - 1 is O(1/n), well below 0.05.
    Rng rng(12);
    Series s;
    for (int r = 0; r < 4; ++r) s["phi"].push_back(chain(rng, 0.85, 0.0, 200));
    const ConvergenceReport agree = assess_convergence(s, rule(ConvergenceRule::ReplicasAgree));
    EXPECT_LT(agree.rhat.at("phi"), 1.05);
    EXPECT_TRUE(agree.steady) << agree.reason;
    EXPECT_TRUE(assess_convergence(s, rule(ConvergenceRule::EachReplicaStationary)).steady);
}

TEST(Convergence, OneReplicaStillCompactingFailsEachReplicaStationaryAndIsNamed) {
    // Replica 1 compacts by 2e-4 per tap: its first and last blocks of 12 taps
    // differ by 0.0075. The drift's error uses the series' whole variance, the
    // ramp's 0.01^2 / 12 included: sqrt(2 * 2 * 0.5 * 8.6e-6 / 12) = 1.2e-3, so 6 sigma.
    Rng rng(13);
    Series s{{"phi", {chain(rng, 0.85, 0.0, 50), chain(rng, 0.84, 2e-4, 50), chain(rng, 0.86, 0.0, 50)}}};
    const ConvergenceReport own = assess_convergence(s, rule(ConvergenceRule::EachReplicaStationary));
    EXPECT_FALSE(own.steady);
    EXPECT_EQ(own.reason.rfind("replica 1: phi drifts by ", 0), 0u) << own.reason;
    EXPECT_EQ(own.reason.find("replica 0"), std::string::npos) << own.reason;
    EXPECT_GT(own.replica_drift.at("phi")[1].drift_sigma, 4.0);
}

TEST(Convergence, EveryQuantityIsTestedPerReplicaAndTooShortSeriesAreNamed) {
    Rng rng(14);
    Series s{{"phi", {chain(rng, 0.85, 0.0, 40), chain(rng, 0.85, 0.0, 40)}},
             {"psi6", {chain(rng, 0.60, 0.0, 40), chain(rng, 0.50, 5e-3, 40)}}};  // replica 1 orders
    const ConvergenceReport own = assess_convergence(s, rule(ConvergenceRule::EachReplicaStationary));
    EXPECT_FALSE(own.steady);
    EXPECT_NE(own.reason.find("replica 1: psi6 drifts"), std::string::npos) << own.reason;
    Series short_series{{"phi", {{0.85}, chain(rng, 0.85, 0.0, 40)}}};
    const ConvergenceReport one = assess_convergence(short_series, rule(ConvergenceRule::EachReplicaStationary));
    EXPECT_FALSE(one.steady);
    EXPECT_EQ(one.reason, "replica 0: phi has 1 recorded taps, the drift test needs 2");
}

TEST(Convergence, RulesAreChosenByNameAndBadNamesListTheChoices) {
    EXPECT_EQ(parse_convergence_rule("replicas-agree"), ConvergenceRule::ReplicasAgree);
    EXPECT_EQ(parse_convergence_rule("each-replica-stationary"), ConvergenceRule::EachReplicaStationary);
    EXPECT_STREQ(convergence_rule_name(ConvergenceRule::EachReplicaStationary), "each-replica-stationary");
    try {
        parse_convergence_rule("per-replica", "--convergence");
        FAIL() << "accepted a rule that does not exist";
    } catch (const InvalidParameter& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("--convergence"), std::string::npos) << m;
        EXPECT_NE(m.find("per-replica"), std::string::npos) << m;
        EXPECT_NE(m.find("each-replica-stationary"), std::string::npos) << m;
    }
    EXPECT_THROW(assess_convergence({{"psi6", {{0.5, 0.5}}}}, ConvergenceDef{}), InvalidParameter);
}

TEST(Convergence, ReplicasWanderingBothWaysAreAStationaryEnsemble) {
    // The N = 512 pilot at Gamma = 2.19: each replica at its own level, each
    // wandering by +-1e-4 per tap over 50 taps (a rearrangement every few taps),
    // half of them up and half down. Each replica's own slope is many sigma, but
    // the ensemble's mean change is 0 within its between-replica error.
    Rng rng(15);
    Series s;
    const double levels[] = {0.83, 0.87, 0.85, 0.82, 0.86, 0.84};
    for (int r = 0; r < 6; ++r) s["phi"].push_back(chain(rng, levels[r], (r % 2 ? 1e-4 : -1e-4), 50));
    const ConvergenceReport own = assess_convergence(s, rule(ConvergenceRule::EachReplicaStationary));
    EXPECT_FALSE(own.steady);
    const ConvergenceReport e = assess_convergence(s, ConvergenceDef{});  // the default rule
    EXPECT_TRUE(e.steady) << e.reason;
    const ConvergenceReport::EnsembleDrift& d = e.ensemble_drift.at("phi");
    EXPECT_EQ(d.replicas, 6);
    // Changes of +-4.9e-3 (1e-4 x 49), each blurred by the noise's slope error
    // 5.8e-4 sqrt(12 / 50^3) x 49 = 2.8e-4: mean ~0, and the sample sd
    // 4.9e-3 sqrt(6 / 5) over sqrt(6) gives the sem 4.9e-3 / sqrt(5) = 2.2e-3.
    EXPECT_LT(std::fabs(d.change), 1e-3);
    EXPECT_NEAR(d.change_sem, 4.9e-3 / std::sqrt(5.0), 0.3e-3);
    EXPECT_NEAR(d.t_bound, 5.52, 0.05);  // t with 5 dof at the normal's 3-sigma 99.73 %
    // The levels' spread (sd 0.0187) gives the mean's sem 0.0076.
    EXPECT_NEAR(d.mean_sem, 0.0187 / std::sqrt(6.0), 0.0005);
}

TEST(Convergence, AnEnsembleStillCompactingIsNotSteadyAndTheRelevanceBoundCatchesFewReplicas) {
    // Every replica compacts by 1e-4 per tap: the change 4.9e-3 over 50 taps is
    // 5x the mean's sem (levels 0.002 apart: sem 0.001), so the drift matters.
    Rng rng(16);
    Series s;
    for (int r = 0; r < 6; ++r) s["phi"].push_back(chain(rng, 0.85 + 0.002 * (r - 2.5), 1e-4, 50));
    const ConvergenceReport e = assess_convergence(s, ConvergenceDef{});
    EXPECT_FALSE(e.steady);
    EXPECT_EQ(e.reason.rfind("the replicas' phi changes by 0.004", 0), 0u) << e.reason;
    EXPECT_GT(e.ensemble_drift.at("phi").t, e.ensemble_drift.at("phi").t_bound);
    // Two replicas: the t bound with 1 dof is 236, so the t-test alone would pass
    // anything; ensemble-stationary's point estimate above the mean's sem still
    // fails the point. ensemble-no-resolved-drift asks the drift to be resolved
    // too, |t| >= t_{0.975, 1} = 12.7: the changes 4.9e-3 and 5.9e-3 give
    // t ~ 11, so with two replicas it calls this point steady (its price for
    // not failing stationary points: the calibration test below).
    Series two{{"phi", {chain(rng, 0.85, 1e-4, 50), chain(rng, 0.851, 1.2e-4, 50)}}};
    const ConvergenceReport::EnsembleDrift d =
        assess_convergence(two, rule(ConvergenceRule::EnsembleStationary)).ensemble_drift.at("phi");
    EXPECT_GT(d.t_bound, 200.0);
    EXPECT_LT(std::fabs(d.t), d.t_bound);
    EXPECT_GT(std::fabs(d.change), d.mean_sem);
    EXPECT_FALSE(d.steady);
    EXPECT_NEAR(d.t_resolved, 12.706, 0.001);
    EXPECT_LT(std::fabs(d.t), d.t_resolved);
    EXPECT_TRUE(d.no_resolved_drift);
    // Three replicas resolve it: t_{0.975, 2} = 4.30.
    Series three = two;
    three["phi"].push_back(chain(rng, 0.849, 1.1e-4, 50));
    const ConvergenceReport r3 = assess_convergence(three, ConvergenceDef{});
    EXPECT_FALSE(r3.steady);
    EXPECT_NE(r3.reason.find("resolved beyond t = 4.303"), std::string::npos) << r3.reason;
    Series one{{"phi", {chain(rng, 0.85, 0.0, 50)}}};
    const ConvergenceReport single = assess_convergence(one, ConvergenceDef{});
    EXPECT_FALSE(single.steady);
    EXPECT_EQ(single.reason, "phi: 1 replicas with >= 3 taps, the ensemble drift needs 2");
}

namespace {

// An AR(1) chain x_t = a x_{t-1} + e_t, e_t ~ N(0, 1), started in its stationary
// law, plus `offset` and a linear ramp of `ramp` over the window.
// tau_int = (1 + a) / (2 (1 - a)): 4.5 at a = 0.8, so sem of the mean over 50 taps =
// sqrt(var 2 tau / n) with var = 1 / (1 - a^2) = 2.78: 0.71.
std::vector<double> ar1(Rng& rng, double a, int taps, double offset, double ramp) {
    std::vector<double> x;
    double v = standard_normal_deviate(rng) / std::sqrt(1.0 - a * a);
    for (int t = 0; t < taps; ++t) {
        if (t > 0) v = a * v + standard_normal_deviate(rng);
        x.push_back(offset + v + ramp * t / (taps - 1.0));
    }
    return x;
}

// The fraction of `points` synthetic points called steady by `r`: M replicas of
// 50 taps, four independent quantities, each replica offset by spread x the
// window mean's error (deposits that differ), each series ramped by drift x it.
double steady_fraction(ConvergenceRule r, int replicas, double spread, double drift, int points, uint64_t seed) {
    const double a = 0.8, noise = std::sqrt(1.0 / (1.0 - a * a) * (1.0 + a) / (1.0 - a) / 50.0);
    Rng rng(seed);
    int steady = 0;
    for (int p = 0; p < points; ++p) {
        Series s;
        for (const char* q : {"phi", "coordination", "psi6", "in_arch_fraction"})
            for (int k = 0; k < replicas; ++k)
                s[q].push_back(ar1(rng, a, 50, spread * noise * standard_normal_deviate(rng), drift * noise));
        steady += assess_convergence(s, rule(r)).steady ? 1 : 0;
    }
    return static_cast<double>(steady) / points;
}

}  // namespace

// The ensemble rules' calibration on points whose answer is known. Stationary
// chains that mix (no spread between deposits): the t-test at 3 sigma passes a
// quantity with probability 99.73 %, and the resolved-and-relevant test fails it
// only if |t| >= t_{0.975} (5 %, less the part above the t bound), so four
// quantities pass together in about 0.95^4 = 81 % or more. ensemble-stationary's
// point-estimate test |D| <= sem fails them: D's noise is sqrt(12) x the window
// mean's, so a quantity passes in P(|t_3| < 1 / sqrt(12)) ~ 21 % and four in
// ~0.2 %. With deposits 30 window errors apart both rules pass (98 %). A drift
// of 10 window errors is caught by both. Bounds: 300 points, binomial sd
// <= 0.029; each bound is >= 4 sd from the expected fraction.
TEST(Convergence, TheEnsembleRulesAreCalibratedOnStationaryAndDriftingChains) {
    const auto resolved = ConvergenceRule::EnsembleNoResolvedDrift, point = ConvergenceRule::EnsembleStationary;
    EXPECT_GT(steady_fraction(resolved, 4, 0.0, 0.0, 300, 21), 0.70);  // measured 0.85 (python, 600 points)
    EXPECT_LT(steady_fraction(point, 4, 0.0, 0.0, 300, 21), 0.05);     // measured 0.002
    EXPECT_GT(steady_fraction(resolved, 6, 0.0, 0.0, 300, 22), 0.70);  // 0.84
    EXPECT_GT(steady_fraction(resolved, 4, 30.0, 0.0, 300, 23), 0.90);  // 0.99
    EXPECT_GT(steady_fraction(point, 4, 30.0, 0.0, 300, 23), 0.90);     // 0.98
    EXPECT_LT(steady_fraction(resolved, 4, 0.0, 10.0, 300, 24), 0.05);  // 0.00
    EXPECT_LT(steady_fraction(resolved, 6, 10.0, 10.0, 300, 25), 0.05); // 0.00
}
