// Checkpoint formats (arches/checkpoint.h): a format 4 file keeps the chain's CPU
// seconds; a format 3 file (no such field: written by the binaries a study may
// have begun with) is still read, its CPU time unknown (-1), and everything else
// the same. The format 3 file is made from a format 4 one by taking the 8 bytes
// of cpu_seconds out of the payload (found as the one offset where two checkpoints
// that differ in cpu_seconds alone hold the two values), setting the version to 3 and
// recomputing the payload's checksum.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "arches/checkpoint.h"
#include "arches/state_hash.h"
#include "cli_runner.h"
#include "pile_fixture.h"

using namespace arches;
using namespace arches_test;

namespace {

PointCheckpoint sample_checkpoint(double cpu_seconds) {
    arches::testing::PileContext ctx;
    DepositionDef dep;
    dep.grain_count = 30;
    ctx.deposit(dep);
    ctx.pile().step(200);
    PointCheckpoint ck;
    ck.scenario_hash = "0123456789abcdef";
    ck.point = 2;
    ck.replica = 1;
    ck.position.tap = 7;
    ck.taps_csv_bytes = 1234;
    ck.wall_seconds = 56.5;
    ck.particle_steps = 6000;
    ck.cpu_seconds = cpu_seconds;
    ck.pile = ctx.pile().save_state();
    return ck;
}

constexpr size_t kHead = 8 + 4 + 8;  // magic, version, payload length

}  // namespace

TEST(CheckpointVersions, FormatThreeIsReadWithItsCpuTimeUnknown) {
    const fs::path dir = fresh_dir("checkpoint_versions");
    const std::string a = (dir / "a.bin").string(), b = (dir / "b.bin").string();
    write_checkpoint(a, sample_checkpoint(12.25));
    write_checkpoint(b, sample_checkpoint(99.75));
    const PointCheckpoint back = read_checkpoint(a);
    EXPECT_EQ(back.cpu_seconds, 12.25);
    EXPECT_EQ(back.wall_seconds, 56.5);

    const std::string fa = read_bytes(a), fb = read_bytes(b);
    ASSERT_EQ(fa.size(), fb.size());
    uint64_t size = 0;
    std::memcpy(&size, fa.data() + 12, sizeof size);
    std::string payload = fa.substr(kHead, size);
    const std::string payload_b = fb.substr(kHead, size);
    // The one offset holding 12.25 in a's payload and 99.75 in b's: cpu_seconds.
    const double in_a = 12.25, in_b = 99.75;
    size_t start = std::string::npos;
    for (size_t k = 0; k + 8 <= payload.size(); ++k)
        if (std::memcmp(payload.data() + k, &in_a, 8) == 0 && std::memcmp(payload_b.data() + k, &in_b, 8) == 0) {
            ASSERT_EQ(start, std::string::npos) << "two candidate offsets";
            start = k;
        }
    ASSERT_NE(start, std::string::npos) << "cpu_seconds not found in the payload";
    payload.erase(start, 8);
    std::string v3 = fa.substr(0, 8);
    const uint32_t three = 3;
    const uint64_t new_size = payload.size();
    v3.append(reinterpret_cast<const char*>(&three), 4);
    v3.append(reinterpret_cast<const char*>(&new_size), 8);
    v3 += payload;
    const uint64_t sum = detail::StateHasher::of_text(payload);
    v3.append(reinterpret_cast<const char*>(&sum), 8);
    const fs::path old = write_file(dir / "v3.bin", v3);

    const PointCheckpoint r = read_checkpoint(old.string());
    EXPECT_EQ(r.cpu_seconds, -1.0);  // unknown
    EXPECT_EQ(r.wall_seconds, 56.5);
    EXPECT_EQ(r.particle_steps, 6000);
    EXPECT_EQ(r.position.tap, 7);
    EXPECT_EQ(r.replica, 1);
    EXPECT_EQ(r.taps_csv_bytes, 1234u);
    // The pile is the same: written again as format 4, its bytes but the CPU time match a's.
    PointCheckpoint again = r;
    again.cpu_seconds = 12.25;
    const std::string c = (dir / "c.bin").string();
    write_checkpoint(c, again);
    EXPECT_EQ(read_bytes(c), fa);
    // A version beyond the newest is refused, naming both ends of the range.
    std::string v9 = fa;
    v9[8] = 9;
    const fs::path future = write_file(dir / "v9.bin", v9);
    try {
        read_checkpoint(future.string());
        ADD_FAILURE() << "format 9 accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("format version 9, expected 3 to 4"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}
