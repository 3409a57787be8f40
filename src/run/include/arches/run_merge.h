// Joining the directories of a sharded sweep (`arches run --shard i/n`, see
// arches/shard.h and docs/scale_out.md) into one run directory that is
// byte-identical to a single-process run's, except for the files holding
// wall-clock timings (summary.json, checkpoint.bin).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace arches {

/// The inputs do not form one complete sweep, or OUT cannot be written.
class MergeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Checks that every input directory comes from the same resolved scenario
/// (scenario.resolved.json and its hash in summary.json) and that together
/// they hold every sweep point, finished, exactly once; then copies the point
/// directories into `out` with a merged summary.json. Everything is assembled
/// in a sibling staging directory, `finish(staging_dir)` runs there (the
/// analysis), and only then is it renamed to `out`: on any error `out` is left
/// as it was. `out` must not exist or be an empty directory. Throws MergeError.
void merge_runs(const std::vector<std::string>& inputs, const std::string& out,
                const std::function<void(const std::string& staging_dir)>& finish = {});

}  // namespace arches
