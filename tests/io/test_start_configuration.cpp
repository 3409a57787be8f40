// An external start (arches/start_configuration.h, place_configuration() in
// arches/scene.h): loading by content, picking a frame of configurations.bin,
// the checks against the pile, and the placement into an empty pile.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "arches/configuration_frames.h"
#include "arches/errors.h"
#include "arches/lammps_data.h"
#include "arches/rng.h"
#include "arches/run_outputs.h"
#include "arches/start_configuration.h"
#include "cli_runner.h"
#include "pile_fixture.h"

using namespace arches;
using namespace arches_test;
using arches::testing::PileContext;

namespace {

PileDef box(double width) {
    PileDef def;
    def.box_width = width;
    return def;
}

// 40 grains settled in a box 5 d wide (about 9 layers): the bottom row sits in
// the floor by its contacts' overlap, as in every recorded frame.
const Configuration& settled_pile() {
    static const Configuration c = [] {
        PileContext ctx(box(5.0));
        DepositionDef dep;
        dep.grain_count = 40;
        dep.seed = 3;
        ctx.deposit(dep);
        EXPECT_TRUE(ctx.settle().at_rest);
        return ctx.pile().configuration();
    }();
    return c;
}

// The InvalidParameter message of validate_start_configuration, or "" if it passes.
std::string validation_error(const Configuration& c, const PileDef& def, int32_t n, const std::string& source = "start.data") {
    try {
        validate_start_configuration(c, def, n, source);
    } catch (const InvalidParameter& e) {
        return e.what();
    }
    return "";
}

// Three grains at rest in a box 5 d wide, apart from each other and the walls.
Configuration three_grains() {
    Configuration c;
    c.box_width = 5.0;
    c.grains = {{1.0, 0.5, 0.0, 0.0, 0.0, 0.0}, {2.5, 0.5, 0.0, 0.0, 0.0, 0.0}, {4.0, 1.5, 0.0, 0.0, 0.0, 0.0}};
    return c;
}

void expect_contains(const std::string& what, const std::vector<std::string>& words) {
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    for (const std::string& w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' not in: " << what;
}

std::string runtime_error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

// A configurations.bin with one frame per tap of `taps`, grain 0 shifted by tap / 1000 d.
fs::path frames_file(const fs::path& dir, const std::string& name, const std::vector<int32_t>& taps) {
    std::string bytes;
    for (int32_t tap : taps) {
        Configuration c = settled_pile();
        c.grains[0].x += tap / 1000.0;
        bytes += configuration_frame(0, tap, 3.0, c);
    }
    return write_file(dir / name, bytes);
}

}  // namespace

TEST(StartConfiguration, PickedFrameIsTheTapAskedForOrTheLast) {
    const fs::path dir = fresh_dir("start_frames");
    const fs::path p = frames_file(dir, "configurations.bin", {3, 4, 5, 7});
    const ConfigurationFrame f = read_configuration_frame(p.string(), 4);
    EXPECT_EQ(f.tap, 4);
    EXPECT_EQ(f.config.grains[0].x, settled_pile().grains[0].x + 4 / 1000.0);
    EXPECT_EQ(f.config.contacts.size(), settled_pile().contacts.size());
    EXPECT_EQ(read_configuration_frame(p.string(), kLastTap).tap, 7);
    // By content: the magic makes it a configurations.bin.
    const Configuration c = load_start_configuration(p.string(), 5, box(5.0));
    EXPECT_EQ(c.grains[0].x, settled_pile().grains[0].x + 5 / 1000.0);
    EXPECT_EQ(c.grains[1].z, settled_pile().grains[1].z);

    expect_contains(runtime_error_of([&] { read_configuration_frame(p.string(), 6); }),
                    {p.string() + ": no frame of tap 6: the file holds 4 frames, taps 3-5, 7"});
    // Many taps: the list is abbreviated to the first 8 and last 3 ranges.
    std::vector<int32_t> odd;
    for (int32_t t = 1; t < 60; t += 2) odd.push_back(t);
    const fs::path many = frames_file(dir, "many.bin", odd);
    expect_contains(runtime_error_of([&] { read_configuration_frame(many.string(), 2); }),
                    {"no frame of tap 2: the file holds 30 frames, taps 1, 3, 5, 7, 9, 11, 13, 15, ..., 55, 57, 59"});
    const fs::path twice = frames_file(dir, "twice.bin", {1, 2, 2});
    expect_contains(runtime_error_of([&] { read_configuration_frame(twice.string(), 2); }),
                    {twice.string() + ": tap 2 appears twice (frames 1 and 2)"});
    expect_contains(runtime_error_of([&] { read_configuration_frame(p.string(), -2); }), {"tap -2: expected"});
    // Truncated: the last frame loses its last 10 bytes (the existing reader's message).
    const std::string bytes = read_bytes(p);
    const fs::path cut = write_file(dir / "cut.bin", bytes.substr(0, bytes.size() - 10));
    expect_contains(runtime_error_of([&] { read_configuration_frame(cut.string(), 3); }), {cut.string(), "truncated frame"});
    expect_contains(runtime_error_of([&] { read_configuration_frame((dir / "none.bin").string(), 3); }),
                    {(dir / "none.bin").string()});
    const fs::path empty = write_file(dir / "empty.bin", "");
    expect_contains(runtime_error_of([&] { read_configuration_frame(empty.string(), kLastTap); }), {"no frames"});
    fs::remove_all(dir);
}

// A frame saved from a b2World embedding carries body ids (<= kFirstBodyContact) as
// contact j; they read back as written. An id in the unused gap between the box's
// walls and the bodies (-4 .. -15) names nothing and is refused with the contact.
TEST(StartConfiguration, FramesKeepBodyContactsAndRefuseUnusedIds) {
    const fs::path dir = fresh_dir("start_body_ids");
    Configuration c = settled_pile();
    ASSERT_GT(c.contacts.size(), 2u);
    c.contacts[0].j = kFirstBodyContact;
    c.contacts[1].j = kFirstBodyContact - 7;
    const fs::path p = write_file(dir / "bodies.bin", configuration_frame(0, 1, 3.0, c));
    const ConfigurationFrame f = read_configuration_frame(p.string(), kLastTap);
    ASSERT_EQ(f.config.contacts.size(), c.contacts.size());
    EXPECT_EQ(f.config.contacts[0].j, kFirstBodyContact);
    EXPECT_EQ(f.config.contacts[1].j, kFirstBodyContact - 7);
    EXPECT_EQ(f.config.contacts[1].normal_force, c.contacts[1].normal_force);
    c.contacts[1].j = -4;
    const fs::path gap = write_file(dir / "gap.bin", configuration_frame(0, 1, 3.0, c));
    expect_contains(runtime_error_of([&] { read_configuration_frame(gap.string(), kLastTap); }),
                    {gap.string(), "-4) names no grain, wall or body of the frame"});
    fs::remove_all(dir);
}

TEST(StartConfiguration, LoadTellsTheFormatsApartByContent) {
    const fs::path dir = fresh_dir("start_load");
    const std::string data = (dir / "start.data").string();
    write_lammps_data(data, settled_pile(), "settled pile");
    const Configuration c = load_start_configuration(data, kLastTap, box(5.0));
    ASSERT_EQ(c.grains.size(), 40u);
    EXPECT_EQ(c.grains[17].x, settled_pile().grains[17].x);
    EXPECT_TRUE(c.contacts.empty());
    expect_contains(runtime_error_of([&] { load_start_configuration(data, 3, box(5.0)); }),
                    {data + ": tap 3", "a tap picks a frame of a configurations.bin only"});
    const fs::path binary = write_file(dir / "checkpoint.bin", std::string("ARCHCKPT\0\0\0\2", 12));
    expect_contains(runtime_error_of([&] { load_start_configuration(binary.string(), kLastTap, box(5.0)); }),
                    {binary.string() + ": neither a configurations.bin", "nor a LAMMPS data file"});
    const fs::path empty = write_file(dir / "empty", "");
    expect_contains(runtime_error_of([&] { load_start_configuration(empty.string(), kLastTap, box(5.0)); }),
                    {empty.string() + ": empty file"});
    expect_contains(runtime_error_of([&] { load_start_configuration((dir / "missing").string(), kLastTap, box(5.0)); }),
                    {(dir / "missing").string() + ": cannot open start configuration"});
    fs::remove_all(dir);
}

TEST(StartConfiguration, ValidationNamesTheGrainAndTheValue) {
    const PileDef def = box(5.0);  // max_overlap 0.1: a centre may come 0.4 d close to a wall
    EXPECT_EQ(validation_error(three_grains(), def, 3), "");
    EXPECT_EQ(validation_error(settled_pile(), def, 40), "");

    expect_contains(validation_error(three_grains(), def, 4), {"start.data: grain count = 3: expected 4"});
    Configuration c = three_grains();
    c.grain_diameter = 1.1;
    expect_contains(validation_error(c, def, 3), {"start.data: grain diameter = 1.1000000000000001: expected the pile's 1"});
    c = three_grains();
    c.box_width = 6.0;
    expect_contains(validation_error(c, def, 3), {"start.data: box width = 6: expected the pile's 5"});
    c = three_grains();
    c.grains[1].vx = std::nan("");
    expect_contains(validation_error(c, def, 3), {"start.data: grain 1 (atom id 2) vx = nan: expected a finite number"});

    c = three_grains();
    c.grains[0].x = 0.35;
    expect_contains(validation_error(c, def, 3), {"grain 0 (atom id 1) centre (x, z) = (0.34999999999999998, 0.5)",
                                                  "at least its radius - max_overlap = 0.40000000000000002 d from the left wall",
                                                  "1 grain is outside"});
    c.grains[2].x = 4.7;
    expect_contains(validation_error(c, def, 3), {"grain 0 (atom id 1)", "2 grains are outside"});
    c = three_grains();
    c.grains[2].x = 4.65;
    expect_contains(validation_error(c, def, 3), {"grain 2 (atom id 3)", "the right wall x = L"});
    c = three_grains();
    c.grains[1].z = 0.39;
    expect_contains(validation_error(c, def, 3), {"grain 1 (atom id 2) centre (x, z) = (2.5, 0.39000000000000001)", "the floor"});
    // Pressed into the floor by less than max_overlap: a valid start.
    c.grains[1].z = 0.41;
    EXPECT_EQ(validation_error(c, def, 3), "");

    c = three_grains();
    c.grains[1].x = 1.85;  // 0.85 d from grain 0: overlap 0.15 > 0.1
    const double distance = 1.85 - 1.0;  // hypot(dx, 0) = |dx| exactly
    expect_contains(validation_error(c, def, 3), {"start.data: grains 0 and 1 (atom ids 1 and 2) overlap = " +
                                                      format_value(1.0 - distance),
                                                  "expected at most max_overlap = 0.10000000000000001 d",
                                                  "centres are " + format_value(distance), "1 pair overlaps more"});
    c.grains[1].x = 1.91;  // overlap 0.09: allowed
    EXPECT_EQ(validation_error(c, def, 3), "");
}

// The cell grid finds exactly the pairs an all-pairs search finds, and names the
// same worst pair.
TEST(StartConfiguration, OverlapSearchAgreesWithAllPairs) {
    Configuration c;
    c.box_width = 12.39;
    Rng rng(5);
    for (int k = 0; k < 600; ++k) c.grains.push_back({rng.uniform(0.5, 11.89), rng.uniform(0.5, 30.0), 0, 0, 0, 0});
    int64_t pairs = 0;
    double worst = -1.0;
    std::pair<int, int> worst_pair;
    for (size_t i = 0; i < c.grains.size(); ++i)
        for (size_t j = i + 1; j < c.grains.size(); ++j) {
            const double ov = 1.0 - std::hypot(c.grains[j].x - c.grains[i].x, c.grains[j].z - c.grains[i].z);
            if (ov <= 0.1) continue;
            ++pairs;
            if (ov > worst) worst = ov, worst_pair = {static_cast<int>(i), static_cast<int>(j)};
        }
    ASSERT_GT(pairs, 100);  // 600 disks at area fraction 0.33: many overlap
    expect_contains(validation_error(c, box(12.39), 600),
                    {"grains " + std::to_string(worst_pair.first) + " and " + std::to_string(worst_pair.second) +
                         " (atom ids",
                     "overlap = " + format_value(worst), std::to_string(pairs) + " pairs overlap more"});
}

TEST(StartConfiguration, OverlapSearchHandlesAHundredThousandGrains) {
    // A square lattice of touching disks (overlap 0), 316 wide and 317 high: 100172 grains.
    Configuration c;
    c.box_width = 316.0;
    for (int r = 0; r < 317; ++r)
        for (int k = 0; k < 316; ++k) c.grains.push_back({0.5 + k, 0.5 + r, 0, 0, 0, 0});
    const int32_t n = static_cast<int32_t>(c.grains.size());
    EXPECT_EQ(validation_error(c, box(316.0), n), "");
    c.grains[50000].x += 0.3;  // 0.7 d from its right-hand neighbour
    expect_contains(validation_error(c, box(316.0), n), {"grains 50000 and 50001", "1 pair overlaps more"});
}

TEST(StartConfiguration, PlacementKeepsEveryGrainExactly) {
    const Configuration& start = settled_pile();
    double lowest = 1.0;
    for (const GrainState& g : start.grains) lowest = std::min(lowest, g.z);
    ASSERT_LT(lowest, 0.5);  // pressed into the floor: Pile::add_grain would refuse it
    Pile pile(box(5.0));
    place_configuration(pile, start, "settled pile");
    const Configuration placed = pile.configuration();
    ASSERT_EQ(placed.grains.size(), start.grains.size());
    for (size_t i = 0; i < start.grains.size(); ++i) {
        const GrainState &a = placed.grains[i], &b = start.grains[i];
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.z, b.z);
        EXPECT_EQ(a.theta, b.theta);
        EXPECT_EQ(a.vx, b.vx);
        EXPECT_EQ(a.vz, b.vz);
        EXPECT_EQ(a.omega, b.omega);
    }
    EXPECT_TRUE(placed.contacts.empty());
    EXPECT_EQ(placed.step, 0);
    // The first step forms the contacts afresh from the overlaps: the same pairs as
    // in the settled pile (one step moves a grain at rest by g dt^2 / 2 = 5e-9 d,
    // far less than the smallest overlap), all born together.
    pile.step(1);
    const Configuration after = pile.configuration();
    std::set<std::pair<int32_t, int32_t>> was, now;
    for (const ContactState& k : start.contacts) was.insert({k.i, k.j});
    for (const ContactState& k : after.contacts) now.insert({k.i, k.j});
    EXPECT_EQ(now, was);
    for (const ContactState& k : after.contacts) EXPECT_EQ(k.formed_step, after.contacts.front().formed_step);

    Pile full(box(5.0));
    full.add_grain({1.0, 0.5});
    expect_contains([&] {
        try {
            place_configuration(full, start, "settled pile");
        } catch (const InvalidParameter& e) {
            return std::string(e.what());
        }
        return std::string();
    }(), {"an empty pile to place settled pile into"});
    Pile wide(box(6.0));
    EXPECT_THROW(place_configuration(wide, start, "settled pile"), InvalidParameter);  // box width 5 != 6
}

// For grains inside the box, placement builds the very state Pile::add_grain
// builds: the same hash, and the same trajectory bit for bit.
TEST(StartConfiguration, PlacementIsAddGrainBitForBit) {
    PileContext a(box(5.0));
    DepositionDef dep;
    dep.grain_count = 40;
    dep.seed = 9;
    a.deposit(dep);
    Configuration start = a.pile().configuration();
    Pile b(box(5.0));
    place_configuration(b, start, "dilute start");
    EXPECT_EQ(b.state_hash(), a.pile().state_hash());
    // 2 time units: the grains fall onto each other and the floor.
    a.pile().step(20000);
    b.step(20000);
    EXPECT_GT(b.configuration().contacts.size(), 0u);
    EXPECT_EQ(b.state_hash(), a.pile().state_hash());
}

// Unequal disks: the walls keep each grain's own radius away, two grains overlap
// by R_i + R_j - distance, sizes come one diameter and one mass per grain, and the
// lightest grain must still be resolved by the time step.
TEST(StartConfiguration, ValidationOfUnequalDisksUsesEachGrainsSize) {
    const PileDef def = box(5.0);  // max_overlap 0.1
    Configuration c = three_grains();
    c.diameters = {1.4, 0.8, 1.0};
    c.masses = {1.96, 0.64, 1.0};
    c.grains[0] = {0.61, 0.61, 0.0, 0.0, 0.0, 0.0};  // radius 0.7: 0.09 into the wall and the floor
    c.grains[1] = {1.65, 0.31, 0.0, 0.0, 0.0, 0.0};  // radius 0.4, 1.04 from grain 0: overlap 0.06
    EXPECT_EQ(validation_error(c, def, 3), "");
    Configuration wall = c;
    wall.grains[0].x = 0.55;
    expect_contains(validation_error(wall, def, 3), {"grain 0 (atom id 1) centre (x, z) = (0.55000000000000004, 0.60999999999999999)",
                                                     "at least its radius - max_overlap = " + format_value(0.7 - 0.1) +
                                                         " d from the left wall"});
    Configuration pair = c;
    pair.grains[1].x = 1.55;  // 0.99 apart: overlap 1.1 - 0.99 = 0.11
    const double distance = std::hypot(1.55 - 0.61, 0.31 - 0.61);
    expect_contains(validation_error(pair, def, 3), {"grains 0 and 1 (atom ids 1 and 2) overlap = " +
                                                         format_value(0.7 + 0.4 - distance),
                                                     "their radii 0.69999999999999996 and 0.40000000000000002 d"});
    Configuration half = c;
    half.masses.clear();
    expect_contains(validation_error(half, def, 3), {"start.data: configuration sizes = 3 diameters and 0 masses"});
    Configuration light = c;
    light.masses[1] = 1e-4;  // its contacts would last a few steps of dt = 1e-4
    expect_contains(validation_error(light, def, 3), {"start.data: normal_damping = 300", "m_eff/dt",
                                                      "for its lightest grain, grain 1 (atom id 2) of mass 0.0001 m"});
}

// A polydisperse start is placed as add_grain would build it with each grain's
// GrainInit::diameter and mass: the same hash and the same trajectory, bit for bit.
TEST(StartConfiguration, PlacementOfUnequalDisksIsAddGrainBitForBit) {
    PileContext a(box(5.0));
    DepositionDef dep;
    dep.grain_count = 40;
    dep.seed = 9;
    dep.sizes.kind = SizeDistributionKind::Bidisperse;
    a.deposit(dep);
    const Configuration start = a.pile().configuration();
    ASSERT_EQ(start.diameters.size(), 40u);
    Pile b(box(5.0));
    place_configuration(b, start, "dilute bidisperse start");
    EXPECT_EQ(b.state_hash(), a.pile().state_hash());
    EXPECT_EQ(b.configuration().diameters, start.diameters);
    EXPECT_EQ(b.configuration().masses, start.masses);
    a.pile().step(20000);
    b.step(20000);
    EXPECT_GT(b.configuration().contacts.size(), 0u);
    EXPECT_EQ(b.state_hash(), a.pile().state_hash());
}
