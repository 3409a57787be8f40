// Per-chain checkpoints: everything needed to continue a chain (a Gamma point's
// replica) bit for bit.
//
// Binary file (little-endian): magic "ARCHCKPT", format version (uint32),
// payload length (uint64), payload, FNV-1a 64 checksum of the payload. The
// payload holds the scenario hash, the protocol position (tap, detector state),
// the per-tap records so far, the lengths of the point's append-only output
// files, and the pile's full PileState (positions, velocities, forces,
// tangential springs, formation steps and order). Written atomically: a
// temporary file in the same directory, fsync, then rename.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "arches/pile.h"
#include "arches/tapping.h"

namespace arches {

// 2: PileState::storage_order appended (the engine re-sorts grains in memory).
// 3: the replica index after the point index; TapRecord gained the bond order
//    and the wall loads.
// 4: cpu_seconds after particle_steps. Format 3 files are still read (their
//    cpu_seconds is unknown, -1), so a study started before it can be merged.
constexpr uint32_t kCheckpointVersion = 4;
constexpr uint32_t kOldestReadableCheckpointVersion = 3;

struct PointCheckpoint {
    std::string scenario_hash;
    int32_t point = 0;                    ///< Gamma point k of the chain
    int32_t replica = 0;                  ///< replica r of the chain
    PointRunner::Position position;
    std::vector<TapRecord> records;       ///< every settled tap so far
    uint64_t taps_csv_bytes = 0;          ///< lengths of the append-only outputs
    uint64_t configurations_bytes = 0;
    uint64_t dump_bytes = 0;
    double wall_seconds = 0.0;            ///< compute time spent on this point so far [s]
    int64_t particle_steps = 0;           ///< N x steps simulated so far
    /// CPU time of the threads that ran this chain so far, summed over sessions [s];
    /// negative when unknown (a chain begun with a format 3 checkpoint).
    double cpu_seconds = 0.0;
    PileState pile;
};

/// Atomic write (temporary file + fsync + rename). Throws std::runtime_error.
void write_checkpoint(const std::string& path, const PointCheckpoint& ck);
/// Throws std::runtime_error naming the file on a bad magic, version or checksum.
/// Reads formats kOldestReadableCheckpointVersion to kCheckpointVersion.
PointCheckpoint read_checkpoint(const std::string& path);

/// Writes `text` to `path` atomically (temporary file + fsync + rename).
void write_file_atomically(const std::string& path, const std::string& text);

/// Writes several files of `dir` as one: every temporary first, then the
/// renames in the order given, so that a failure (named by its file) before the
/// first rename changes nothing, and no temporary is ever left behind. Put the
/// file whose presence means "all written" first.
void write_files_atomically(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace arches
