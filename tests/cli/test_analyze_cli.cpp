// configurations.bin read back exactly, and `arches analyze` on a saved run.
#include <gtest/gtest.h>

#include <sys/mount.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "arches/configuration_frames.h"
#include "arches/run_outputs.h"
#include "cli_runner.h"
#include "hand_made_configuration.h"

using namespace arches_test;

namespace {

// The 3-grain arch over two floor grains (in-arch fraction 3/5), with the MSC
// normal force set per frame.
arches::Configuration bridge(double msc_force) {
    arches::test::HandMadeConfiguration h = arches::test::bridge_over_gap(msc_force, 1.0);
    h.get().contacts[4].sliding = true;
    h.get().step = 123456789012LL;
    h.get().time = 12.5;
    return h.get();
}

}  // namespace

TEST(ConfigurationFrames, RoundTripIsExact) {
    const fs::path dir = fresh_dir("frames");
    const arches::Configuration c = bridge(2.0);
    write_file(dir / "configurations.bin",
               arches::configuration_frame(4, 17, 4.93, c) + arches::configuration_frame(4, 18, 4.93, bridge(5.0)));
    std::vector<arches::ConfigurationFrame> frames;
    EXPECT_EQ(arches::read_configuration_frames((dir / "configurations.bin").string(),
                                                [&](const arches::ConfigurationFrame& f) { frames.push_back(f); }),
              2);
    ASSERT_EQ(frames.size(), 2u);
    const arches::ConfigurationFrame& f = frames[0];
    EXPECT_EQ(f.point, 4);
    EXPECT_EQ(f.tap, 17);
    EXPECT_EQ(f.gamma, 4.93);
    EXPECT_EQ(f.config.step, c.step);
    EXPECT_EQ(f.config.box_z, c.box_z);
    ASSERT_EQ(f.config.grains.size(), c.grains.size());
    for (size_t g = 0; g < c.grains.size(); ++g) EXPECT_EQ(std::memcmp(&f.config.grains[g], &c.grains[g], sizeof(arches::GrainState)), 0);
    ASSERT_EQ(f.config.contacts.size(), c.contacts.size());
    for (size_t k = 0; k < c.contacts.size(); ++k) {
        const arches::ContactState &a = f.config.contacts[k], &b = c.contacts[k];
        EXPECT_EQ(a.i, b.i);
        EXPECT_EQ(a.j, b.j);
        EXPECT_EQ(a.px, b.px);
        EXPECT_EQ(a.pz, b.pz);
        EXPECT_EQ(a.overlap, b.overlap);
        EXPECT_EQ(a.normal_force, b.normal_force);
        EXPECT_EQ(a.tangential_force, b.tangential_force);
        EXPECT_EQ(a.formed_order, b.formed_order);
        EXPECT_EQ(a.sliding, b.sliding);
    }
    EXPECT_EQ(frames[1].config.contacts[4].normal_force, 5.0);
    // A truncated file names the file and the offset of the broken frame.
    const std::string bytes = read_bytes(dir / "configurations.bin");
    write_file(dir / "cut.bin", bytes.substr(0, bytes.size() - 10));
    try {
        arches::read_configuration_frames((dir / "cut.bin").string(), [](const arches::ConfigurationFrame&) {});
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("cut.bin"), std::string::npos) << what;
        EXPECT_NE(what.find("at byte " + std::to_string(bytes.size() / 2)), std::string::npos) << what;
    }
}

TEST(ConfigurationFrames, PolydisperseFramesCarryEachGrainsSizeAndMonodisperseOnesKeepTheirBytes) {
    const fs::path dir = fresh_dir("frames_sized");
    const arches::Configuration mono = bridge(2.0);
    arches::Configuration sized = mono;
    for (size_t g = 0; g < sized.grains.size(); ++g) {
        sized.diameters.push_back(1.0 + 0.1 * static_cast<double>(g));
        sized.masses.push_back(sized.diameters.back() * sized.diameters.back());
    }
    const std::string one = arches::configuration_frame(0, 1, 2.19, mono);
    const std::string two = arches::configuration_frame(0, 2, 2.19, sized);
    EXPECT_EQ(one.substr(0, 8), "ARCHCFG1");  // version 1: 48 bytes a grain, as before
    EXPECT_EQ(two.substr(0, 8), "ARCHCFG2");
    EXPECT_EQ(two.size() - one.size(), 16 * mono.grains.size());  // + diameter and mass per grain
    write_file(dir / "configurations.bin", one + two);  // both versions in one file are read
    std::vector<arches::ConfigurationFrame> frames;
    arches::read_configuration_frames((dir / "configurations.bin").string(),
                                      [&](const arches::ConfigurationFrame& f) { frames.push_back(f); });
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_TRUE(frames[0].config.diameters.empty());
    EXPECT_EQ(frames[1].config.diameters, sized.diameters);
    EXPECT_EQ(frames[1].config.masses, sized.masses);
    EXPECT_EQ(frames[1].config.contacts.size(), sized.contacts.size());
    // The dump and VTK write each grain's radius.
    EXPECT_NE(arches::lammps_dump_frame(2, sized).find(" 0 0.55000000000000004 "), std::string::npos);
}

TEST(AnalyzeCli, RecomputesFromSavedConfigurations) {
    const fs::path dir = fresh_dir("analyze");
    // A run directory by hand: the resolved scenario (Gamma list, one replica) and
    // each chain's frames, with the chain.json that says how many it recorded.
    write_file(dir / "scenario.resolved.json", R"({"protocol": {"gamma": [3.0, 6.0], "replicas": 1}})");
    for (int p = 0; p < 2; ++p) {
        const double gamma = p == 0 ? 3.0 : 6.0;
        const fs::path chain = dir / ("point_00" + std::to_string(p)) / "replica_000";
        fs::create_directories(chain);
        std::string frames;
        for (int t = 0; t < 3; ++t) frames += arches::configuration_frame(p, 11 + t, gamma, bridge(2.0 + t));
        write_file(chain / "configurations.bin", frames);
        write_file(chain / "chain.json", R"({"taps_recorded": 3})");
    }
    // The slab covers the whole (tiny) pile; no bootstrap for a test this small.
    const CliResult r = run_cli({"analyze", dir.string(), "--quiet", "--slab-depth", "0", "--slab-width", "100",
                                 "--bootstrap", "0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(read_bytes(dir / "analysis.json"));
    ASSERT_EQ(j["points"].size(), 2u);
    EXPECT_EQ(j["points"][1]["gamma"].get<double>(), 6.0);
    EXPECT_EQ(j["points"][0]["taps"].get<int>(), 3);
    EXPECT_NEAR(j["points"][0]["in_arch_fraction"]["mean"].get<double>(), 0.6, 1e-12);
    EXPECT_NEAR(j["points"][0]["msc_fn_mean"].get<double>(), 3.0, 1e-12);  // (2 + 3 + 4) / 3
    EXPECT_EQ(j["points"][0]["snapshot_tap"].get<int>(), 13);             // the last recorded tap
    EXPECT_TRUE(fs::exists(dir / "fig4_msc_forces.csv"));

    // Not a run directory: named.
    const CliResult bad = run_cli({"analyze", (dir / "point_000").string(), "--quiet"});
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.err.find("not an arches run directory"), std::string::npos) << bad.err;
    // A frame missing against chain.json (a file cut at a frame boundary) is refused, naming the file.
    const fs::path cut = dir / "point_001" / "replica_000" / "configurations.bin";
    const std::string all = read_bytes(cut);
    write_file(cut, all.substr(0, 2 * all.size() / 3));
    const CliResult missing = run_cli({"analyze", dir.string(), "--quiet", "--out", (dir / "again").string()});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("point_001/replica_000/configurations.bin: holds 2 configurations, but its chain.json "
                               "records 3"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(dir / "again" / "analysis.json"));
    write_file(cut, "");  // emptied
    EXPECT_EQ(run_cli({"analyze", dir.string(), "--quiet", "--out", (dir / "again").string()}).exit_code, 1);
    write_file(cut, all);
    const CliResult slab = run_cli({"analyze", dir.string(), "--quiet", "--slab-width", "-1"});
    EXPECT_EQ(slab.exit_code, 2);
    EXPECT_NE(slab.err.find("analysis.slab_width"), std::string::npos) << slab.err;
    // The bounded-memory options reach the analysis from the command line: an odd block count is refused by name.
    const CliResult blocks = run_cli({"analyze", dir.string(), "--quiet", "--sample-blocks", "3"});
    EXPECT_EQ(blocks.exit_code, 2);
    EXPECT_NE(blocks.err.find("analysis.sample_blocks = 3"), std::string::npos) << blocks.err;

    // The convergence rule is an analysis option. One replica of frames that do not
    // change: neither R-hat nor an ensemble drift is defined, so the default
    // (ensemble-no-resolved-drift) cannot call the point steady, while its one chain does
    // not drift, so each-replica-stationary does.
    EXPECT_EQ(j["parameters"]["convergence"]["rule"], "ensemble-no-resolved-drift");
    EXPECT_FALSE(j["points"][0]["convergence"]["steady"].get<bool>());
    const CliResult own = run_cli({"analyze", dir.string(), "--quiet", "--slab-depth", "0", "--slab-width", "100",
                                   "--bootstrap", "0", "--convergence", "each-replica-stationary", "--out",
                                   (dir / "rule").string()});
    ASSERT_EQ(own.exit_code, 0) << own.err;
    const nlohmann::json k = nlohmann::json::parse(read_bytes(dir / "rule" / "analysis.json"));
    EXPECT_EQ(k["parameters"]["convergence"]["rule"], "each-replica-stationary");
    EXPECT_EQ(k["points"][0]["convergence"]["rule"], "each-replica-stationary");
    EXPECT_TRUE(k["points"][0]["convergence"]["steady"].get<bool>()) << k["points"][0]["convergence"].dump();
    EXPECT_EQ(k["points"][0]["convergence"]["replica_drift"]["phi"][0]["taps"].get<int>(), 3);
    const CliResult rule = run_cli({"analyze", dir.string(), "--quiet", "--convergence", "per-replica"});
    EXPECT_NE(rule.exit_code, 0);
    EXPECT_NE(rule.err.find("--convergence"), std::string::npos) << rule.err;
    EXPECT_NE(rule.err.find("per-replica"), std::string::npos) << rule.err;
}

namespace {

// A run directory by hand with one chain of 3 recorded frames and its chain.json.
fs::path hand_made_run(const fs::path& dir) {
    fs::create_directories(dir);
    write_file(dir / "scenario.resolved.json", R"({"protocol": {"gamma": [3.0], "replicas": 1}})");
    const fs::path chain = dir / "point_000" / "replica_000";
    fs::create_directories(chain);
    std::string frames;
    for (int t = 0; t < 3; ++t) frames += arches::configuration_frame(0, 11 + t, 3.0, bridge(2.0 + t));
    write_file(chain / "configurations.bin", frames);
    write_file(chain / "chain.json", R"({"taps_recorded": 3})");
    return chain / "configurations.bin";
}

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

// configurations.bin against chain.json's taps_recorded: a file cut at a frame
// boundary (it reads cleanly, one frame short), emptied, or with an extra frame
// appended (e.g. a run that wrote on after its chain.json) is refused with exit
// 1 and one line naming the file and both counts, and nothing is written, into
// the run or into --out. On a version that read whatever frames there were,
// all three analysed 2, 0 (then "nothing to analyse") or 4 taps; one that only
// checked for missing frames ("<") let the extra frame through.
TEST(AnalyzeCli, FrameCountsDisagreeingWithChainJsonAreRefusedAndNothingIsWritten) {
    const fs::path dir = fresh_dir("analyze_frames");
    const fs::path run = dir / "run";
    const fs::path frames = hand_made_run(run);
    const std::string all = read_bytes(frames);
    const std::string one = arches::configuration_frame(0, 14, 3.0, bridge(9.0));
    ASSERT_EQ(all.size(), 3 * one.size());  // every bridge frame has the same size
    const std::vector<std::string> common = {"--quiet", "--slab-depth", "0", "--slab-width", "100", "--bootstrap", "0"};
    auto analyze = [&](const std::vector<std::string>& more) {
        std::vector<std::string> args = {"analyze", run.string()};
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), more.begin(), more.end());
        return run_cli(args);
    };
    const CliResult good = analyze({"--out", (dir / "good").string()});
    ASSERT_EQ(good.exit_code, 0) << good.err;
    const struct {
        const char* what;
        std::string bytes;
        int held;
    } cases[] = {{"cut at a frame boundary", all.substr(0, 2 * one.size()), 2},
                 {"emptied", "", 0},
                 {"an extra frame appended", all + one, 4}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.what);
        write_file(frames, c.bytes);
        const auto before = tree(run, {});
        const std::string expected = frames.string() + ": holds " + std::to_string(c.held) +
                                     " configurations, but its chain.json records 3 recorded taps";
        const CliResult into = analyze({});
        EXPECT_EQ(into.exit_code, 1);
        EXPECT_EQ(count_lines(into.err), 1) << into.err;
        EXPECT_EQ(into.err.rfind("arches: error: ", 0), 0u) << into.err;
        EXPECT_NE(into.err.find(expected), std::string::npos) << into.err;
        const CliResult elsewhere = analyze({"--out", (dir / "out").string()});
        EXPECT_EQ(elsewhere.exit_code, 1);
        EXPECT_NE(elsewhere.err.find(expected), std::string::npos) << elsewhere.err;
        EXPECT_FALSE(fs::exists(dir / "out"));
        EXPECT_EQ(changed_files(before, tree(run, {})), std::vector<std::string>{});
    }
    fs::remove_all(dir);
}

// arches analyze takes the run directory's lock (arches/run_lock.h), shared
// when it only reads DIR. A run archived read-only may have no lock file (a
// directory made by `arches merge` has none) and cannot get one: the reader
// then needs none, since no writer can hold it, instead of failing with
// "cannot create the run directory's lock file". The directory is made
// read-only by its mode, or as root (whom modes do not stop) by a read-only
// tmpfs; the test is skipped where neither is possible.
TEST(AnalyzeCli, ReadsAReadOnlyRunThatHasNoLockFile) {
    const fs::path dir = fresh_dir("analyze_readonly");
    const fs::path run = dir / "run";
    bool mounted = false;
    if (::geteuid() == 0) {
        fs::create_directories(run);
        if (::mount("tmpfs", run.c_str(), "tmpfs", 0, "size=1m") != 0) {
            fs::remove_all(dir);
            GTEST_SKIP() << "root, and no tmpfs can be mounted: cannot make a directory read-only here";
        }
        mounted = true;
    }
    hand_made_run(run);
    if (mounted) {
        ASSERT_EQ(::mount("tmpfs", run.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=1m"), 0) << std::strerror(errno);
    } else {
        for (const auto& e : fs::recursive_directory_iterator(run))
            fs::permissions(e.path(), fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                            fs::perm_options::remove);
        fs::permissions(run, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                        fs::perm_options::remove);
    }
    const CliResult r = run_cli({"analyze", run.string(), "--quiet", "--slab-depth", "0", "--slab-width", "100",
                                 "--bootstrap", "0", "--out", (dir / "out").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "out" / "analysis.json"));
    EXPECT_FALSE(fs::exists(run / ".arches.lock"));
    // Into the read-only run itself: refused, naming the lock file it cannot create.
    const CliResult into = run_cli({"analyze", run.string(), "--quiet", "--bootstrap", "0"});
    EXPECT_EQ(into.exit_code, 1);
    EXPECT_NE(into.err.find((run / ".arches.lock").string()), std::string::npos) << into.err;
    if (mounted) {
        ::umount2(run.c_str(), MNT_DETACH);
    } else {
        fs::permissions(run, fs::perms::owner_all, fs::perm_options::add);
        for (const auto& e : fs::recursive_directory_iterator(run))
            fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
    }
    fs::remove_all(dir);
}
