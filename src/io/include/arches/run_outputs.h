// Writers of a run's per-point outputs (docs/outputs.md). They read plain
// values only (TapRecord, Configuration): output code never changes the
// simulation. Every file a point appends to is append-only, and its length is
// stored in the checkpoint so a resumed run truncates it back and rewrites the
// same bytes.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "arches/configuration.h"
#include "arches/tapping.h"

namespace arches {

/// Header line of taps.csv (with the trailing newline).
std::string tap_table_header();
/// One row of taps.csv; doubles with 17 significant digits (exact round trip).
std::string tap_table_row(const TapRecord& r);

/// One frame of configurations.bin (layout in docs/outputs.md, reader in tools/read_arches.py).
std::string configuration_frame(int32_t point, int32_t tap, double gamma, const Configuration& c);
/// One LAMMPS text dump frame (OVITO opens it directly).
std::string lammps_dump_frame(int32_t tap, const Configuration& c);
/// A legacy VTK polydata file of one configuration (ParaView: Glyph with radius).
std::string vtk_polydata(int32_t tap, const Configuration& c);

/// An append-only file that can be truncated back to a checkpointed length.
class AppendFile {
public:
    /// Opens `path`; truncates it to `keep_bytes` (0 = start empty).
    void open(const std::string& path, uint64_t keep_bytes);
    /// Writes and flushes; on failure the file is cut back to its size before
    /// the call and closed, and the error names it and the reason.
    void append(const std::string& bytes);
    uint64_t size() const { return size_; }
    bool is_open() const { return out_.is_open(); }

private:
    std::string path_;
    std::ofstream out_;
    uint64_t size_ = 0;
};

}  // namespace arches
