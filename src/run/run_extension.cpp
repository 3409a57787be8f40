#include "arches/run_extension.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "arches/checkpoint.h"
#include "arches/sweep.h"

namespace arches {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_extensions(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return json{{"extensions", json::array()}};
    const json j = json::parse(in, nullptr, false);
    if (!j.is_object() || !j.contains("extensions") || !j["extensions"].is_array())
        throw RunError(file.string() + ": not an extensions file (expected {\"extensions\": [...]}); "
                       "it records the run's earlier scenarios, so it cannot be ignored");
    return j;
}

std::string first_difference(const json& a, const json& b, const std::string& at) {
    if (a.is_object() && b.is_object()) {
        for (auto it = a.begin(); it != a.end(); ++it) {
            if (!b.contains(it.key())) return at + "/" + it.key();
            const std::string d = first_difference(it.value(), b[it.key()], at + "/" + it.key());
            if (!d.empty()) return d;
        }
        for (auto it = b.begin(); it != b.end(); ++it)
            if (!a.contains(it.key())) return at + "/" + it.key();
        return "";
    }
    return a == b ? "" : (at.empty() ? "/" : at);
}

}  // namespace

ExtensionPlan plan_extension(const std::string& dir, const json& was, const Scenario& now, bool allowed) {
    ExtensionPlan plan;
    if (was == now.resolved) return plan;
    const std::string where = dir + ": the scenario differs from the one this run was started with (scenario.resolved.json)";
    const std::string key = "/protocol/taps_record";
    const json::json_pointer ptr(key);
    json same = was;
    const bool has = was.contains(ptr) && was[ptr].is_number_integer() && now.resolved.contains(ptr);
    if (has) same[ptr] = now.resolved[ptr];
    if (!has || same != now.resolved) {
        const std::string at = first_difference(has ? same : was, now.resolved, "");
        throw RunError(where + " at " + (at.empty() ? std::string("/") : at) +
                       "; resume needs the same scenario and --set values (--extend accepts a larger " + key +
                       " and nothing else)");
    }
    plan.taps_record_before = was[ptr].get<int32_t>();
    plan.taps_record_after = now.resolved[ptr].get<int32_t>();
    const std::string values = std::to_string(plan.taps_record_before) + " -> " + std::to_string(plan.taps_record_after);
    if (plan.taps_record_after < plan.taps_record_before)
        throw RunError(where + " at " + key + " (" + values + "); a run can be extended, not shortened: recorded "
                       "taps are results, and fewer would leave taps.csv and configurations.bin longer than the scenario");
    if (!allowed)
        throw RunError(where + " at " + key + " (" + values + "); add --extend to continue every chain to " +
                       std::to_string(plan.taps_record_after) + " recorded taps");
    if (now.start == StartMode::Previous)
        throw RunError(where + " at " + key + " (" + values + "); --extend needs /protocol/start \"fresh\": with "
                       "\"previous\" each chain starts from the end of the point before, which more taps would move");
    plan.extends = true;
    plan.hash_before = now.hash_of(was);
    return plan;
}

void record_extension(const std::string& dir, const json& was, const ExtensionPlan& plan) {
    const fs::path file = fs::path(dir) / kExtensionsName;
    json all = read_extensions(file);
    // A second --extend after one killed between this file and the new scenario
    // finds its own entry last: it is not recorded twice.
    const json& list = all["extensions"];
    if (list.empty() || list.back().value("scenario_hash_before", "") != plan.hash_before)
        all["extensions"].push_back({{"taps_record_before", plan.taps_record_before},
                                     {"taps_record_after", plan.taps_record_after},
                                     {"scenario_hash_before", plan.hash_before},
                                     {"scenario_before", was}});
    write_file_atomically(file.string(), all.dump(2) + "\n");
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && (name == "chain.json" || name == "point.json")) fs::remove(e.path(), ec);
    }
}

std::set<std::string> earlier_scenario_hashes(const std::string& dir) {
    std::set<std::string> out;
    const json all = read_extensions(fs::path(dir) / kExtensionsName);  // named: a range-for over a
    for (const json& e : all["extensions"])                               // temporary's member dangles
        if (e.contains("scenario_hash_before") && e["scenario_hash_before"].is_string())
            out.insert(e["scenario_hash_before"].get<std::string>());
    return out;
}

}  // namespace arches
