// Fuzzing the scenario reader: deterministic structural mutations of the shipped
// scenarios (deep nesting, huge and tiny numbers, wrong types, unknown and
// duplicated keys, truncation, random bytes, empty documents) must each end with
// "valid" or one ScenarioError line naming the input, never a crash, a hang, or an
// exception of another kind.
//
// Cases (fixed seeds and the scenarios in name order, so every run tries the same):
//   FuzzScenario.InProcessMutationsEndInAScenarioError: 10000 texts through
//     parse_scenario_json + parse_scenario, 1 in 4 with a mutated --set as well;
//   FuzzScenario.CliMutationsExitCleanly: 400 `arches validate` runs (exit 0 or 1,
//     one line on stderr), each under a wall-clock and a memory limit;
//   FuzzScenario.ReportedFaultsExitCleanly: the 12 fault trials that crashed, leaked
//     a library error or were accepted on main, through the CLI.
// Measured once (Release, the 2-core machine at a load average of 2.4): 7.0 s,
// 4.3 s and 0.5 s, 12 s in all; not asserted.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "arches/rng.h"
#include "arches/scenario.h"
#include "cli_runner.h"

using arches::Rng;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The shipped scenarios (name, text), in name order; schema.json is not one.
const std::vector<std::pair<std::string, std::string>>& shipped() {
    static const std::vector<std::pair<std::string, std::string>> files = [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& e : fs::directory_iterator(fs::path(ARCHES_SOURCE_DIR) / "scenarios"))
            if (e.path().extension() == ".json" && e.path().filename() != "schema.json")
                out.emplace_back(e.path().filename().string(), arches_test::read_bytes(e.path()));
        std::sort(out.begin(), out.end());
        return out;
    }();
    return files;
}

template <typename T>
const T& pick(Rng& rng, const std::vector<T>& v) {
    return v[rng.below(v.size())];
}

std::string repeat(const std::string& s, size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (size_t k = 0; k < n; ++k) out += s;
    return out;
}

// A JSON text (or not quite) that stresses the reader or the checks; some are valid.
std::string nasty_value(Rng& rng) {
    static const std::vector<size_t> depths = {2, 3, 63, 64, 65, 1000, 100000};
    static const std::vector<std::string> numbers = {
        "1e400", "-1e400", "1e-400", "-1e-400", "1.8e308", "1.7976931348623157e308", "4.9e-324", "2e-324",
        "0", "-0", "0.0", "0e-999", "1e-320", "123456789012345678901234567890", "-9223372036854775809",
        "18446744073709551615", "18446744073709551616", "9007199254740993", "1.5", "-1", "1e5", "1E+2", "4.93",
        "-", "01", ".5", "NaN", "Infinity", "1e", "0x10", "1e999999999999"};
    static const std::vector<std::string> others = {
        "\"text\"", "\"\"", "true", "false", "null", "[]", "{}", "[1, 2, 3]", "[2.19, \"x\"]",
        "{\"from\": 2, \"to\": 3, \"count\": 2}", "{\"from\": 2, \"to\": 16, \"step\": 1e-300}",
        "{\"from\": 2, \"to\": 3, \"count\": 1e400}", "{\"from\": 3, \"to\": 2, \"count\": 2}",
        "\"a\\nb\"", "\"\\u0000\"", "\"\\ud800\"", "\"\\u00e9\"", "\"\xc3\xa9\"", "\"\xff\"", "\xff", "caf\xc3", "\"previous\"",
        "\"lammps\""};
    switch (rng.below(6)) {
        case 0: {
            const size_t d = pick(rng, depths);
            return repeat("[", d) + repeat("]", d);
        }
        case 1: {
            const size_t d = pick(rng, depths);
            return repeat("{\"a\": ", d) + "1" + repeat("}", d);
        }
        case 2: return pick(rng, numbers);
        case 3: return pick(rng, others);
        case 4: return "\"" + std::string(pick(rng, std::vector<size_t>{65536, 65537, 300000}), 'x') + "\"";
        default: {
            const size_t n = pick(rng, std::vector<size_t>{1000, 1001, 100000});
            return "[" + repeat("4.93, ", n - 1) + "4.93]";
        }
    }
}

// Every value's pointer in `doc` (objects and arrays included, the root excluded).
std::vector<std::string> pointers(const json& doc) {
    std::vector<std::string> out;
    std::vector<std::pair<const json*, std::string>> todo = {{&doc, ""}};
    while (!todo.empty()) {
        const auto [node, at] = todo.back();
        todo.pop_back();
        if (!at.empty()) out.push_back(at);
        if (node->is_object())
            for (auto it = node->begin(); it != node->end(); ++it) todo.push_back({&*it, at + "/" + it.key()});
        if (node->is_array())
            for (size_t k = 0; k < node->size(); ++k) todo.push_back({&(*node)[k], at + "/" + std::to_string(k)});
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> object_pointers(const json& doc) {
    std::vector<std::string> out = {""};
    for (const std::string& p : pointers(doc))
        if (doc[json::json_pointer(p)].is_object()) out.push_back(p);
    return out;
}

// Replaces the dumped placeholder string by `text`.
std::string fill(const std::string& dumped, const std::string& placeholder, const std::string& text) {
    const std::string quoted = json(placeholder).dump();
    const size_t at = dumped.find(quoted);
    return at == std::string::npos ? dumped : dumped.substr(0, at) + text + dumped.substr(at + quoted.size());
}

// One mutation of the shipped scenario `original`.
std::string mutate(const std::string& original, Rng& rng) {
    const json doc = json::parse(original);
    const std::string hole = "\x01hole\x01";
    const int indent = pick(rng, std::vector<int>{-1, 2});
    switch (rng.below(11)) {
        case 0: case 1: case 2: {  // a value replaced
            json d = doc;
            d[json::json_pointer(pick(rng, pointers(doc)))] = hole;
            return fill(d.dump(indent), hole, nasty_value(rng));
        }
        case 3: {  // an unknown key, or a known key in the wrong place
            static const std::vector<std::string> names = {
                "zzz", "grains", "gamma", "system", "", "a/b", "~", "a~1b", "key\nwith a newline", "\x7f",
                std::string(256, 'k'), std::string(257, 'k'), std::string(100000, 'k'), "time_step"};
            json d = doc;
            d[json::json_pointer(pick(rng, object_pointers(doc)))][pick(rng, names)] = hole;
            return fill(d.dump(indent), hole, rng.below(2) ? "1" : nasty_value(rng));
        }
        case 4: {  // a duplicated key: a first copy, sorted before the real one, renamed
            json d = doc;
            std::vector<std::string> members;
            for (const std::string& p : pointers(doc))
                if (p.rfind('/') != std::string::npos && doc[json::json_pointer(p.substr(0, p.rfind('/')))].is_object())
                    members.push_back(p);
            const std::string p = pick(rng, members);
            const std::string parent = p.substr(0, p.rfind('/')), key = p.substr(p.rfind('/') + 1);
            d[json::json_pointer(parent)]["\x01"] = rng.below(2) ? doc[json::json_pointer(p)] : json(7);
            return fill(d.dump(indent), "\x01", json(key).dump());
        }
        case 5: return original.substr(0, rng.below(original.size() + 1));  // truncated
        case 6: {  // random bytes inserted, structural ones and NUL favoured
            static const std::string structural = std::string("{}[]\":,\\ \n-.0e") + std::string(1, '\0');
            std::string t = original;
            const size_t n = 1 + rng.below(8);
            for (size_t k = 0; k < n; ++k) {
                const char c = rng.below(2) ? structural[rng.below(structural.size())]
                                            : static_cast<char>(rng.below(256));
                t.insert(t.begin() + static_cast<std::ptrdiff_t>(rng.below(t.size() + 1)), c);
            }
            return t;
        }
        case 7: {  // bytes overwritten or a span deleted
            std::string t = original;
            if (rng.below(2)) {
                t[rng.below(t.size())] = static_cast<char>(rng.below(256));
            } else {
                const size_t at = rng.below(t.size());
                t.erase(at, rng.below(t.size() - at) + 1);
            }
            return t;
        }
        case 8: {  // empty and odd documents
            static const std::vector<std::string> docs = {
                "", " ", "\n", "{}", "[]", "null", "0", "\"\"", "\xEF\xBB\xBF{}", "\xEF\xBB", "{", "}", "[",
                std::string(1, '\0'), "{\"\": {}}", repeat("[", 100000), repeat("{\"a\":", 100000)};
            return pick(rng, docs);
        }
        case 9: {  // bytes after the document
            static const std::vector<std::string> tails = {
                std::string("\0garbage", 8), " x", "{}", std::string(1, '\0'), "\n\n", "]", "\xEF\xBB\xBF", ","};
            return original + pick(rng, tails);
        }
        default: {  // the whole document nested inside arrays or under a key
            const size_t d = pick(rng, std::vector<size_t>{1, 62, 63, 64, 100000});
            return rng.below(2) ? repeat("[", d) + original + repeat("]", d)
                                : "{\"description\": " + repeat("[", d) + original + repeat("]", d) + "}";
        }
    }
}

// A --set assignment: a key of the table (or a mutated one) and a nasty value.
std::string mutated_set(Rng& rng) {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const arches::ScenarioKey& s : arches::scenario_keys()) {
            std::string dotted = s.pointer.substr(1);
            std::replace(dotted.begin(), dotted.end(), '/', '.');
            k.push_back(dotted);
        }
        for (const char* extra : {"protocol.gamma.0", "protocol.gamma.6", "protocol.gamma.7", "protocol.gamma.4000000000",
                                  "protocol.gamma.-", "protocol.gamma.01", "/protocol/gamma/0", "new.5", "system.grains.x",
                                  "/a~2b", ".", "..", "description.a.b"})
            k.push_back(extra);
        k.push_back("packing_fraction.slab_fraction" + repeat(".a", 70));
        return k;
    }();
    return pick(rng, keys) + "=" + nasty_value(rng);
}

bool one_line(const std::string& s) { return std::count(s.begin(), s.end(), '\n') == 0; }

// `arches validate file`, as run_cli does, but under a wall-clock limit (alarm(),
// which survives exec: a hang ends in SIGALRM) and a 1 GiB address-space limit (a
// runaway allocation ends in bad_alloc, not in the shared machine's swap).
arches_test::CliResult validate_limited(const fs::path& scenario, const std::vector<std::string>& sets,
                                        const fs::path& tmp) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::alarm(20);
        const rlimit as{rlim_t{1} << 30, rlim_t{1} << 30};
        ::setrlimit(RLIMIT_AS, &as);
        std::vector<std::string> args = {ARCHES_CLI, "validate", scenario.string()};
        for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
        const int o = ::open((tmp / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open((tmp / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(o, 1);
        ::dup2(e, 2);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    arches_test::CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = arches_test::read_bytes(tmp / "out");
    r.err = arches_test::read_bytes(tmp / "err");
    return r;
}

// Exit 0 with "FILE: valid, ..." and the resolved JSON, or exit 1 with one
// "arches: error: " line naming the file or the --set.
void expect_clean_exit(const arches_test::CliResult& r, const std::string& file, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << "exit " << r.exit_code << ": " << r.err.substr(0, 300);
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_TRUE(one_line(r.err.substr(0, r.err.size() - 1))) << r.err.substr(0, 300);
    if (r.exit_code == 0) {
        EXPECT_EQ(r.err.rfind(file + ": valid, ", 0), 0u) << r.err.substr(0, 300);
        EXPECT_TRUE(json::accept(r.out));
    } else {
        EXPECT_EQ(r.err.rfind("arches: error: ", 0), 0u) << r.err.substr(0, 300);
        EXPECT_TRUE(r.err.find(file) != std::string::npos || r.err.find("--set ") != std::string::npos)
            << r.err.substr(0, 300);
    }
}

}  // namespace

TEST(FuzzScenario, ShippedScenariosAreFound) {
    ASSERT_GE(shipped().size(), 3u);
    for (const auto& [name, text] : shipped()) EXPECT_NO_THROW(arches::parse_scenario_json(text, name)) << name;
}

TEST(FuzzScenario, InProcessMutationsEndInAScenarioError) {
    constexpr int kCases = 10000;
    Rng rng(20261217);
    int valid = 0, refused = 0;
    for (int c = 0; c < kCases; ++c) {
        const auto& [name, original] = shipped()[rng.below(shipped().size())];
        const std::string text = mutate(original, rng);
        std::vector<std::string> sets;
        if (rng.below(4) == 0) sets.push_back(mutated_set(rng));
        try {
            json raw = arches::parse_scenario_json(text, "fuzz.json");
            for (const std::string& s : sets) arches::apply_override(raw, s);
            arches::parse_scenario(raw, "fuzz.json");
            ++valid;
        } catch (const arches::ScenarioError& e) {
            ++refused;
            const std::string what = e.what();
            EXPECT_TRUE(one_line(what)) << "case " << c << ": " << what.substr(0, 300);
            EXPECT_TRUE(what.rfind("fuzz.json", 0) == 0 || what.rfind("--set ", 0) == 0)
                << "case " << c << ": " << what.substr(0, 300);
        } catch (const std::exception& e) {
            ADD_FAILURE() << "case " << c << " (" << name << "): not a ScenarioError: " << e.what();
        }
    }
    // Both outcomes occur: the mutations are neither all harmless nor all fatal.
    EXPECT_GT(valid, kCases / 50);
    EXPECT_GT(refused, kCases / 2);
}

TEST(FuzzScenario, CliMutationsExitCleanly) {
    constexpr int kCases = 400;
    Rng rng(17122026);
    const fs::path dir = arches_test::fresh_dir("fuzz_cli");
    const fs::path file = dir / "fuzz.json";
    for (int c = 0; c < kCases; ++c) {
        const auto& shipped_file = shipped()[rng.below(shipped().size())];
        const std::string text = mutate(shipped_file.second, rng);
        std::vector<std::string> sets;
        if (rng.below(4) == 0) sets.push_back(mutated_set(rng));
        // One argument may hold at most 128 KiB (MAX_ARG_STRLEN); longer ones stay in-process.
        if (!sets.empty() && sets[0].size() > 100000) sets.clear();
        arches_test::write_file(file, text);
        expect_clean_exit(validate_limited(file, sets, dir), file.string(),
                          "case " + std::to_string(c) + " of " + shipped_file.first);
        if (HasFatalFailure()) break;
    }
    fs::remove_all(dir);
}

// The fault trials that crashed, leaked a library error or were accepted on main.
TEST(FuzzScenario, ReportedFaultsExitCleanly) {
    const fs::path dir = arches_test::fresh_dir("fuzz_faults");
    const std::string quick = std::string(ARCHES_SOURCE_DIR) + "/scenarios/quick.json";
    struct Trial {
        std::string text;
        std::vector<std::string> sets;
        std::string message;  // in stderr after "arches: error: FILE"
    };
    const std::string five_million = "{\"protocol\": {\"gamma\": [" + repeat("4.93, ", 4999999) + "4.93]}}";
    const std::vector<Trial> trials = {
        {"{\"description\": " + repeat("[", 100000) + repeat("]", 100000) + "}", {},
         ": /description" + repeat("/0", 63) + ": arrays and objects nested deeper than 64 levels: expected at most 64"},
        {R"({"protocol": {"gamma": [1e400]}})", {}, ": /protocol/gamma/0: 1e400 is outside the range of a double"},
        {R"({"protocol": {"gamma": [-1e400]}})", {}, ": /protocol/gamma/0: -1e400 is outside the range of a double"},
        {std::string("{\"name\": \"x\"}\0garbage", 21), {},
         ": /: malformed JSON: 8 byte(s) after the end of the document, from byte offset 13 (0x00)"},
        {"{\"protocol\": {\"gamma\": [" + repeat("4.93, ", 1000) + "4.93]}}", {},
         ": /protocol/gamma: a list of 1001 Gamma values: expected at most 1000 (as for a range)"},
        {five_million, {},
         ": /: the file is " + std::to_string(five_million.size()) +
             " bytes long: expected a scenario file of at most 1048576 bytes (1 MiB)"},
        {"{}", {"system.time_step=1e-25"}, " (with --set): /system/time_step: invalid time_step = 1e-25: expected >= "},
        {"{}", {"system.time_step=1e-18"}, " (with --set): /system/time_step: invalid time_step = "},
        {"{}", {"protocol.frequency=1e-300"}, " (with --set): /protocol/frequency: invalid protocol.frequency = "},
        {"{}", {"name=\xff"}, " (with --set): /name: \"\xef\xbf\xbd\" is not UTF-8 text: invalid UTF-8 byte at index 0: 0xFF"},
    };
    const fs::path file = dir / "trial.json";
    for (const Trial& t : trials) {
        arches_test::write_file(file, t.text);
        const arches_test::CliResult r = validate_limited(file, t.sets, dir);
        expect_clean_exit(r, file.string(), t.message);
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_EQ(r.err.rfind("arches: error: " + file.string() + t.message, 0), 0u) << r.err.substr(0, 300);
    }
    // --set of a deep value, and of an index far past the end of the list.
    arches_test::CliResult r =
        validate_limited(quick, {"description=" + repeat("[", 60000) + repeat("]", 60000)}, dir);
    expect_clean_exit(r, quick, "deep --set");
    EXPECT_NE(r.err.find(": /description" + repeat("/0", 63) + ": arrays and objects nested deeper than 64 levels"),
              std::string::npos) << r.err.substr(0, 300);
    r = validate_limited(quick, {"protocol.gamma.4000000000=1"}, dir);
    expect_clean_exit(r, quick, "far index");
    EXPECT_NE(r.err.find("index 4000000000 is past the end of /protocol/gamma, a list of "), std::string::npos)
        << r.err;
    fs::remove_all(dir);
}
