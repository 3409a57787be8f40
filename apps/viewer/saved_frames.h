// The recorded frames the viewer can show and replay: every frame of a run's
// configurations.bin (one per recorded tap, with its tap number and Gamma, grains
// and contacts with their formation order, which the live pile keeps), or the
// last frame of a LAMMPS-style dump (grains only, no tap number).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arches/configuration_frames.h"

namespace arches::viewer {

struct SavedFrames {
    std::string path;
    /// In file order. All held in memory (about the file's size: ~100 kB a frame at
    /// N = 512), so that the frame slider switches without re-reading the file.
    std::vector<ConfigurationFrame> frames;
    bool has_taps = false;  ///< false for a dump: tap and gamma are unknown
};

/// A ".bin" name is read as configurations.bin, anything else as a dump. Throws
/// InvalidParameter naming the option (--load), the file and what was expected.
SavedFrames read_saved_frames(const std::string& path);

/// The index in frames of the option --frame: `frame` in [0, n), or -1 for the last
/// frame. Throws InvalidParameter("--frame", frame, "a frame index in [0, n-1] ...").
size_t frame_index(const SavedFrames& saved, int64_t frame);

/// "frame k of n: tap T, Gamma = G" (or "last frame of a dump").
std::string describe_frame(const SavedFrames& saved, size_t index);

}  // namespace arches::viewer
