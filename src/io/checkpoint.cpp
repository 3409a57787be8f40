// Binary checkpoint format with version and checksum, written atomically.
#include "arches/checkpoint.h"
#include "arches/state_hash.h"
#include "arches/byte_codec.h"
#include "arches/pile_state_codec.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>

namespace arches {
namespace {

constexpr char kMagic[8] = {'A', 'R', 'C', 'H', 'C', 'K', 'P', 'T'};

}  // namespace

namespace {

// Writes `text` to path.tmp with fsync; on failure removes it and throws naming `path`.
void write_temporary(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    auto fail = [&](int fd, const std::string& what) {
        const int err = errno;
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        throw std::runtime_error(path + ": " + what + ": " + std::strerror(err));
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) fail(-1, "cannot create " + tmp);
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
        if (w < 0) {
            if (errno == EINTR) continue;
            fail(fd, "write failed");
        }
        done += static_cast<size_t>(w);
    }
    if (::fsync(fd) != 0) fail(fd, "fsync failed");
    if (::close(fd) != 0) fail(-1, "close failed");
}

void rename_temporary(const std::string& path) {
    const std::string tmp = path + ".tmp";
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw std::runtime_error(path + ": rename failed: " + std::strerror(err));
    }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
    // Errors name `path` (the file the user knows) and leave no temporary behind.
    write_temporary(path, text);
    rename_temporary(path);
}

void write_files_atomically(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<std::string> written;
    auto remove_temporaries = [&](size_t from) {
        for (size_t k = from; k < written.size(); ++k) ::unlink((written[k] + ".tmp").c_str());
    };
    try {
        for (const auto& [name, text] : files) {
            const std::string path = dir + "/" + name;
            write_temporary(path, text);
            written.push_back(path);
        }
    } catch (...) {
        remove_temporaries(0);
        throw;
    }
    for (size_t k = 0; k < written.size(); ++k) {
        try {
            rename_temporary(written[k]);
        } catch (...) {
            remove_temporaries(k + 1);
            throw;
        }
    }
}

void write_checkpoint(const std::string& path, const PointCheckpoint& ck) {
    detail::ByteWriter w;
    w.put_string(ck.scenario_hash);
    w.put(ck.point);
    w.put(ck.replica);
    w.put(ck.position.tap);
    w.put<uint8_t>(ck.position.done ? 1 : 0);
    w.put(ck.position.births_at_start);
    w.put(ck.position.deaths_at_start);
    w.put(ck.position.detector);
    w.put_vector(ck.records);
    w.put(ck.taps_csv_bytes);
    w.put(ck.configurations_bytes);
    w.put(ck.dump_bytes);
    w.put(ck.wall_seconds);
    w.put(ck.particle_steps);
    w.put(ck.cpu_seconds);
    detail::put_pile_state(w, ck.pile);
    const std::string& payload = w.bytes();
    std::string file(kMagic, sizeof kMagic);
    detail::ByteWriter head;
    head.put(kCheckpointVersion);
    head.put<uint64_t>(payload.size());
    file += head.bytes();
    file += payload;
    detail::ByteWriter tail;
    tail.put(detail::StateHasher::of_text(payload));
    file += tail.bytes();
    write_file_atomically(path, file);
}

PointCheckpoint read_checkpoint(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open checkpoint");
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t head = sizeof kMagic + sizeof(uint32_t) + sizeof(uint64_t);
    if (file.size() < head + sizeof(uint64_t) || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
        throw std::runtime_error(path + ": not an arches checkpoint");
    uint32_t version;
    uint64_t size;
    std::memcpy(&version, file.data() + sizeof kMagic, sizeof version);
    std::memcpy(&size, file.data() + sizeof kMagic + sizeof version, sizeof size);
    if (version < kOldestReadableCheckpointVersion || version > kCheckpointVersion)
        throw std::runtime_error(path + ": checkpoint format version " + std::to_string(version) + ", expected " +
                                 std::to_string(kOldestReadableCheckpointVersion) + " to " +
                                 std::to_string(kCheckpointVersion));
    if (file.size() != head + size + sizeof(uint64_t)) throw std::runtime_error(path + ": checkpoint truncated");
    const std::string payload = file.substr(head, size);
    uint64_t sum;
    std::memcpy(&sum, file.data() + head + size, sizeof sum);
    if (sum != detail::StateHasher::of_text(payload)) throw std::runtime_error(path + ": checkpoint checksum mismatch (corrupt file)");
    detail::ByteReader r(payload.data(), payload.size(), path + ": checkpoint truncated");
    PointCheckpoint ck;
    ck.scenario_hash = r.get_string();
    ck.point = r.get<int32_t>();
    ck.replica = r.get<int32_t>();
    ck.position.tap = r.get<int32_t>();
    ck.position.done = r.get<uint8_t>() != 0;
    ck.position.births_at_start = r.get<int64_t>();
    ck.position.deaths_at_start = r.get<int64_t>();
    ck.position.detector = r.get<EquilibriumDetector::State>();
    ck.records = r.get_vector<TapRecord>();
    ck.taps_csv_bytes = r.get<uint64_t>();
    ck.configurations_bytes = r.get<uint64_t>();
    ck.dump_bytes = r.get<uint64_t>();
    ck.wall_seconds = r.get<double>();
    ck.particle_steps = r.get<int64_t>();
    ck.cpu_seconds = version >= 4 ? r.get<double>() : -1.0;
    ck.pile = detail::get_pile_state(r);
    if (!r.at_end()) throw std::runtime_error(path + ": checkpoint has trailing bytes");
    return ck;
}

}  // namespace arches
