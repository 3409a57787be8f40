// Streaming reader of configurations.bin (see arches/configuration_frames.h).
#include "arches/configuration_frames.h"
#include "arches/byte_codec.h"

#include <cstring>
#include <string>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace arches {
namespace {

constexpr size_t kHeaderBytes = 72;   // magic 8, point 4, tap 4, step 8, 5 doubles, 2 counts
constexpr size_t kGrainBytes = 48;    // x, z, theta, vx, vz, omega
constexpr size_t kSizedGrainBytes = 64;  // version 2 (polydisperse): and diameter, mass
constexpr size_t kContactBytes = 96;  // i, j, 8 doubles, formed_step, formed_order, sliding + 7 pad
constexpr int32_t kMaxCount = 100000000;

// "1-3, 5, 7-10": the taps as ranges of consecutive numbers, in file order; beyond
// 12 ranges the first 8 and the last 3 with "..." between.
std::string tap_ranges(const std::vector<int32_t>& taps) {
    std::vector<std::string> ranges;
    for (size_t a = 0; a < taps.size();) {
        size_t b = a;
        while (b + 1 < taps.size() && taps[b + 1] == taps[b] + 1) ++b;
        ranges.push_back(b == a ? std::to_string(taps[a]) : std::to_string(taps[a]) + "-" + std::to_string(taps[b]));
        a = b + 1;
    }
    std::string out;
    for (size_t k = 0; k < ranges.size(); ++k) {
        if (ranges.size() > 12 && k == 8) {
            out += ", ...";
            k = ranges.size() - 3;
        }
        out += (out.empty() ? "" : ", ") + ranges[k];
    }
    return out;
}

}  // namespace

int64_t read_configuration_frames(const std::string& path, const std::function<void(const ConfigurationFrame&)>& frame) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    auto fail = [&](uint64_t offset, const std::string& what) {
        throw std::runtime_error(path + ": at byte " + std::to_string(offset) + ": " + what);
    };
    std::vector<char> buf;
    uint64_t offset = 0;
    int64_t frames = 0;
    ConfigurationFrame f;
    while (true) {
        buf.resize(kHeaderBytes);
        in.read(buf.data(), static_cast<std::streamsize>(kHeaderBytes));
        if (in.gcount() == 0) break;
        if (static_cast<size_t>(in.gcount()) != kHeaderBytes) fail(offset, "truncated frame header (72 bytes expected)");
        const bool sized = std::memcmp(buf.data(), "ARCHCFG2", 8) == 0;
        if (!sized && std::memcmp(buf.data(), "ARCHCFG1", 8) != 0)
            fail(offset, "magic \"ARCHCFG1\" or \"ARCHCFG2\" expected");
        detail::ByteReader h(buf.data() + 8, kHeaderBytes - 8, path + ": truncated frame header");
        f.point = h.get<int32_t>();
        f.tap = h.get<int32_t>();
        Configuration& c = f.config;
        c.step = h.get<int64_t>();
        c.time = h.get<double>();
        f.gamma = h.get<double>();
        c.box_width = h.get<double>();
        c.box_z = h.get<double>();
        c.grain_diameter = h.get<double>();
        const int32_t grains = h.get<int32_t>();
        const int32_t contacts = h.get<int32_t>();
        if (grains < 0 || grains > kMaxCount || contacts < 0 || contacts > kMaxCount)
            fail(offset, "grain/contact counts " + std::to_string(grains) + "/" + std::to_string(contacts) +
                             " (expected 0.." + std::to_string(kMaxCount) + ")");
        const size_t body = (sized ? kSizedGrainBytes : kGrainBytes) * static_cast<size_t>(grains) +
                            kContactBytes * static_cast<size_t>(contacts);
        buf.resize(body);
        in.read(buf.data(), static_cast<std::streamsize>(body));
        if (static_cast<size_t>(in.gcount()) != body)
            fail(offset, "truncated frame (" + std::to_string(body) + " body bytes expected after the header)");
        detail::ByteReader b(buf.data(), body, path + ": truncated frame");
        c.grains.resize(static_cast<size_t>(grains));
        c.diameters.assign(sized ? static_cast<size_t>(grains) : 0, 0.0);
        c.masses.assign(sized ? static_cast<size_t>(grains) : 0, 0.0);
        for (size_t i = 0; i < c.grains.size(); ++i) {
            GrainState& g = c.grains[i];
            g.x = b.get<double>();
            g.z = b.get<double>();
            g.theta = b.get<double>();
            g.vx = b.get<double>();
            g.vz = b.get<double>();
            g.omega = b.get<double>();
            if (sized) {
                c.diameters[i] = b.get<double>();
                c.masses[i] = b.get<double>();
                if (!(c.diameters[i] > 0.0 && c.masses[i] > 0.0))
                    fail(offset, "grain " + std::to_string(i) + ": diameter " + std::to_string(c.diameters[i]) +
                                     " and mass " + std::to_string(c.masses[i]) + " (expected both > 0)");
            }
        }
        c.contacts.resize(static_cast<size_t>(contacts));
        for (ContactState& k : c.contacts) {
            k.i = b.get<int32_t>();
            k.j = b.get<int32_t>();
            k.px = b.get<double>();
            k.pz = b.get<double>();
            k.nx = b.get<double>();
            k.nz = b.get<double>();
            k.overlap = b.get<double>();
            k.zeta = b.get<double>();
            k.normal_force = b.get<double>();
            k.tangential_force = b.get<double>();
            k.formed_step = b.get<int64_t>();
            k.formed_order = b.get<uint64_t>();
            k.sliding = b.get<uint8_t>() != 0;
            b.skip(7);
            // j: a grain, a box wall, or an application body (a b2World embedding's
            // fixture, written by whoever saves a GrainField's configuration()).
            if (k.i < 0 || k.i >= grains || k.j >= grains || (k.j < kRightWall && !is_body_contact(k.j)))
                fail(offset, "contact (" + std::to_string(k.i) + ", " + std::to_string(k.j) +
                                 ") names no grain, wall or body of the frame");
        }
        frame(f);
        offset += kHeaderBytes + body;
        ++frames;
    }
    return frames;
}

ConfigurationFrame read_configuration_frame(const std::string& path, int32_t tap) {
    if (tap < kLastTap)
        throw std::runtime_error(path + ": tap " + std::to_string(tap) + ": expected a tap number >= 0 or -1 (the last frame)");
    ConfigurationFrame found;
    int64_t found_at = -1;  // frame index of the match
    std::vector<int32_t> taps;
    read_configuration_frames(path, [&](const ConfigurationFrame& f) {
        if (f.tap == tap && found_at >= 0)
            throw std::runtime_error(path + ": tap " + std::to_string(tap) + " appears twice (frames " +
                                     std::to_string(found_at) + " and " + std::to_string(taps.size()) +
                                     "): expected one frame per tap");
        if (tap == kLastTap || f.tap == tap) {
            found = f;
            found_at = static_cast<int64_t>(taps.size());
        }
        taps.push_back(f.tap);
    });
    if (taps.empty()) throw std::runtime_error(path + ": no frames (empty file): expected at least one configuration");
    if (found_at < 0)
        throw std::runtime_error(path + ": no frame of tap " + std::to_string(tap) + ": the file holds " +
                                 std::to_string(taps.size()) + " frames, taps " + tap_ranges(taps));
    return found;
}

}  // namespace arches
