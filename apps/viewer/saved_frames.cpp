#include "saved_frames.h"

#include <cstdio>

#include "arches/errors.h"
#include "demo_scene.h"

namespace arches::viewer {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

SavedFrames read_saved_frames(const std::string& path) {
    SavedFrames saved;
    saved.path = path;
    if (!ends_with(path, ".bin")) {
        ConfigurationFrame last;
        last.config = read_dump_last_frame(path);
        saved.frames.push_back(std::move(last));
        return saved;
    }
    saved.has_taps = true;
    read_configuration_frames(path, [&](const ConfigurationFrame& f) {
        saved.frames.push_back(f);
        saved.frames.back().config.grain_mass = 1.0;  // not stored: reduced units
    });
    if (saved.frames.empty()) throw InvalidParameter("--load", path, "a configurations.bin with at least one frame");
    return saved;
}

size_t frame_index(const SavedFrames& saved, int64_t frame) {
    const int64_t n = static_cast<int64_t>(saved.frames.size());
    if (frame == -1) return static_cast<size_t>(n - 1);
    if (frame < 0 || frame >= n)
        throw InvalidParameter("--frame", std::to_string(frame),
                               "a frame index in [0, " + std::to_string(n - 1) + "] (" + saved.path + " holds " +
                                   std::to_string(n) + (n == 1 ? " frame)" : " frames)"));
    return static_cast<size_t>(frame);
}

std::string describe_frame(const SavedFrames& saved, size_t index) {
    if (!saved.has_taps) return "last frame of a dump";
    const ConfigurationFrame& f = saved.frames.at(index);
    char text[160];
    std::snprintf(text, sizeof text, "frame %zu of %zu: tap %d, Gamma = %.4g", index, saved.frames.size(), f.tap,
                  f.gamma);
    return text;
}

}  // namespace arches::viewer
