// Plain-data byte encoding shared by the binary files (checkpoint.bin,
// configurations.bin): values are appended and read back as their in-memory
// bytes (little-endian on x86-64), vectors and strings with a uint64 count.
// Used by the io writers and by the benchmark's cache of settled piles.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace arches::detail {

class ByteWriter {
public:
    void reserve(size_t n) { out_.reserve(n); }
    template <class T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <class T>
    void put_vector(const std::vector<T>& v) {
        put<uint64_t>(v.size());
        for (const T& x : v) put(x);
    }
    void put_string(const std::string& s) {
        put<uint64_t>(s.size());
        out_ += s;
    }
    void put_raw(const char* data, size_t n) { out_.append(data, n); }
    void pad(size_t n) { out_.append(n, '\0'); }
    const std::string& bytes() const { return out_; }
    std::string take() { return std::move(out_); }

private:
    std::string out_;
};

/// Reads what ByteWriter wrote from [data, data + size). Reading past the end
/// throws std::runtime_error(truncated_message).
class ByteReader {
public:
    ByteReader(const char* data, size_t size, std::string truncated_message)
        : data_(data), size_(size), truncated_(std::move(truncated_message)) {}
    template <class T>
    T get() {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        T v;
        need(sizeof(T));
        std::memcpy(&v, data_ + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    template <class T>
    std::vector<T> get_vector() {
        const uint64_t n = get<uint64_t>();
        need(n * sizeof(T));
        std::vector<T> v(n);
        for (auto& x : v) x = get<T>();
        return v;
    }
    std::string get_string() {
        const uint64_t n = get<uint64_t>();
        need(n);
        std::string s(data_ + pos_, n);
        pos_ += n;
        return s;
    }
    void skip(size_t n) {
        need(n);
        pos_ += n;
    }
    bool at_end() const { return pos_ == size_; }

private:
    void need(uint64_t n) const {
        if (n > size_ - pos_) throw std::runtime_error(truncated_);
    }
    const char* data_;
    size_t size_;
    std::string truncated_;
    size_t pos_ = 0;
};

}  // namespace arches::detail
