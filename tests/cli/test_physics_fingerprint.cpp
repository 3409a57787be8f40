// summary.json's physics_fingerprint (arches/physics_fingerprint.h): the same
// scenario gives the same one run after run and another model another; a resume
// whose recorded fingerprint differs from this build's is refused in one line
// naming both, changes nothing, and goes on with --allow-other-physics, which
// records the one it replaced; a complete run resumed without --extend simulates
// nothing and keeps its own; shards of different builds merge with each one's.
#include <gtest/gtest.h>

#include <regex>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {

json summary_of(const fs::path& run) { return json::parse(read_bytes(run / "summary.json")); }

void set_fingerprint(const fs::path& run, const std::string& value) {
    json s = summary_of(run);
    s["physics_fingerprint"] = value;
    write_file(run / "summary.json", s.dump(2) + "\n");
}

CliResult run(const fs::path& sc, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", sc.string(), "--out", out.string(), "--quiet", "--no-analysis"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args);
}

}  // namespace

TEST(PhysicsFingerprint, TheSameModelGivesTheSameFingerprintAndAnotherAnother) {
    const fs::path dir = fresh_dir("fingerprint_same");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 2));
    ASSERT_EQ(run(sc, dir / "a").exit_code, 0);
    ASSERT_EQ(run(sc, dir / "b").exit_code, 0);
    ASSERT_EQ(run(sc, dir / "c", {"--set", "system.time_step=0.00009"}).exit_code, 0);
    const std::string a = summary_of(dir / "a")["physics_fingerprint"];
    EXPECT_TRUE(std::regex_match(a, std::regex("[0-9a-f]{16}"))) << a;
    EXPECT_EQ(summary_of(dir / "b")["physics_fingerprint"], a);
    EXPECT_NE(summary_of(dir / "c")["physics_fingerprint"], a);  // another time step: other numbers
    fs::remove_all(dir);
}

TEST(PhysicsFingerprint, AResumeByAnotherArithmeticIsRefusedUnlessAllowed) {
    const fs::path dir = fresh_dir("fingerprint_resume");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 2));
    const fs::path r = dir / "run";
    ASSERT_EQ(run(sc, r).exit_code, 0);
    const std::string mine = summary_of(r)["physics_fingerprint"];
    const std::string other = "0123456789abcdef";  // as if another build had begun it
    set_fingerprint(r, other);

    // A complete run resumed as it is: nothing is simulated, the run keeps its fingerprint.
    ASSERT_EQ(run(sc, r, {"--resume"}).exit_code, 0);
    EXPECT_EQ(summary_of(r)["physics_fingerprint"], other);
    const auto before = tree(r, {});

    // Extending it would simulate with this build: refused, in one line, nothing changed.
    const CliResult refused = run(sc, r, {"--resume", "--extend", "--set", "protocol.taps_record=3"});
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_NE(refused.err.find("physics_fingerprint is " + other + ", but this build's is " + mine), std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("--allow-other-physics"), std::string::npos) << refused.err;
    EXPECT_EQ(changed_files(before, tree(r, {})), std::vector<std::string>{});

    const CliResult allowed =
        run(sc, r, {"--resume", "--extend", "--set", "protocol.taps_record=3", "--allow-other-physics"});
    EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
    const json s = summary_of(r);
    EXPECT_EQ(s["physics_fingerprint"], mine);
    EXPECT_EQ(s["earlier_physics_fingerprints"], json::array({other}));
    EXPECT_EQ(s["status"], "complete");
    fs::remove_all(dir);
}

TEST(PhysicsFingerprint, ShardsOfDifferentBuildsMergeWithEachOnesFingerprint) {
    const fs::path dir = fresh_dir("fingerprint_merge");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0]", 0, 2));
    ASSERT_EQ(run(sc, dir / "s0", {"--shard", "0/2"}).exit_code, 0);
    ASSERT_EQ(run(sc, dir / "s1", {"--shard", "1/2"}).exit_code, 0);
    const std::string mine = summary_of(dir / "s0")["physics_fingerprint"];
    ASSERT_EQ(run_cli({"merge", "--out", (dir / "same").string(), (dir / "s0").string(), (dir / "s1").string(),
                       "--quiet", "--no-analysis"}).exit_code, 0);
    EXPECT_EQ(summary_of(dir / "same")["physics_fingerprint"], mine);
    set_fingerprint(dir / "s1", "0123456789abcdef");
    ASSERT_EQ(run_cli({"merge", "--out", (dir / "mixed").string(), (dir / "s0").string(), (dir / "s1").string(),
                       "--quiet", "--no-analysis"}).exit_code, 0);
    const json m = summary_of(dir / "mixed");
    EXPECT_FALSE(m.contains("physics_fingerprint"));
    EXPECT_EQ(m["physics_fingerprints"], json::array({mine, "0123456789abcdef"}));
    fs::remove_all(dir);
}

// summary.json's box_motion_fingerprint sees the machine's sin and cos, which glibc
// picks by the CPU: with FMA masked from glibc (GLIBC_TUNABLES) the box moves by other
// numbers while the engine's own arithmetic, and so the physics fingerprint, stays.
// A run begun on one kind of machine is then refused on the other, in one line that
// names the cause, and goes on with --allow-other-physics, which records the replaced one.
TEST(PhysicsFingerprint, AMachineWhoseMathsLibraryMovesTheBoxOtherwiseIsRefused) {
    const fs::path dir = fresh_dir("fingerprint_box_motion");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 2));
    const fs::path r = dir / "run";
    ASSERT_EQ(run(sc, r).exit_code, 0);
    const json begun = summary_of(r);
    const std::string mine = begun["box_motion_fingerprint"];
    EXPECT_TRUE(std::regex_match(mine, std::regex("[0-9a-f]{16}"))) << mine;

    ASSERT_EQ(::setenv("GLIBC_TUNABLES", "glibc.cpu.hwcaps=-FMA", 1), 0);
    ASSERT_EQ(run(sc, dir / "masked").exit_code, 0);
    const json masked = summary_of(dir / "masked");
    EXPECT_EQ(masked["physics_fingerprint"], begun["physics_fingerprint"]);  // the engine's own arithmetic
    if (masked["box_motion_fingerprint"] == mine) {
        ::unsetenv("GLIBC_TUNABLES");
        GTEST_SKIP() << "this machine's glibc uses no FMA variant of sin and cos: nothing to mask";
    }
    const auto before = tree(r, {});
    const CliResult refused = run(sc, r, {"--resume", "--extend", "--set", "protocol.taps_record=3"});
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_NE(refused.err.find("box_motion_fingerprint is " + mine + ", but this build's is " +
                               masked["box_motion_fingerprint"].get<std::string>() +
                               ": this machine's maths library computes the box's motion"),
              std::string::npos)
        << refused.err;
    EXPECT_EQ(changed_files(before, tree(r, {})), std::vector<std::string>{});
    const CliResult allowed =
        run(sc, r, {"--resume", "--extend", "--set", "protocol.taps_record=3", "--allow-other-physics"});
    ::unsetenv("GLIBC_TUNABLES");
    EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
    const json s = summary_of(r);
    EXPECT_EQ(s["box_motion_fingerprint"], masked["box_motion_fingerprint"]);
    EXPECT_EQ(s["earlier_box_motion_fingerprints"], json::array({mine}));
    EXPECT_FALSE(s.contains("earlier_physics_fingerprints"));
    fs::remove_all(dir);
}

// With /protocol/trigonometry = "portable" the box moves by + - * alone
// (arches/portable_trigonometry.h): its box_motion_fingerprint is the pinned number on
// every machine, and with FMA masked from glibc, which moves a libm run's box by other
// numbers (the test above), the tapped chains have the same bytes and a run begun
// unmasked is resumed and extended masked without --allow-other-physics.
TEST(PhysicsFingerprint, APortableRunMovesTheBoxAlikeWhateverTheMathsLibrary) {
    const fs::path dir = fresh_dir("fingerprint_portable");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[4.0]", 0, 2));
    const std::vector<std::string> portable = {"--set", "protocol.trigonometry=portable"};
    const fs::path r = dir / "run";
    ASSERT_EQ(run(sc, r, portable).exit_code, 0);
    const json begun = summary_of(r);
    EXPECT_EQ(begun["box_motion_fingerprint"], "80cae8c94bc7af4d");
    EXPECT_EQ(json::parse(read_bytes(r / "scenario.resolved.json"))["protocol"]["trigonometry"], "portable");
    ASSERT_EQ(run(sc, dir / "libm").exit_code, 0);
    EXPECT_NE(summary_of(dir / "libm")["box_motion_fingerprint"], begun["box_motion_fingerprint"]);

    ASSERT_EQ(::setenv("GLIBC_TUNABLES", "glibc.cpu.hwcaps=-FMA", 1), 0);
    const CliResult masked = run(sc, dir / "masked", portable);
    const CliResult extended = run(sc, r, {"--set", "protocol.trigonometry=portable", "--resume", "--extend", "--set",
                                           "protocol.taps_record=3"});
    ::unsetenv("GLIBC_TUNABLES");
    ASSERT_EQ(masked.exit_code, 0) << masked.err;
    EXPECT_EQ(summary_of(dir / "masked")["box_motion_fingerprint"], begun["box_motion_fingerprint"]);
    for (const char* name : {"taps.csv", "configurations.bin", "dump.lammpstrj"})
        EXPECT_EQ(read_bytes(dir / "masked" / "point_000" / "replica_000" / name),
                  read_bytes(r / "point_000" / "replica_000" / name).substr(0, read_bytes(dir / "masked" / "point_000" /
                                                                                           "replica_000" / name).size()))
            << name;
    EXPECT_EQ(extended.exit_code, 0) << extended.err;
    EXPECT_FALSE(summary_of(r).contains("earlier_box_motion_fingerprints"));
    fs::remove_all(dir);
}
