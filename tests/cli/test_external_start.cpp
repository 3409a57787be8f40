// A run that starts from an external static configuration (/deposition/start =
// "file"): a LAMMPS data file or a frame of a run's configurations.bin, placed in
// the box instead of a dilute deposition; and every bad start file refused in one
// line that names the file and the key, with nothing written to --out.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arches/configuration_frames.h"
#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// The per-tap rows of a taps.csv (header dropped), split at commas.
std::vector<std::vector<std::string>> rows(const std::string& csv) {
    std::vector<std::vector<std::string>> out;
    std::stringstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        std::string x;
        while (std::getline(ls, x, ',')) f.push_back(x);
        out.push_back(f);
    }
    return out;
}

}  // namespace

TEST(ExternalStart, ARunStartsFromAnExportedConfiguration) {
    const fs::path dir = fresh_dir("extstart");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0]", 0, 2));
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", (dir / "a").string(), "--quiet"}).exit_code, 0);
    const fs::path bin = dir / "a" / "point_000" / "replica_000" / "configurations.bin";
    ASSERT_EQ(run_cli({"export", bin.string(), "--lammps-data", (dir / "start.data").string(), "--quiet"}).exit_code, 0);
    const auto source = rows(read_bytes(dir / "a" / "point_000" / "replica_000" / "taps.csv"));

    // From the data file (a path relative to the scenario's directory).
    const fs::path from_file = write_file(
        dir / "from_file.json",
        tiny_scenario("[3.0]", 0, 1, "", 1).insert(1, R"("deposition": {"start": "file", "file": "start.data"}, )"));
    const CliResult r = run_cli({"run", from_file.string(), "--out", (dir / "b").string(), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto taps = rows(read_bytes(dir / "b" / "point_000" / "replica_000" / "taps.csv"));
    ASSERT_EQ(taps.size(), 2u);  // tap 0 (the placed start's settle) and one tap
    // Tap 0 only re-forms the contacts of a static pile (their springs start at
    // zero): it settles in about the criterion's window, far below a dilute
    // deposition's ~20 time units, and phi moves by no more than the overlaps
    // let the grains rearrange (1e-3 is ten times the largest overlap, 1e-4 d).
    EXPECT_LT(std::stod(taps[0][5]), 5.0);
    EXPECT_NEAR(std::stod(taps[0][6]), std::stod(source.back()[6]), 1e-3);
    const json resolved = json::parse(read_bytes(dir / "b" / "scenario.resolved.json"));
    EXPECT_EQ(resolved["deposition"]["file"], (dir / "start.data").lexically_normal().string());

    // From a configurations.bin frame, chosen by its tap.
    const CliResult f = run_cli({"run", sc.string(), "--out", (dir / "c").string(), "--quiet", "--set",
                                 "deposition.start=file", "--set", "deposition.file=" + bin.string(), "--set",
                                 "deposition.tap=1", "--set", "protocol.taps_record=1"});
    ASSERT_EQ(f.exit_code, 0) << f.err;
    const auto from_frame = rows(read_bytes(dir / "c" / "point_000" / "replica_000" / "taps.csv"));
    EXPECT_NEAR(std::stod(from_frame[0][6]), std::stod(source[1][6]), 1e-3);  // tap 1 of the source run
    fs::remove_all(dir);
}

TEST(ExternalStart, BadStartFilesAreOneLineErrorsAndWriteNothing) {
    const fs::path dir = fresh_dir("extstart_bad");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0]", 0, 1));
    ASSERT_EQ(run_cli({"run", sc.string(), "--out", (dir / "a").string(), "--quiet"}).exit_code, 0);
    const fs::path bin = dir / "a" / "point_000" / "replica_000" / "configurations.bin";
    const fs::path good = dir / "good.data";
    ASSERT_EQ(run_cli({"export", bin.string(), "--lammps-data", good.string(), "--quiet"}).exit_code, 0);
    const std::string text = read_bytes(good);
    // The Atoms section's lines "id type diameter density x y z".
    const size_t atoms = text.find("Atoms");
    const size_t first = text.find('\n', text.find('\n', atoms) + 1) + 1;  // after the blank line
    const size_t second = text.find('\n', first) + 1;
    const std::string line1 = text.substr(first, second - first);

    struct Case {
        std::string name, file_text, expect;
        std::vector<std::string> extra;
    };
    std::string overlapping = text;
    {
        // Atom 2 moved onto atom 1: an overlap of a whole diameter.
        std::stringstream a(line1);
        std::string id, type, diam, dens, x, y, z;
        a >> id >> type >> diam >> dens >> x >> y >> z;
        const size_t third = overlapping.find('\n', second) + 1;
        std::stringstream b(overlapping.substr(second, third - second));
        std::string id2;
        b >> id2;
        overlapping.replace(second, third - second, id2 + " " + type + " " + diam + " " + dens + " " + x + " " + y + " 0\n");
    }
    std::string outside = text;
    {
        std::stringstream a(line1);
        std::string id, type, diam, dens, x, y, z;
        a >> id >> type >> diam >> dens >> x >> y >> z;
        outside.replace(first, second - first, id + " " + type + " " + diam + " " + dens + " 0.2 " + y + " 0\n");
    }
    const std::vector<Case> cases = {
        {"missing", "", "missing.data", {}},
        {"truncated", text.substr(0, second + 10), "truncated.data", {}},
        {"count", text, "41", {"--set", "system.grains=41"}},
        {"overlap", overlapping, "overlap", {}},
        {"outside", outside, "from the left wall", {}},
        {"replicas", text, "/protocol/replicas", {"--set", "protocol.replicas=2"}},
        {"sizes", text, "/system/size_distribution", {"--set", "system.size_distribution.kind=bidisperse"}},
    };
    for (const Case& c : cases) {
        const fs::path file = dir / (c.name + ".data");
        if (c.name != "missing") write_file(file, c.file_text);
        std::vector<std::string> args = {"run", sc.string(), "--out", (dir / ("o_" + c.name)).string(), "--set",
                                         "deposition.start=file", "--set", "deposition.file=" + file.string()};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        const CliResult r = run_cli(args);
        EXPECT_EQ(r.exit_code, 1) << c.name << ": " << r.err;
        EXPECT_EQ(count_lines(r.err), 1) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
        if (c.name != "replicas" && c.name != "sizes") {
            EXPECT_NE(r.err.find("/deposition/file"), std::string::npos) << c.name << ": " << r.err;
            EXPECT_NE(r.err.find(file.filename().string()), std::string::npos) << c.name << ": " << r.err;
        }
        EXPECT_FALSE(fs::exists(dir / ("o_" + c.name))) << c.name;
    }
    fs::remove_all(dir);
}

// A bidisperse run's frames (configurations.bin format 2) and their LAMMPS data
// export start a run with every grain's own diameter and mass: its recorded
// frames carry the same sizes, and tap 0 only re-forms the contacts of the
// static start (phi within 1e-3, ten times the largest overlap).
TEST(ExternalStart, ABidisperseRunStartsFromItsOwnFrames) {
    const fs::path dir = fresh_dir("extstart_bidisperse");
    const std::string mix = R"("size_distribution": {"kind": "bidisperse", "ratio": 1.4, "fraction": 0.5}, )";
    const fs::path sc = write_file(dir / "mix.json", tiny_scenario("[3.0]", 0, 1).insert(std::string(R"({"name": "tiny", "system": {)").size(), mix));
    const CliResult a = run_cli({"run", sc.string(), "--out", (dir / "a").string(), "--quiet"});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const fs::path bin = dir / "a" / "point_000" / "replica_000" / "configurations.bin";
    const arches::Configuration source = arches::read_configuration_frame(bin.string(), -1).config;
    ASSERT_EQ(source.diameters.size(), 40u);
    const auto source_taps = rows(read_bytes(dir / "a" / "point_000" / "replica_000" / "taps.csv"));
    ASSERT_EQ(run_cli({"export", bin.string(), "--lammps-data", (dir / "start.data").string(), "--quiet"}).exit_code, 0);
    const fs::path plain = write_file(dir / "plain.json", tiny_scenario("[3.0]", 0, 1));
    for (const fs::path& start : {bin, dir / "start.data"}) {
        SCOPED_TRACE(start.filename().string());
        const fs::path out = dir / ("from_" + start.extension().string().substr(1));
        const CliResult r = run_cli({"run", plain.string(), "--out", out.string(), "--quiet", "--set",
                                     "deposition.start=file", "--set", "deposition.file=" + start.string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const arches::Configuration c =
            arches::read_configuration_frame((out / "point_000" / "replica_000" / "configurations.bin").string(), -1).config;
        ASSERT_EQ(c.diameters.size(), source.diameters.size());
        for (size_t i = 0; i < c.diameters.size(); ++i) {
            EXPECT_EQ(c.diameters[i], source.diameters[i]) << i;
            EXPECT_NEAR(c.masses[i], source.masses[i], 2e-15 * source.masses[i]) << i;  // the data file's density
        }
        const auto taps = rows(read_bytes(out / "point_000" / "replica_000" / "taps.csv"));
        EXPECT_NEAR(std::stod(taps[0][6]), std::stod(source_taps.back()[6]), 1e-3);
    }
    fs::remove_all(dir);
}
