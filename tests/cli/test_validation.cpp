// Bad input is rejected before anything runs, with a message that names the
// parameter, shows its value exactly (format_value, 17 digits) and says what is
// allowed: "invalid <parameter> = <value>: expected <range>".
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "arches/errors.h"
#include "arches/scenario.h"
#include "arches/tapping.h"
#include "cli_runner.h"
#include "pile_fixture.h"

using namespace arches;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Runs `f`, which must throw InvalidParameter naming `parameter`, quoting `value` and
// containing `expected_fragment` in its "expected ..." part.
void expect_rejected(const std::function<void()>& f, const std::string& parameter, const std::string& value,
                     const std::string& expected_fragment) {
    SCOPED_TRACE(parameter + " = " + value);
    try {
        f();
        ADD_FAILURE() << "accepted";
    } catch (const InvalidParameter& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.parameter(), parameter) << what;
        EXPECT_NE(what.find(parameter + " = " + value + ": expected "), std::string::npos) << what;
        EXPECT_NE(what.find(expected_fragment), std::string::npos) << what;
    }
}

void expect_pile_rejected(const std::function<void(PileDef&)>& edit, const std::string& parameter,
                          const std::string& value, const std::string& expected_fragment) {
    PileDef def;
    edit(def);
    expect_rejected([&] { validate(def); }, parameter, value, expected_fragment);
    // The constructor validates too: no pile is ever built from a bad definition.
    expect_rejected([&] { Pile pile(def); }, parameter, value, expected_fragment);
}

}  // namespace

TEST(Validation, DefaultsAreValid) {
    EXPECT_NO_THROW(validate(PileDef{}));
    EXPECT_NO_THROW(validate(DepositionDef{}));
}

TEST(Validation, GrainCountMustBePositive) {
    for (int n : {0, -5}) {
        DepositionDef dep;
        dep.grain_count = n;
        expect_rejected([&] { validate(dep); }, "grain_count", std::to_string(n), ">= 1");
        // deposit_dilute validates before it adds anything.
        Pile pile(PileDef{});
        expect_rejected([&] { deposit_dilute(pile, dep); }, "grain_count", std::to_string(n), ">= 1");
        EXPECT_EQ(pile.grain_count(), 0);
    }
}

TEST(Validation, BoxMustHoldAGrain) {
    expect_pile_rejected([](PileDef& d) { d.box_width = 0.5; }, "box_width", "0.5", ">= the grain diameter 1");
    expect_pile_rejected([](PileDef& d) { d.box_width = kNaN; }, "box_width", "nan", "finite");
}

// dt = 1e-4 resolves a grain-grain contact (t_c = 0.00947) in 94.7 steps; 10 are
// required, so dt above 9.47e-4 is refused.
TEST(Validation, TimeStepMustResolveTheContact) {
    expect_pile_rejected([](PileDef& d) { d.time_step = 2e-3; }, "time_step", "0.002",
                         "<= 0.00094722582");
    expect_pile_rejected([](PileDef& d) { d.time_step = -1e-4; }, "time_step", "-0.0001", "> 0");
    expect_pile_rejected([](PileDef& d) { d.time_step = kNaN; }, "time_step", "nan", "> 0");
    // dt = 9.4e-4 resolves the normal contact but not the tangential dashpot of a
    // grain-grain contact (gamma_s dt / (m/6) = 1.13 > 1: it would reverse v_t each step).
    PileDef tight;
    tight.time_step = 9.4e-4;
    expect_rejected([&] { validate(tight); }, "tangential_damping", "200", "<= 177.30496453900707");
    tight.time_step = 8e-4;  // 11.8 steps per contact, gamma_s dt / (m/6) = 0.96
    EXPECT_NO_THROW(validate(tight));
}

// A stiff tangential spring (k_s = 100 k_n, m_eff = m/6) oscillates faster than any
// normal contact; dt = 1e-4 must then be refused too.
TEST(Validation, TimeStepMustResolveTheTangentialSpring) {
    expect_pile_rejected([](PileDef& d) { d.contact_law.tangential_stiffness = 1e7; }, "time_step", "0.0001",
                         "tangential spring");
}

// Overdamped contacts have no duration; the dashpot itself must be resolved:
// gamma dt <= m_eff, i.e. gamma_n <= 0.5 / 1e-4 = 5000 and gamma_s <= (1/6) / 1e-4.
TEST(Validation, DashpotMustNotReverseTheVelocityInOneStep) {
    expect_pile_rejected([](PileDef& d) { d.contact_law.normal_damping = 1e5; }, "normal_damping", "100000",
                         "<= 5000");
    expect_pile_rejected([](PileDef& d) { d.contact_law.tangential_damping = 1e5; }, "tangential_damping",
                         "100000", "<= 1666.6666666666");
    PileDef ok;
    ok.contact_law.normal_damping = 4000.0;  // overdamped (beta^2 > k/m) yet resolved
    EXPECT_NO_THROW(validate(ok));
}

TEST(Validation, ContactCoefficientsMustBeNonNegative) {
    expect_pile_rejected([](PileDef& d) { d.contact_law.normal_stiffness = -1.0; }, "normal_stiffness", "-1", "> 0");
    expect_pile_rejected([](PileDef& d) { d.contact_law.tangential_stiffness = -1.0; }, "tangential_stiffness", "-1",
                         "> 0");
    expect_pile_rejected([](PileDef& d) { d.contact_law.normal_damping = -300.0; }, "normal_damping", "-300", ">= 0");
    expect_pile_rejected([](PileDef& d) { d.contact_law.tangential_damping = -1.0; }, "tangential_damping", "-1",
                         ">= 0");
    expect_pile_rejected([](PileDef& d) { d.contact_law.friction = -0.1; }, "friction", "-0.10000000000000001",
                         ">= 0");
    expect_pile_rejected([](PileDef& d) { d.contact_law.friction = kNaN; }, "friction", "nan", "finite");
    expect_pile_rejected([](PileDef& d) { d.contact_law.normal_stiffness = kNaN; }, "normal_stiffness", "nan",
                         "finite");
}

TEST(Validation, GrainPropertiesAndGravityMustBeFinite) {
    expect_pile_rejected([](PileDef& d) { d.grain_mass = 0.0; }, "grain_mass", "0", "> 0");
    expect_pile_rejected([](PileDef& d) { d.grain_diameter = -1.0; }, "grain_diameter", "-1", "> 0");
    expect_pile_rejected([](PileDef& d) { d.gravity_z = kNaN; }, "gravity_z", "nan", "finite");
    expect_pile_rejected([](PileDef& d) { d.gravity_x = INFINITY; }, "gravity_x", "inf", "finite");
}

TEST(Validation, DepositionParametersAreChecked) {
    auto dep_rejected = [](const std::function<void(DepositionDef&)>& edit, const std::string& parameter,
                           const std::string& value, const std::string& fragment) {
        DepositionDef dep;
        edit(dep);
        expect_rejected([&] { validate(dep); }, parameter, value, fragment);
    };
    dep_rejected([](DepositionDef& d) { d.packing_fraction = 0.7; }, "deposition.packing_fraction", "0.69999999999999996",
                 "0 < phi <= 0.5");
    dep_rejected([](DepositionDef& d) { d.packing_fraction = kNaN; }, "deposition.packing_fraction", "nan", "0 < phi");
    dep_rejected([](DepositionDef& d) { d.min_gap = -0.1; }, "deposition.min_gap", "-0.10000000000000001", "0 <= gap");
    dep_rejected([](DepositionDef& d) { d.max_speed = kNaN; }, "deposition.max_speed", "nan", ">= 0");
}

TEST(Validation, GrainsMustStartInsideTheBoxWithFiniteState) {
    Pile pile(PileDef{});
    expect_rejected([&] { pile.add_grain({-1.0, 5.0}); }, "grain 0.x", "-1", "inside the box");
    expect_rejected([&] { pile.add_grain({12.0, 5.0}); }, "grain 0.x", "12", "x <= 11.89");
    expect_rejected([&] { pile.add_grain({5.0, 0.2}); }, "grain 0.z", "0.20000000000000001", "above the floor");
    expect_rejected([&] { pile.add_grain({kNaN, 5.0}); }, "grain 0.x", "nan", "finite");
    GrainInit g{5.0, 5.0};
    g.vz = kNaN;
    expect_rejected([&] { pile.add_grain(g); }, "grain 0.vz", "nan", "finite");
    EXPECT_EQ(pile.grain_count(), 0);  // nothing was added
    EXPECT_EQ(pile.add_grain({5.0, 5.0}), 0);
}

// The same rules reach the user of `arches deposit`: exit code 2 and the message on
// stderr. A valid run prints one JSON object whose numbers obey their physical bounds.
TEST(Validation, DepositCommandRejectsBadInputAndSummarizesGoodInput) {
    using arches_test::run_cli;
    const arches_test::CliResult zero = run_cli({"deposit", "-n", "0"});
    EXPECT_EQ(zero.exit_code, 2);
    EXPECT_NE(zero.err.find("invalid grain_count = 0: expected an integer >= 1"), std::string::npos) << zero.err;
    const arches_test::CliResult law = run_cli({"deposit", "--tangential-law", "coulomb"});
    EXPECT_EQ(law.exit_code, 2);
    EXPECT_NE(law.err.find("invalid --tangential-law = \"coulomb\": expected one of paper_literal"), std::string::npos)
        << law.err;

    const arches_test::CliResult ok =
        run_cli({"deposit", "-n", "16", "-L", "4.39", "--max-time", "20", "--json", "--normal-law",
                 "linear_dashpot_no_tension", "--tangential-law", "truncated_spring"});
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    const nlohmann::json j = nlohmann::json::parse(ok.out);
    EXPECT_EQ(j["grains"], 16);
    EXPECT_EQ(j["normal_law"], "linear_dashpot_no_tension");
    EXPECT_EQ(j["tangential_law"], "truncated_spring");
    EXPECT_TRUE(j["at_rest"].get<bool>());
    // The dilute start is 8.2 d tall: the top grain needs sqrt(2 * 8) = 4 time units to
    // land, plus the 1 time unit the rest test must hold (measured 11.8). Before
    // run_until_rest looked for grains in free flight it reported rest at t = 1.0 with
    // all 16 grains in the air (every one a "rattler").
    EXPECT_GT(j["settle_time"].get<double>(), 5.0);
    EXPECT_LE(j["settle_time"].get<double>(), 20.0 + 1e-9);
    const double sliding = j["sliding_fraction"], phi = j["packing_fraction"], z = j["coordination"];
    EXPECT_GE(sliding, 0.0);
    EXPECT_LE(sliding, 1.0);
    // Disks cannot pack denser than the hexagonal pi / (2 sqrt 3) = 0.9069 (plus the
    // ~1e-3 overlaps); a 4-layer deposit is well above the dilute start's 0.35.
    EXPECT_GT(phi, 0.5);
    EXPECT_LT(phi, 0.91);
    // Contacts per grain (walls once): at most 6 neighbours in 2D.
    EXPECT_GT(z, 1.0);
    EXPECT_LE(z, 6.0);
    EXPECT_EQ(j["state_hash"].get<std::string>().size(), 16u);
}

// dt = 1e-25 "completed" with every tap one step long (the settle's step counts
// overflowed) and 1e-18 ran for ever: a grain-grain contact may span at most 1e4
// steps, i.e. dt >= t_c / 1e4 = 9.47e-7 for the paper's contact.
TEST(Validation, TimeStepMustNotBeUselesslySmall) {
    expect_pile_rejected([](PileDef& d) { d.time_step = 1e-25; }, "time_step", "1e-25",
                         ">= 9.4722582509948284e-07 so that a grain-grain contact (duration 0.0094722582509948281) "
                         "spans at most 10000 steps");
    expect_pile_rejected([](PileDef& d) { d.time_step = 1e-18; }, "time_step", "1.0000000000000001e-18",
                         ">= 9.4722582509948284e-07");
    PileDef fine;
    fine.time_step = 9.5e-7;  // 9971 steps per contact
    EXPECT_NO_THROW(validate(fine));
    // An overdamped contact (k_n = 50, gamma_n = 300) has no duration: its undamped
    // half period pi sqrt(m_eff / k_n) = 0.314 sets the bound.
    PileDef soft;
    soft.contact_law.normal_stiffness = 50.0;
    EXPECT_NO_THROW(validate(soft));
    soft.time_step = 1e-9;
    expect_rejected([&] { validate(soft); }, "time_step", "1.0000000000000001e-09",
                    "(overdamped, undamped half period 0.3141592653589");
}

// protocol.frequency = 1e-300 passed validation, then failed at the first tap with
// "invalid box pulse = inf". The pulse 1/(2 nu) must span 10 steps, and the pulse
// and the window must fit in the settle cap, or no tap can ever settle.
TEST(Validation, TapPulseMustBeResolvedAndEndBeforeTheSettleCap) {
    auto point_rejected = [](const std::function<void(PointDef&)>& edit, const std::string& parameter,
                             const std::string& value, const std::string& fragment) {
        PointDef def;
        edit(def);
        expect_rejected([&] { validate(def); }, parameter, value, fragment);
        expect_rejected([&] { PointRunner runner(def); }, parameter, value, fragment);
    };
    point_rejected([](PointDef& d) { d.frequency = 1e-300; }, "protocol.frequency", "1e-300",
                   ">= 0.0050505050505050509 so that the tap's pulse 1/(2 nu) = 5.0000000000000003e+299 and "
                   "equilibrium.window = 1 fit in equilibrium.max_settle_time = 100 (a tap that outlasts it can never "
                   "settle)");
    point_rejected([](PointDef& d) { d.frequency = 600.0; }, "protocol.frequency", "600",
                   "so that the tap's pulse 1/(2 nu) = 0.00083333333333333");
    point_rejected([](PointDef& d) { d.equilibrium.max_settle_time = 1.25; }, "equilibrium.max_settle_time", "1.25",
                   ">= 1.3183098861837907 = the tap's pulse 1/(2 nu) = 0.31830988618379069 + equilibrium.window = 1, "
                   "so that a tap can settle");
    // A stiff contact (k_n = 1e30, t_c = 2.2e-15) allows dt = 1e-16, but a settle of
    // 100 would take 1e18 steps: the step counts must stay exact (2^53).
    point_rejected(
        [](PointDef& d) {
            d.pile.contact_law.normal_stiffness = 1e30;
            d.pile.time_step = 1e-16;
        },
        "equilibrium.max_settle_time", "100", "<= 0.90071992547409918 so that a settle takes at most 2^53 steps of system.time_step = "
        "9.9999999999999998e-17");
    PointDef ok;
    ok.frequency = 100.0;  // the scenario's largest: a pulse of 50 steps
    ok.equilibrium.max_settle_time = 1.5;
    EXPECT_NO_THROW(validate(ok));
}

// In a scenario these are reported at the key a user would change.
TEST(Validation, ScenarioReportsPhysicalBoundsAtTheKey) {
    auto scenario_error = [](const char* text) {
        try {
            parse_scenario(nlohmann::json::parse(text), "test.json");
        } catch (const ScenarioError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(scenario_error(R"({"system": {"time_step": 1e-25}})"),
              "test.json: /system/time_step: invalid time_step = 1e-25: expected >= 9.4722582509948284e-07 so that a "
              "grain-grain contact (duration 0.0094722582509948281) spans at most 10000 steps");
    EXPECT_EQ(scenario_error(R"({"protocol": {"frequency": 1e-300}})")
                  .rfind("test.json: /protocol/frequency: invalid protocol.frequency = 1e-300: "
                         "expected >= 0.0050505050505050509",
                         0),
              0u);
    EXPECT_EQ(scenario_error(R"({"equilibrium": {"max_settle_time": 1.25}})")
                  .rfind("test.json: /equilibrium/max_settle_time: invalid equilibrium.max_settle_time = 1.25", 0),
              0u);
    // The existing upper bound too (it was reported at "/").
    EXPECT_EQ(scenario_error(R"({"system": {"time_step": 0.002}})")
                  .rfind("test.json: /system/time_step: invalid time_step = 0.002: expected <= 0.00094722582", 0),
              0u);
}

// `arches run --jobs -1` was accepted (as "all cores"); 0 means all cores, 4096 is the
// most.
TEST(Validation, RunRefusesAJobCountOutsideItsRange) {
    using arches_test::run_cli;
    const arches_test::fs::path dir = arches_test::fresh_dir("jobs");
    const std::string sc = arches_test::write_file(dir / "tiny.json", arches_test::tiny_scenario("[3.0]", 0, 1)).string();
    for (const std::vector<std::string>& jobs : std::vector<std::vector<std::string>>{
             {"--jobs", "-1"}, {"--jobs=-8"}, {"-j", "-2"}, {"--jobs", "4097"}}) {
        std::vector<std::string> args = {"run", sc, "--out", (dir / "o").string(), "--quiet"};
        args.insert(args.end(), jobs.begin(), jobs.end());
        const arches_test::CliResult r = run_cli(args);
        const std::string n = jobs.size() == 1 ? "-8" : jobs[1];
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_EQ(r.err, "arches: error: invalid --jobs = " + n + ": expected an integer 0 <= jobs <= 4096 (0: all "
                         "cores)\n");
        EXPECT_FALSE(arches_test::fs::exists(dir / "o"));  // nothing was written
    }
    arches_test::fs::remove_all(dir);
}
