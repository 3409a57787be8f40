// Scenario parsing: defaults, errors with JSON pointers, --set, schema, shipped files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "arches/errors.h"
#include "arches/scenario.h"

using namespace arches;
using nlohmann::json;

namespace {

// The pointer of the error raised by parsing `raw`, or "" if it parses.
std::string error_pointer(const json& raw, std::string* message = nullptr) {
    try {
        parse_scenario(raw, "test.json");
    } catch (const ScenarioError& e) {
        if (message) *message = e.what();
        return e.pointer();
    }
    return "";
}

}  // namespace

TEST(Scenario, EmptyObjectGivesThePapersDefaults) {
    const Scenario sc = parse_scenario(json::object(), "empty.json");
    const PointDef d;
    EXPECT_EQ(sc.point.deposition.grain_count, 512);
    EXPECT_EQ(sc.point.pile.box_width, d.pile.box_width);
    EXPECT_EQ(sc.point.pile.contact_law.friction, 0.5);
    EXPECT_EQ(sc.point.taps_discard, 500);
    EXPECT_EQ(sc.point.taps_record, 500);
    EXPECT_DOUBLE_EQ(sc.point.frequency, M_PI / 2);
    ASSERT_EQ(sc.gammas.size(), 1u);
    // Every key of the table is present in the resolved scenario, but the size
    // distribution's and the trigonometry: a monodisperse scenario with libm's sin and
    // cos resolves without them (its hash is that of a scenario before the keys existed).
    for (const ScenarioKey& k : scenario_keys()) {
        const bool left_out =
            k.pointer.rfind("/system/size_distribution/", 0) == 0 || k.pointer == "/protocol/trigonometry";
        EXPECT_EQ(sc.resolved.contains(json::json_pointer(k.pointer)), !left_out) << k.pointer;
    }
    EXPECT_EQ(sc.point.trigonometry, BoxTrigonometry::libm);
    EXPECT_EQ(sc.point.deposition.sizes.kind, SizeDistributionKind::Monodisperse);
    // Point k deposits with seed + k.
    EXPECT_EQ(sc.point_def(0).deposition.seed, 1u);
}

TEST(Scenario, ErrorsNameTheFileAndTheJsonPointer) {
    std::string msg;
    EXPECT_EQ(error_pointer(json::parse(R"({"protocol": {"gamma": [2.0, 3.0, -1.0]}})"), &msg), "/protocol/gamma/2");
    EXPECT_NE(msg.find("test.json: /protocol/gamma/2: -1.0 is out of range"), std::string::npos) << msg;
    EXPECT_EQ(error_pointer(json::parse(R"({"protocol": {"gama": [2.0]}})"), &msg), "/protocol/gama");
    EXPECT_NE(msg.find("unknown key"), std::string::npos);
    EXPECT_EQ(error_pointer(json::parse(R"({"sytem": {}})")), "/sytem");
    EXPECT_EQ(error_pointer(json::parse(R"({"system": {"grains": "512"}})"), &msg), "/system/grains");
    EXPECT_NE(msg.find("expected an integer"), std::string::npos);
    EXPECT_EQ(error_pointer(json::parse(R"({"system": {"grains": 1.5}})")), "/system/grains");
    EXPECT_EQ(error_pointer(json::parse(R"({"contact_law": {"friction": -0.1}})")), "/contact_law/friction");
    EXPECT_EQ(error_pointer(json::parse(R"({"contact_law": {"tangential": "magic"}})")), "/contact_law/tangential");
    EXPECT_EQ(error_pointer(json::parse(R"({"equilibrium": {"require_no_sliding": 1}})")),
              "/equilibrium/require_no_sliding");
    EXPECT_EQ(error_pointer(json::parse(R"({"protocol": {"gamma": {"from": 2, "to": 1, "count": 3}}})")),
              "/protocol/gamma/to");
    EXPECT_EQ(error_pointer(json::parse(R"({"equilibrium": {"window": 0.001, "check_interval": 0.01}})")),
              "/equilibrium/window");
}

TEST(Scenario, ReplicasAreBoundedAndSeedEveryChainApart) {
    for (const char* bad : {"0", "-1", "10001", "2.5"}) {
        try {
            parse_scenario(json::parse(std::string(R"({"protocol": {"replicas": )") + bad + "}}"), "r.json");
            ADD_FAILURE() << bad;
        } catch (const ScenarioError& e) {
            EXPECT_EQ(e.pointer(), "/protocol/replicas") << bad;
        }
    }
    const Scenario sc = parse_scenario(json::parse(R"({"protocol": {"gamma": [2, 4], "replicas": 3},
                                                     "deposition": {"seed": 7}})"), "r.json");
    EXPECT_EQ(sc.chain_count(), 6u);
    EXPECT_EQ(sc.chain_def({1, 0}).deposition.seed, 8u);
    EXPECT_EQ(sc.chain_def({1, 2}).deposition.seed, 8u + (uint64_t{2} << 32));
    EXPECT_THROW(sc.chain_def({0, 3}), InvalidParameter);
    // Chains are numbered replica-major: c = r P + k.
    EXPECT_EQ(chain_index({1, 2}, 2), 5u);
    EXPECT_EQ(chain_at(5, 2), (ChainId{1, 2}));
}

TEST(Scenario, TopLevelMustBeAnObject) {
    EXPECT_THROW(parse_scenario(json::parse("[1, 2]"), "x.json"), ScenarioError);
}

TEST(Scenario, GammaRangesExpand) {
    Scenario a = parse_scenario(json::parse(R"({"protocol": {"gamma": {"from": 2, "to": 4, "count": 3}}})"), "a");
    EXPECT_EQ(a.gammas, (std::vector<double>{2.0, 3.0, 4.0}));
    Scenario b = parse_scenario(json::parse(R"({"protocol": {"gamma": {"from": 2, "to": 3, "step": 0.5}}})"), "b");
    EXPECT_EQ(b.gammas, (std::vector<double>{2.0, 2.5, 3.0}));
    // The resolved scenario holds the expanded list.
    EXPECT_EQ(b.resolved["protocol"]["gamma"].size(), 3u);
}

TEST(Scenario, SetOverridesAnyKeyAndIsValidatedLikeTheFile) {
    json raw = json::object();
    apply_override(raw, "protocol.taps_record=20");
    apply_override(raw, "/protocol/gamma=[1.5, 2.5]");
    apply_override(raw, "protocol.start=previous");
    apply_override(raw, "equilibrium.max_net_force=1e-4");
    const Scenario sc = parse_scenario(raw, "x");
    EXPECT_EQ(sc.point.taps_record, 20);
    EXPECT_EQ(sc.gammas, (std::vector<double>{1.5, 2.5}));
    EXPECT_EQ(sc.start, StartMode::Previous);
    EXPECT_EQ(sc.point.equilibrium.max_net_force, 1e-4);
    json bad = json::parse(R"({"protocol": {"gamma": [2, 3, 4]}})");
    apply_override(bad, "protocol.gamma.1=-3");
    EXPECT_EQ(error_pointer(bad), "/protocol/gamma/1");
    EXPECT_THROW(apply_override(bad, "no_equals_sign"), ScenarioError);
}

TEST(Scenario, MissingAndMalformedFilesAreErrorsNamingTheFile) {
    try {
        load_scenario("/nonexistent/s.json");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/s.json"), std::string::npos);
    }
    const std::string path = testing::TempDir() + "malformed.json";
    std::ofstream(path) << "{\"protocol\": {";
    try {
        load_scenario(path);
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
    }
}

// /system/size_distribution: a monodisperse one (the default, or written out) leaves
// the resolved scenario and its hash as they were; any other kind is resolved with
// every parameter and reaches the deposition.
TEST(Scenario, SizeDistributionIsResolvedOnlyWhenPolydisperse) {
    const Scenario plain = parse_scenario(json::object(), "a.json");
    const Scenario written =
        parse_scenario(json::parse(R"({"system": {"size_distribution": {"kind": "monodisperse", "ratio": 2}}})"), "b.json");
    EXPECT_EQ(plain.hash(), written.hash());
    EXPECT_FALSE(written.resolved["system"].contains("size_distribution"));
    const Scenario bi = parse_scenario(
        json::parse(R"({"system": {"size_distribution": {"kind": "bidisperse", "ratio": 1.4, "fraction": 0.5}}})"),
        "c.json");
    EXPECT_NE(bi.hash(), plain.hash());
    EXPECT_EQ(bi.resolved["/system/size_distribution/mass"_json_pointer], "area");
    const DepositionDef& dep = bi.point_def(0).deposition;
    EXPECT_EQ(dep.sizes.kind, SizeDistributionKind::Bidisperse);
    EXPECT_EQ(dep.sizes.ratio, 1.4);
    EXPECT_EQ(dep.sizes.fraction, 0.5);
    EXPECT_EQ(dep.mass_rule, MassRule::Area);
    const Scenario constant = parse_scenario(
        json::parse(R"({"system": {"size_distribution": {"kind": "uniform", "min": 0.9, "max": 1.1, "mass": "constant"}}})"),
        "d.json");
    EXPECT_EQ(constant.point.deposition.sizes.kind, SizeDistributionKind::Uniform);
    EXPECT_EQ(constant.point.deposition.mass_rule, MassRule::Constant);
}

// /protocol/trigonometry: "libm" (the default, or written out) leaves the resolved
// scenario and its hash as they were, so every run begun before the key resumes;
// "portable" is resolved and reaches the tap's pulse; anything else is refused with
// the key, the value and the choices.
TEST(Scenario, TrigonometryIsResolvedOnlyWhenPortable) {
    const Scenario plain = parse_scenario(json::object(), "a.json");
    const Scenario written = parse_scenario(json::parse(R"({"protocol": {"trigonometry": "libm"}})"), "b.json");
    EXPECT_EQ(plain.hash(), written.hash());
    EXPECT_FALSE(written.resolved["protocol"].contains("trigonometry"));
    const Scenario portable = parse_scenario(json::parse(R"({"protocol": {"trigonometry": "portable"}})"), "c.json");
    EXPECT_NE(portable.hash(), plain.hash());
    EXPECT_EQ(portable.resolved["/protocol/trigonometry"_json_pointer], "portable");
    EXPECT_EQ(portable.point_def(0).trigonometry, BoxTrigonometry::portable);
    // The resolved scenario parses to itself (a resumed run reads it back).
    EXPECT_EQ(parse_scenario(portable.resolved, "c.resolved.json").hash(), portable.hash());
    std::string msg;
    EXPECT_EQ(error_pointer(json::parse(R"({"protocol": {"trigonometry": "fast"}})"), &msg), "/protocol/trigonometry");
    EXPECT_NE(msg.find("test.json: /protocol/trigonometry: \"fast\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("\"libm\", \"portable\""), std::string::npos) << msg;
}

// Bad size distributions: one line naming the key, the value and the allowed range.
TEST(Scenario, BadSizeDistributionsNameTheKeyTheValueAndTheRange) {
    auto sized = [](const char* members) {
        return json::parse(std::string(R"({"system": {"size_distribution": {)") + members + "}}}");
    };
    std::string msg;
    EXPECT_EQ(error_pointer(sized(R"("kind": "bidisperse", "ratio": 1.0)"), &msg), "/system/size_distribution/ratio");
    EXPECT_NE(msg.find("1.0 is out of range: expected 1 < x <= 10"), std::string::npos) << msg;
    EXPECT_EQ(error_pointer(sized(R"("kind": "bidisperse", "fraction": 1.5)"), &msg),
              "/system/size_distribution/fraction");
    EXPECT_NE(msg.find("1.5 is out of range: expected 0 <= x <= 1"), std::string::npos) << msg;
    EXPECT_EQ(error_pointer(sized(R"("kind": "uniform", "min": 1.2, "max": 0.8)"), &msg), "/system/size_distribution/max");
    EXPECT_NE(msg.find("0.8 is below /system/size_distribution/min = 1.2"), std::string::npos) << msg;
    EXPECT_EQ(error_pointer(sized(R"("kind": "lognormal", "sigma": -0.1)"), &msg), "/system/size_distribution/sigma");
    EXPECT_NE(msg.find("-0.1 is out of range: expected 0 <= x <= 2"), std::string::npos) << msg;
    EXPECT_EQ(error_pointer(sized(R"("kind": "pentadisperse")"), &msg), "/system/size_distribution/kind");
    // Uniform in [0.05, 1.95]: the smallest grain is 0.05 d of mass 0.0025 m (by area),
    // m_eff = 0.00125 < gamma_n dt = 0.03: the dashpot would reverse the relative
    // velocity within a step.
    EXPECT_EQ(error_pointer(sized(R"("kind": "uniform", "min": 0.05, "max": 1.95)"), &msg),
              "/system/size_distribution/min");
    EXPECT_NE(msg.find("0.05 makes the smallest grain 0.05"), std::string::npos) << msg;
    EXPECT_NE(msg.find("invalid normal_damping = 300"), std::string::npos) << msg;
    EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 0) << msg;
    // The same with constant masses: every grain is of mass m, the time step holds.
    EXPECT_EQ(error_pointer(sized(R"("kind": "uniform", "min": 0.05, "max": 1.95, "mass": "constant")")), "");
}

TEST(Scenario, CheckedInSchemaMatchesTheKeyTable) {
    std::ifstream in(std::string(ARCHES_SOURCE_DIR) + "/scenarios/schema.json");
    ASSERT_TRUE(in) << "scenarios/schema.json missing (arches validate --schema > scenarios/schema.json)";
    EXPECT_EQ(json::parse(in), scenario_schema());
}

TEST(Scenario, ShippedScenariosValidate) {
    const std::string dir = std::string(ARCHES_SOURCE_DIR) + "/scenarios/";
    const Scenario quick = load_scenario(dir + "quick.json");
    EXPECT_EQ(quick.point.deposition.grain_count, 512);
    // The design of docs/reproduction.md: replicas (the error of a point is their
    // spread), at least 100 taps discarded (the pilot's chains crystallized
    // within 15-100 taps at N = 512), and the Gamma points the claims are read at.
    for (const char* name : {"paper_n512.json", "paper_n2048.json"}) {
        const Scenario p = load_scenario(dir + name);
        EXPECT_GE(p.replicas, 4) << name;
        EXPECT_GE(p.point.taps_discard, 100) << name;
        EXPECT_GE(p.point.taps_record, 50) << name;
        for (double g : {2.19, 4.93, 6.59, 15.39})
            EXPECT_NE(std::find(p.gammas.begin(), p.gammas.end(), g), p.gammas.end()) << name << " lacks " << g;
    }
    EXPECT_EQ(load_scenario(dir + "paper_n2048.json").point.pile.box_width, 24.78);
}

// ---- Parsing limits (docs/scenario.md, "Parsing limits") ----

namespace {

// The ScenarioError raised by parsing `text` as a file's content, or "" if it parses.
std::string text_error(const std::string& text, std::string* pointer = nullptr) {
    try {
        parse_scenario(parse_scenario_json(text, "test.json"), "test.json");
    } catch (const ScenarioError& e) {
        if (pointer) *pointer = e.pointer();
        return e.what();
    }
    return "";
}

std::string repeat(const std::string& s, size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (size_t k = 0; k < n; ++k) out += s;
    return out;
}

// A JSON value nested `depth` arrays deep, built without recursion.
json nested_arrays(size_t depth) {
    json root = json::array();
    json* at = &root;
    for (size_t k = 1; k < depth; ++k) {
        at->push_back(json::array());
        at = &at->back();
    }
    return root;
}

}  // namespace

// 100 000 nested arrays in /description crashed (SIGSEGV in the library's recursion).
// The reader stops at the 65th level: the root object is level 1, /description 2.
TEST(Scenario, NestingDeeperThan64LevelsIsRefusedWhereTheLimitIsPassed) {
    std::string ptr;
    const std::string deep = "{\"description\": " + repeat("[", 100000) + repeat("]", 100000) + "}";
    const std::string at_65 = "/description" + repeat("/0", 63);
    EXPECT_EQ(text_error(deep, &ptr), "test.json: " + at_65 +
                                          ": arrays and objects nested deeper than 64 levels: expected at most 64 (a "
                                          "scenario needs 3)");
    EXPECT_EQ(ptr, at_65);
    // Objects too, and unbalanced text (the limit comes before the syntax error).
    const std::string objects = repeat("{\"a\": ", 100000) + "1" + repeat("}", 100000);
    EXPECT_NE(text_error(objects, &ptr).find("nested deeper than 64 levels"), std::string::npos);
    EXPECT_EQ(ptr, repeat("/a", 64));
    EXPECT_NE(text_error(repeat("[", 100000), &ptr).find("nested deeper than 64 levels"), std::string::npos);
    // 64 levels parse (and /description is then an ordinary wrong type, shown briefly).
    const std::string at_limit = "{\"description\": " + repeat("[", 63) + repeat("]", 63) + "}";
    EXPECT_EQ(text_error(at_limit, &ptr), "test.json: /description: expected a string, got an array " +
                                              repeat("[", 57) + "...");
    // A file, through load_scenario.
    const std::string path = testing::TempDir() + "deep.json";
    std::ofstream(path, std::ios::binary) << deep;
    try {
        load_scenario(path);
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": " + at_65 + ": arrays and objects nested deeper", 0), 0u)
            << e.what();
    }
}

// --set builds the document too: a deep value, or a deep key, is refused the same way,
// counted from the key's depth; nothing is copied or dumped recursively.
TEST(Scenario, SetCannotNestDeeperThanTheLimit) {
    json raw = json::object();
    const std::string value = repeat("[", 60000) + repeat("]", 60000);
    try {
        apply_override(raw, "description=" + value);
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_EQ(e.pointer(), "/description" + repeat("/0", 63));
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("--set description=[[[[[[[[[[", 0), 0u) << what.substr(0, 200);
        EXPECT_NE(what.find("nested deeper than 64 levels"), std::string::npos);
        EXPECT_LT(what.size(), 400u);  // the 120 kB assignment is shortened in the message
    }
    try {
        apply_override(raw, "packing_fraction.slab_fraction" + repeat(".a", 63) + "=1");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find(": /: the key is 65 levels deep: expected at most 64"), std::string::npos)
            << e.what();
    }
    // A deep value built in-process (no reader) is still described briefly.
    json in_process = json::object();
    in_process["packing_fraction"]["slab_fraction"] = nested_arrays(200000);
    std::string msg;
    EXPECT_EQ(error_pointer(in_process, &msg), "/packing_fraction/slab_fraction");
    EXPECT_EQ(msg, "test.json: /packing_fraction/slab_fraction: expected a number, got an array " + repeat("[", 57) +
                       "...");
}

// 1e400 gave the library's "number overflow" without the file or the key.
TEST(Scenario, NumbersOutsideTheDoubleRangeNameTheFileAndThePointer) {
    EXPECT_EQ(text_error(R"({"protocol": {"gamma": [1e400]}})"),
              "test.json: /protocol/gamma/0: 1e400 is outside the range of a double");
    EXPECT_EQ(text_error(R"({"protocol": {"gamma": [2.0, -1e400]}})"),
              "test.json: /protocol/gamma/1: -1e400 is outside the range of a double");
    EXPECT_EQ(text_error(R"({"system": {"box_width": 1.8e308}})"),
              "test.json: /system/box_width: 1.8e308 is outside the range of a double");
    // Too small is as wrong: it would silently be read as 0.
    EXPECT_EQ(text_error(R"({"deposition": {"min_gap": 1e-400}})"),
              "test.json: /deposition/min_gap: 1e-400 is outside the range of a double (it is not 0 but would be read "
              "as 0)");
    // Zero written any way, the smallest subnormal, and a huge integer (read as a double) are numbers.
    EXPECT_EQ(text_error(R"({"deposition": {"min_gap": 0e-400, "max_speed": 0.000}})"), "");
    EXPECT_EQ(text_error(R"({"deposition": {"min_gap": 4.9e-324}})"), "");
    EXPECT_NE(text_error(R"({"system": {"grains": 123456789012345678901234567890}})").find("is out of range"),
              std::string::npos);
    json raw = json::object();
    try {
        apply_override(raw, "protocol.gamma.0=1e400");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_STREQ(e.what(), "--set protocol.gamma.0=1e400: /protocol/gamma/0: 1e400 is outside the range of a double");
    }
}

// A NUL byte ended the library's input, so what followed it was never read.
TEST(Scenario, BytesAfterTheDocumentAreRefusedWithTheirOffset) {
    const std::string doc = R"({"name": "x"})";  // 13 bytes
    EXPECT_EQ(text_error(doc + std::string("\0garbage", 8)),
              "test.json: /: malformed JSON: 8 byte(s) after the end of the document, from byte offset 13 (0x00): "
              "expected nothing but whitespace after the top-level value (bytes 0 to 12)");
    EXPECT_EQ(text_error(doc + "\n  x"),
              "test.json: /: malformed JSON: 1 byte(s) after the end of the document, from byte offset 16 (0x78 'x'): "
              "expected nothing but whitespace after the top-level value (bytes 0 to 12)");
    EXPECT_NE(text_error(doc + "{}").find("from byte offset 13 (0x7b '{')"), std::string::npos);
    EXPECT_NE(text_error(doc + std::string(1, '\0')).find("1 byte(s) after the end"), std::string::npos);
    // Whitespace and a byte order mark are fine; brackets inside strings do not end the document.
    EXPECT_EQ(text_error("\xEF\xBB\xBF" + doc + " \n\t\r\n"), "");
    EXPECT_EQ(text_error(R"({"description": "} ] \" {"})"), "");
    // A file, read whole.
    const std::string path = testing::TempDir() + "trailing.json";
    std::ofstream(path, std::ios::binary) << doc << std::string("\0\0\0{]", 5);
    try {
        load_scenario(path);
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path + ": /: malformed JSON: 5 byte(s) after the end of the document, from byte offset 13 (0x00): "
                         "expected nothing but whitespace after the top-level value (bytes 0 to 12)");
    }
}

// A list of 5 000 000 Gamma values was accepted while ranges stop at 1000 points.
TEST(Scenario, ListsStringsKeysAndFilesAreBounded) {
    auto gammas = [](size_t n) {
        json raw = json::object();
        raw["protocol"]["gamma"] = json::array();
        raw["protocol"]["gamma"].get_ref<json::array_t&>().assign(n, json(4.93));
        return raw;
    };
    std::string msg;
    EXPECT_EQ(error_pointer(gammas(1000)), "");
    EXPECT_EQ(error_pointer(gammas(1001), &msg), "/protocol/gamma");
    EXPECT_EQ(msg, "test.json: /protocol/gamma: a list of 1001 Gamma values: expected at most 1000 (as for a range)");
    EXPECT_EQ(error_pointer(gammas(5000000), &msg), "/protocol/gamma");
    EXPECT_NE(msg.find("a list of 5000000 Gamma values: expected at most 1000"), std::string::npos);
    // Strings: 64 KiB.
    json text = json::object();
    text["description"] = std::string(65536, 'x');
    EXPECT_EQ(error_pointer(text), "");
    text["description"] = std::string(100000000, 'x');  // 100 MB
    EXPECT_EQ(error_pointer(text, &msg), "/description");
    EXPECT_EQ(msg, "test.json: /description: \"" + std::string(56, 'x') +
                       "... is 100000000 bytes long: expected at most 65536 bytes");
    // Keys: 256 bytes; a duplicate key is refused, not silently dropped.
    EXPECT_NE(text_error("{\"" + std::string(256, 'k') + "\": 1}").find("unknown key"), std::string::npos);
    EXPECT_EQ(text_error("{\"system\": {\"" + std::string(300, 'k') + "\": 1}}"),
              "test.json: /system: a key of 300 bytes (\"kkkkkkkkkkkkkkkkkkkk...kkkkkkkkkkkkkkkkk\"): expected at "
              "most 256 bytes");
    EXPECT_EQ(text_error(R"({"protocol": {"taps_record": 5, "taps_discard": 1, "taps_record": 7}})"),
              "test.json: /protocol/taps_record: duplicate key: the object already has \"taps_record\" (only one of "
              "the two values could be used)");
    // --set cannot pad a list with nulls up to a far index (4e9 entries: bad_alloc).
    json raw = json::parse(R"({"protocol": {"gamma": [2, 3]}})");
    try {
        apply_override(raw, "protocol.gamma.4000000000=1");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_STREQ(e.what(), "--set protocol.gamma.4000000000=1: /protocol/gamma/4000000000: index 4000000000 is past "
                               "the end of /protocol/gamma, a list of 2 values: expected an index 0 to 2 (2 appends a value)");
    }
    apply_override(raw, "protocol.gamma.2=4");  // appending is fine
    EXPECT_EQ(raw["protocol"]["gamma"], json::parse("[2, 3, 4]"));
    // Files: 1 MiB, and a directory is not one.
    const std::string path = testing::TempDir() + "big.json";
    std::ofstream(path, std::ios::binary) << "{\"description\": \"" << std::string(1048576, ' ') << "\"}";
    try {
        load_scenario(path);
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": /: the file is 1048595 bytes long: expected a scenario file of at "
                                                "most 1048576 bytes (1 MiB)");
    }
    try {
        load_scenario(testing::TempDir());
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot read the scenario file: it is a directory"), std::string::npos);
    }
}

// A --set bare word is not checked by the parser; invalid UTF-8 made dumping the
// resolved scenario throw the library's type_error 316.
TEST(Scenario, TextMustBeUtf8) {
    json raw = json::object();
    apply_override(raw, "name=caf\xc3");
    std::string msg;
    EXPECT_EQ(error_pointer(raw, &msg), "/name");
    EXPECT_EQ(msg, "test.json: /name: \"caf\xef\xbf\xbd\" is not UTF-8 text: incomplete UTF-8 string; last byte: 0xC3");
    apply_override(raw, "name=caf\xc3\xa9");
    EXPECT_EQ(error_pointer(raw), "");
}

// A key holding a newline (JSON "\n") stays on one line in the message.
TEST(Scenario, MessagesAreOneLine) {
    std::string ptr;
    const std::string msg = text_error(R"({"system": {"a\nb\u001b": 1}})", &ptr);
    EXPECT_EQ(msg, "test.json: /system/a\\nb\\u001b: unknown key: expected one of box_width, grains, max_overlap, "
                   "size_distribution, time_step");
    EXPECT_EQ(ptr, "/system/a\nb\x1b");  // the pointer itself is exact
}

// The equilibrium keys of a scenario reach the detector (arches/equilibrium.h).
TEST(Equilibrium, ScenarioKeysReachTheDetector) {
    json raw = json::object();
    apply_override(raw, "equilibrium.min_bearing_force=0.02");
    apply_override(raw, "equilibrium.max_kinetic_energy=1e-7");
    const Scenario sc = parse_scenario(raw, "x");
    EXPECT_EQ(sc.point.equilibrium.min_bearing_force, 0.02);
    EXPECT_EQ(sc.point.equilibrium.max_kinetic_energy, 1e-7);
    for (const char* bad : {"equilibrium.min_bearing_force=-0.1", "equilibrium.max_kinetic_energy=-1"}) {
        json b = json::object();
        apply_override(b, bad);
        EXPECT_THROW(parse_scenario(b, "x"), ScenarioError) << bad;
    }
}
