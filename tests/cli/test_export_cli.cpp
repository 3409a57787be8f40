// `arches export CONFIGURATIONS.bin [--tap T] --lammps-data OUT` end to end: a
// tiny run's recorded frame, exported and read back (arches/lammps_data.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "arches/configuration_frames.h"
#include "arches/lammps_data.h"
#include "cli_runner.h"

using namespace arches;
using namespace arches_test;

namespace {

// Exactly: %.17g and a correctly rounded reader give the bits back.
void expect_same_grains(const Configuration& read, const Configuration& written) {
    ASSERT_EQ(read.grains.size(), written.grains.size());
    for (size_t i = 0; i < written.grains.size(); ++i) {
        const GrainState &a = read.grains[i], &b = written.grains[i];
        EXPECT_EQ(a.x, b.x) << "grain " << i;
        EXPECT_EQ(a.z, b.z) << "grain " << i;
        EXPECT_EQ(a.vx, b.vx) << "grain " << i;
        EXPECT_EQ(a.vz, b.vz) << "grain " << i;
        EXPECT_EQ(a.omega, b.omega) << "grain " << i;
    }
}

}  // namespace

// `arches export` of a recorded frame, read back, is the frame; it refuses to
// overwrite, and names the taps the file holds when asked for another.
TEST(LammpsDataCli, ExportWritesTheFrameAndRefusesToOverwrite) {
    const fs::path dir = fresh_dir("export");
    const fs::path sc = write_file(dir / "tiny.json", tiny_scenario("[3.0]", 0, 2));
    const CliResult run = run_cli({"run", sc.string(), "--out", (dir / "run").string(), "--quiet"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string bin = (dir / "run" / "point_000" / "replica_000" / "configurations.bin").string();
    std::vector<ConfigurationFrame> frames;
    read_configuration_frames(bin, [&](const ConfigurationFrame& f) { frames.push_back(f); });
    ASSERT_EQ(frames.size(), 2u);
    ASSERT_EQ(frames[1].tap, 2);
    PileDef def;
    def.box_width = 5.0;  // tiny_scenario's box

    const fs::path out = dir / "last.data";
    CliResult r = run_cli({"export", bin, "--lammps-data", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("tap 2"), std::string::npos) << r.err;
    expect_same_grains(read_lammps_data(out.string(), def), frames[1].config);
    EXPECT_NE(read_bytes(out).find("# from: arches export of " + bin + ": point 0, tap 2, Gamma = 3"), std::string::npos);
    EXPECT_FALSE(fs::exists(out.string() + ".tmp"));

    const fs::path first = dir / "tap1.data";
    r = run_cli({"export", bin, "--tap", "1", "--lammps-data", first.string(), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    expect_same_grains(read_lammps_data(first.string(), def), frames[0].config);

    // An existing OUT is refused and left as it was.
    const std::string before = read_bytes(out);
    r = run_cli({"export", bin, "--tap", "1", "--lammps-data", out.string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(out.string() + ": already exists: refusing to overwrite"), std::string::npos) << r.err;
    EXPECT_EQ(read_bytes(out), before);

    // A tap the file does not hold.
    r = run_cli({"export", bin, "--tap", "7", "--lammps-data", (dir / "seven.data").string()});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("no frame of tap 7: the file holds 2 frames, taps 1-2"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "seven.data"));
    fs::remove_all(dir);
}
