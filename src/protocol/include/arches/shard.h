// A shard of a sweep: process i of n runs the sweep points k with k % n == i
// (round robin, so neighbouring Gamma points, which cost about the same, land
// in different processes). `arches merge` joins the shards' directories.
#pragma once

#include <cstddef>
#include <string>

namespace arches {

struct Shard {
    int index = 0;  ///< i, 0 <= i < count [-]
    int count = 1;  ///< n, number of processes the sweep is split over [-]

    bool contains(size_t point) const { return static_cast<int>(point % static_cast<size_t>(count)) == index; }
    bool whole() const { return count == 1; }
    std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "i/n"; throws InvalidParameter naming `option` (e.g. "--shard"), the
/// value and the expected form.
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

}  // namespace arches
