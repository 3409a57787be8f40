// A chain of a sweep: replica r of Gamma point k, one Markov chain of taps
// from its own start (a fresh deposition by default).
//
// The statistics of a Gamma point come from its M replicas: each replica's
// recorded taps are correlated with each other (the pile remembers the
// previous packing), but the replicas are independent, so the spread of their
// means measures the error of the point (docs/outputs.md, "Replicas").
//
// Chains are numbered replica-major, c = r * P + k for P points, so that a
// sweep (or a shard of it) finishes a whole set of Gamma points before it
// starts on the next replica, and round-robin shards (c % n == i) spread the
// Gamma points, which cost about the same, over the processes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace arches {

struct ChainId {
    size_t point = 0;     ///< Gamma point k (index into the sweep's Gamma list)
    int32_t replica = 0;  ///< replica r, 0 <= r < M

    bool operator==(const ChainId& o) const { return point == o.point && replica == o.replica; }
    bool operator!=(const ChainId& o) const { return !(*this == o); }
};

/// Index c = r * points + k of a chain.
inline size_t chain_index(const ChainId& id, size_t points) {
    return static_cast<size_t>(id.replica) * points + id.point;
}
/// The chain of index c.
inline ChainId chain_at(size_t index, size_t points) {
    return {index % points, static_cast<int32_t>(index / points)};
}

/// "point_007" (the Gamma point's directory in a run directory).
std::string point_directory_name(size_t point);
/// "point_007/replica_002" (the chain's directory, relative to the run directory).
std::string chain_directory_name(const ChainId& id);
/// "point 7 (Gamma = 4.93), replica 2": how messages name a chain.
std::string chain_label(const ChainId& id, double gamma);

}  // namespace arches
