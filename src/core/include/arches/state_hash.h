// FNV-1a 64, the project's one hash: over the exact bit patterns of the pile's
// state (two runs hash equal only if they are bit-identical), and over bytes of
// text for checkpoint checksums, scenario hashes and benchmark cache stamps.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace arches::detail {

class StateHasher {
public:
    void add_bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t k = 0; k < n; ++k) {
            h_ ^= p[k];
            h_ *= 0x100000001b3ULL;
        }
    }
    void add_text(const std::string& text) { add_bytes(text.data(), text.size()); }
    void add(int64_t v) { add_bytes(&v, sizeof v); }
    void add(uint64_t v) { add_bytes(&v, sizeof v); }
    void add(double v) { add_bytes(&v, sizeof v); }
    void add(const std::vector<double>& v) {
        add(static_cast<uint64_t>(v.size()));
        if (!v.empty()) add_bytes(v.data(), v.size() * sizeof(double));
    }
    uint64_t value() const { return h_; }


    /// FNV-1a 64 of `text` in one call.
    static uint64_t of_text(const std::string& text) {
        StateHasher h;
        h.add_text(text);
        return h.value();
    }

private:
    uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace arches::detail
