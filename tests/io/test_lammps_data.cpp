// LAMMPS data files (arches/lammps_data.h): the exact round trip, gen_data.py's
// format and every reader error (`arches export`: test_export_cli.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arches/errors.h"
#include "arches/lammps_data.h"
#include "cli_runner.h"
#include "pile_fixture.h"

using namespace arches;
using namespace arches_test;

namespace {

// Grains with values that a short decimal form would not keep: sums that are not
// the decimal they look like, thirds, a subnormal, a negative zero, neighbours of 1.
Configuration awkward_configuration() {
    Configuration c;
    c.box_width = 12.39;
    c.box_z = 0.0;
    const double third = 1.0 / 3.0;
    c.grains = {
        {0.1 + 0.2 + 0.5, 0.5 - 1.0e-4 / 3.0, 0.7, third, -0.0, -2.0 / 7.0},
        {std::nextafter(1.5, 2.0), 1.0 + third, -1.0, 4.9406564584124654e-324, 1.0e-300, 1.0e300},
        {12.39 - 0.5 + 1.0e-5 / 3.0, 123.456789012345678, 0.0, -third * 1e-13, -M_PI, M_E},
        {6.0, std::nextafter(41.0, 0.0), 3.0, 0.0, 0.0, 0.0},
    };
    return c;
}

PileDef pile_of(const Configuration& c) {
    PileDef def;
    def.box_width = c.box_width;
    def.grain_diameter = c.grain_diameter;
    return def;
}

// Every grain field that a data file holds, compared exactly: %.17g is a
// round-trip format for doubles and std::from_chars rounds correctly, so the
// bits must come back (much tighter than the 1e-12 the cross-check needs).
void expect_same_grains(const Configuration& read, const Configuration& written) {
    ASSERT_EQ(read.grains.size(), written.grains.size());
    for (size_t i = 0; i < written.grains.size(); ++i) {
        const GrainState &a = read.grains[i], &b = written.grains[i];
        EXPECT_EQ(a.x, b.x) << "grain " << i;
        EXPECT_EQ(a.z, b.z) << "grain " << i;
        EXPECT_EQ(a.vx, b.vx) << "grain " << i;
        EXPECT_EQ(a.vz, b.vz) << "grain " << i;
        EXPECT_EQ(a.omega, b.omega) << "grain " << i;
        EXPECT_EQ(std::signbit(a.vz), std::signbit(b.vz)) << "grain " << i;
    }
}

// The reader's error for `text` (written to a file named `name`): one line, with
// the file name and every one of `words`.
void expect_error(const std::string& name, const std::string& text, const std::vector<std::string>& words,
                  const PileDef& def = {}) {
    const fs::path dir = fresh_dir("lammps_data_errors");
    const fs::path p = write_file(dir / name, text);
    try {
        read_lammps_data(p.string(), def);
        ADD_FAILURE() << name << ": no error";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << what;
        for (const std::string& w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' not in: " << what;
    }
    fs::remove_all(dir);
}

// Three atoms, as gen_data.py writes them (box 5 d wide), with the body `atoms`
// and `velocities` in place of its sections.
std::string gen_data_file(const std::string& atoms, const std::string& velocities, const std::string& header = "3 atoms\n") {
    return "# N=3 L=5.0 dilute lattice nx=3 dx=1.9500 dy=1.25 seed=1\n\n" + header +
           "1 atom types\n\n-1.0 6.000000 xlo xhi\n-1.0 5.600000 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
           "Atoms # sphere\n\n" +
           atoms + velocities;
}
const char* kAtoms = "1 1 1.0 1.0 0.562345 0.600000 0.0\n2 1 1.0 1.0 2.493210 0.600000 0.0\n3 1 1.0 1.0 4.461111 0.600000 0.0\n";
const char* kVelocities = "\nVelocities\n\n1 0.012345 -0.054321 0.0 0.0 0.0 0.0\n2 -0.1 0.099999 0.0 0.0 0.0 0.0\n"
                          "3 0.000001 0.0 0.0 0.0 0.0 0.0\n";
PileDef box5() {
    PileDef def;
    def.box_width = 5.0;
    return def;
}

}  // namespace

TEST(LammpsData, RoundTripOfAwkwardValuesIsExact) {
    const Configuration c = awkward_configuration();
    const fs::path dir = fresh_dir("lammps_data_round_trip");
    const std::string path = (dir / "awkward.data").string();
    write_lammps_data(path, c, "a hand-made test configuration\nwith a newline");
    const Configuration r = read_lammps_data(path, pile_of(c));
    expect_same_grains(r, c);
    EXPECT_EQ(r.box_width, c.box_width);
    EXPECT_EQ(r.box_z, 0.0);
    EXPECT_EQ(r.grain_diameter, 1.0);
    EXPECT_TRUE(r.contacts.empty());
    for (const GrainState& g : r.grains) EXPECT_EQ(g.theta, 0.0);  // atom_style sphere has no orientation
    // The comment header records N, L, the floor, d and the origin, on comment lines.
    const std::string text = read_bytes(path);
    EXPECT_EQ(text.rfind("# arches configuration: N=4 L=12.39", 0), 0u) << text.substr(0, 200);
    EXPECT_NE(text.find("floor_y=0 d=1"), std::string::npos);
    EXPECT_NE(text.find("# from: a hand-made test configuration with a newline\n"), std::string::npos);
    EXPECT_NE(text.find("\n4 atoms\n1 atom types\n"), std::string::npos);
    EXPECT_NE(text.find("\n-0.5 0.5 zlo zhi\n"), std::string::npos);
    EXPECT_NE(text.find("\nAtoms # sphere\n\n1 1 1 "), std::string::npos);
    // A floor off zero (the box in mid-tap) round-trips when the reader is told where it is.
    Configuration lifted = c;
    lifted.box_z = 0.01 / 3.0;
    for (GrainState& g : lifted.grains) g.z += lifted.box_z;
    const std::string path2 = (dir / "lifted.data").string();
    write_lammps_data(path2, lifted, "lifted");
    const Configuration r2 = read_lammps_data(path2, pile_of(lifted), lifted.box_z);
    expect_same_grains(r2, lifted);
    EXPECT_EQ(r2.box_z, lifted.box_z);
    EXPECT_NE(read_bytes(path2).find("floor_y=0.0033333333333333335"), std::string::npos);
    fs::remove_all(dir);
}

// Unequal disks: each atom's own diameter (bit for bit) and the density of its own
// mass. The mass comes back through density = 6 m / (pi d^3) and m = density pi d^3 / 6:
// about ten correctly rounded operations, so within 2e-15 relative (10 x 2^-53 = 1.1e-15).
TEST(LammpsData, RoundTripOfUnequalDisksKeepsEveryDiameterAndMass) {
    Configuration c = awkward_configuration();
    c.diameters = {0.8, 1.12, 1.0 / 3.0 + 0.9, 1.4};
    c.masses = {0.64, 1.12 * 1.12, 1.0 / 3.0, 1.96};  // the last three by area or not: the file does not care
    const fs::path dir = fresh_dir("lammps_data_unequal");
    const std::string path = (dir / "unequal.data").string();
    write_lammps_data(path, c, "unequal disks");
    const Configuration r = read_lammps_data(path, pile_of(c));
    expect_same_grains(r, c);
    ASSERT_EQ(r.diameters.size(), 4u);
    ASSERT_EQ(r.masses.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(r.diameters[i], c.diameters[i]) << i;
        EXPECT_NEAR(r.masses[i], c.masses[i], 2e-15 * c.masses[i]) << i;
    }
    const std::string text = read_bytes(path);
    EXPECT_NE(text.find("\n1 1 0.80000000000000004 "), std::string::npos) << text;
    EXPECT_NE(text.find("# sizes: every atom its own diameter and mass"), std::string::npos);
    // Monosized atoms stay monosized with the pile's mass, whatever density a tool wrote.
    const Configuration g = read_lammps_data(write_file(dir / "gen.data", gen_data_file(kAtoms, "")).string(), box5());
    EXPECT_TRUE(g.diameters.empty());
    EXPECT_TRUE(g.masses.empty());
    fs::remove_all(dir);
}

TEST(LammpsData, RoundTripOfAPileInMotionIsExact) {
    // 40 grains of a dilute start after 2 time units: falling, colliding, spinning.
    PileDef def;
    def.box_width = 5.0;
    arches::testing::PileContext ctx(def);
    DepositionDef dep;
    dep.grain_count = 40;
    dep.seed = 7;
    ctx.deposit(dep);
    ctx.pile().step(20000);
    const Configuration c = ctx.pile().configuration();
    int spinning = 0;
    for (const GrainState& g : c.grains) spinning += g.omega != 0.0;
    EXPECT_GT(spinning, 0);
    const std::string text = lammps_data_text(c, "pile in motion");
    const fs::path dir = fresh_dir("lammps_data_motion");
    const fs::path p = write_file(dir / "motion.data", text);
    expect_same_grains(read_lammps_data(p.string(), def), c);
    fs::remove_all(dir);
}

TEST(LammpsData, ReadsGenDataPyFormat) {
    const fs::path dir = fresh_dir("lammps_data_gen");
    const fs::path p = write_file(dir / "data_N3.lmp", gen_data_file(kAtoms, kVelocities));
    const Configuration c = read_lammps_data(p.string(), box5());
    ASSERT_EQ(c.grains.size(), 3u);
    // from_chars is correctly rounded: the decimal literal's double, exactly.
    EXPECT_EQ(c.grains[0].x, 0.562345);
    EXPECT_EQ(c.grains[0].z, 0.6);
    EXPECT_EQ(c.grains[1].x, 2.493210);
    EXPECT_EQ(c.grains[2].x, 4.461111);
    EXPECT_EQ(c.grains[0].vx, 0.012345);
    EXPECT_EQ(c.grains[0].vz, -0.054321);  // LAMMPS vy is our vz
    EXPECT_EQ(c.grains[1].vx, -0.1);
    EXPECT_EQ(c.grains[2].vx, 0.000001);
    for (const GrainState& g : c.grains) EXPECT_EQ(g.omega, 0.0);
    EXPECT_EQ(c.box_width, 5.0);
    EXPECT_EQ(c.box_z, 0.0);
    fs::remove_all(dir);
}

TEST(LammpsData, IdsInAnyOrderCommentsImageFlagsAndNoVelocities) {
    const std::string text =
        "LAMMPS data file via write_data, title without a hash\r\n"
        "# a comment line before the header\r\n"
        "3 atoms # trailing comment\r\n1 atom types\r\n0 bonds\r\n0 0 0 xy xz yz\r\n\r\n"
        "-1 6 xlo xhi\r\n-1 20 ylo yhi\r\n-0.5 0.5 zlo zhi\r\n\r\nMasses\r\n\r\n1 1.0\r\n\r\n"
        "Atoms\r\n\r\n"
        "3 1 1 1.9098593171027443 4.25 7.5 0 0 0 0\r\n"
        "# a comment inside the section\r\n"
        "1 1 1 1.9098593171027443 0.5 0.5 0 0 0 0\r\n\r\n"
        "2 1 1 1.9098593171027443 +1.5 0.50 0 0 0 0\r\n";
    const fs::path dir = fresh_dir("lammps_data_order");
    const fs::path p = write_file(dir / "order.data", text);
    const Configuration c = read_lammps_data(p.string(), box5());
    ASSERT_EQ(c.grains.size(), 3u);
    // Atom id k is grain k - 1, whatever the line order.
    EXPECT_EQ(c.grains[0].x, 0.5);
    EXPECT_EQ(c.grains[1].x, 1.5);
    EXPECT_EQ(c.grains[2].x, 4.25);
    EXPECT_EQ(c.grains[2].z, 7.5);
    for (const GrainState& g : c.grains) EXPECT_EQ(g.vx, 0.0);  // no Velocities section: at rest
    fs::remove_all(dir);
}

TEST(LammpsData, ReaderErrorsNameTheFileTheLineAndTheValue) {
    const PileDef def = box5();
    // Missing file.
    try {
        read_lammps_data("/nonexistent/start.data", def);
        ADD_FAILURE();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/start.data: cannot open"), std::string::npos) << e.what();
    }
    expect_error("empty.data", "", {"empty file"}, def);
    // Truncated: the header says 3 atoms, the Atoms section has 2 before Velocities (line 15).
    const std::string two_atoms = "1 1 1.0 1.0 0.6 0.6 0.0\n2 1 1.0 1.0 2.5 0.6 0.0\n";
    expect_error("short.data", gen_data_file(two_atoms, kVelocities),
                 {"line 15: Atoms section (from line 10) ends at 'Velocities' after 2 of 3 lines", "'3 atoms' on line 3"},
                 def);
    // ... or the file ends inside it (line 13 is the last line).
    expect_error("cut.data", gen_data_file(two_atoms, ""), {"line 13: Atoms section", "the end of the file", "2 of 3"}, def);
    expect_error("cut_velocities.data", gen_data_file(kAtoms, "\nVelocities\n\n1 0 0 0 0 0 0\n"),
                 {"line 18: Velocities section (from line 16)", "after 1 of 3 lines"}, def);
    expect_error("no_atoms.data", "# title\n\n3 atoms\n1 atom types\n-1 6 xlo xhi\n", {"line 5", "without an Atoms section"},
                 def);
    expect_error("too_many.data", gen_data_file(std::string(kAtoms) + "4 1 1.0 1.0 3.5 1.85 0.0\n", ""),
                 {"line 15", "beyond the 3 of the Atoms section"}, def);
    // Malformed lines: the line number, the column's name and the text found.
    expect_error("bad_x.data", gen_data_file("1 1 1.0 1.0 0.6 0.6 0.0\n2 1 1.0 1.0 2.5x 0.6 0.0\n3 1 1 1 4 0.6 0\n", ""),
                 {"line 13: x '2.5x': expected a finite number"}, def);
    expect_error("nan.data", gen_data_file("1 1 1.0 1.0 nan 0.6 0.0\n", ""), {"line 12: x 'nan'", "finite"}, def);
    expect_error("columns.data", gen_data_file("1 1 0.6 0.6 0.0\n", ""),
                 {"line 12: atom line '1 1 0.6 0.6 0.0' has 5 columns", "expected 7 (atom-ID atom-type diameter density x y z)"},
                 def);
    expect_error("velocity_columns.data", gen_data_file(kAtoms, "\nVelocities\n\n1 0.1 0.2\n"),
                 {"line 18: velocity line '1 0.1 0.2' has 3 columns", "atom-ID vx vy vz wx wy wz"}, def);
    expect_error("header.data", "# title\n3 atoms\n1 2 atom types\n", {"line 3: '1 2 atom types' is not a header line"}, def);
    expect_error("style.data", gen_data_file(kAtoms, "").replace(gen_data_file(kAtoms, "").find("# sphere"), 8, "# atomic"),
                 {"line 10: 'Atoms # atomic': expected atom_style sphere"}, def);
    expect_error("bonds.data", gen_data_file(kAtoms, "", "3 atoms\n2 bonds\n"), {"line 4: '2 bonds': expected 0 bonds"}, def);
    expect_error("section.data", gen_data_file(kAtoms, "\nBonds\n\n1 1 1 2\n"), {"line 16: unknown section 'Bonds'"}, def);
    // A diameter or a density that no disk has.
    expect_error("diameter.data", gen_data_file("1 1 1.0 1.0 0.6 0.6 0.0\n2 1 -1.2 1.0 2.5 0.6 0.0\n3 1 1 1 4 0.6 0\n", ""),
                 {"line 13: diameter -1.2 of atom 2: expected a finite number > 0"}, def);
    expect_error("density.data", gen_data_file("1 1 1.0 0 0.6 0.6 0.0\n", ""), {"line 12: density '0': expected > 0"}, def);
    // Duplicate and out-of-range ids.
    expect_error("duplicate.data", gen_data_file("1 1 1 1 0.6 0.6 0\n2 1 1 1 2.5 0.6 0\n2 1 1 1 4 0.6 0\n", ""),
                 {"line 14: atom id 2 appears twice in the Atoms section (first on line 13)"}, def);
    expect_error("duplicate_velocity.data", gen_data_file(kAtoms, "\nVelocities\n\n1 0 0 0 0 0 0\n1 0 0 0 0 0 0\n"),
                 {"line 19: atom id 1 appears twice in the Velocities section (first on line 18)"}, def);
    expect_error("id.data", gen_data_file("1 1 1 1 0.6 0.6 0\n4 1 1 1 2.5 0.6 0\n3 1 1 1 4 0.6 0\n", ""),
                 {"line 13: atom id 4: expected 1..3"}, def);
    // Not 2D, and outside the file's own box.
    expect_error("z.data", gen_data_file("1 1 1 1 0.6 0.6 0.25\n", ""), {"line 12: z = 0.25 of atom 1: expected 0"}, def);
    expect_error("vz.data", gen_data_file(kAtoms, "\nVelocities\n\n1 0 0 0.5 0 0 0\n"),
                 {"line 18: vz = 0.5 of atom 1: expected 0"}, def);
    expect_error("box.data", gen_data_file("1 1 1 1 0.6 0.6 0\n2 1 1 1 7.5 0.6 0\n3 1 1 1 4 0.6 0\n", ""),
                 {"line 13: x = 7.5 of atom 2: expected inside the file's box, -1 <= x < 6"}, def);
}
