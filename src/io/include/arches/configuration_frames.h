// Reader of configurations.bin, the recorded static configurations that
// `arches run` writes (one frame per recorded tap; writer:
// configuration_frame() in arches/run_outputs.h, layout in docs/outputs.md).
// Frames are streamed one at a time: a point of N = 2048 grains and 500 taps
// holds ~200 MB of frames.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "arches/configuration.h"

namespace arches {

struct ConfigurationFrame {
    int32_t point = 0;     ///< sweep index
    int32_t tap = 0;       ///< tap number (1-based, discarded taps included)
    double gamma = 0.0;    ///< tap intensity of the point [-]
    Configuration config;  ///< grain_mass is not stored: 1 m (reduced units)
};

/// Calls `frame` for every frame of the file in order; returns the number of
/// frames. Throws std::runtime_error naming the file, the byte offset and what
/// was expected (bad magic, truncated frame, implausible counts).
int64_t read_configuration_frames(const std::string& path, const std::function<void(const ConfigurationFrame&)>& frame);

/// read_configuration_frame(path, kLastTap) returns the file's last frame.
constexpr int32_t kLastTap = -1;

/// The frame of tap number `tap` (ConfigurationFrame::tap), or the last frame for
/// kLastTap, streaming the file with read_configuration_frames (the whole file is
/// read, so damage anywhere in it is reported). Throws std::runtime_error naming
/// the file: missing or truncated (the reader's messages), no frames, a tap that
/// is not in the file (the message lists the taps it holds, as ranges, abbreviated
/// beyond a dozen), a tap that appears twice, a tap below -1.
ConfigurationFrame read_configuration_frame(const std::string& path, int32_t tap);

}  // namespace arches
