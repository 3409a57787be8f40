// How far a run directory has got, read from what it has written (summary.json,
// scenario.resolved.json) and from its lock: `arches status`. A long study runs as
// shards over several sittings, and summary.json says "running" both while a
// process runs it and after that process was killed (docs/outputs.md): only the
// directory's lock (arches/run_lock.h) tells the two apart. Nothing is written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace arches {

/// One chain (point, replica) of the directory's own share of the sweep.
struct ChainProgress {
    double gamma = 0.0;         ///< the point's Gamma [-]
    int32_t replica = 0;
    std::string status;         ///< summary.json's: pending, running, done, failed
    /// Settled taps so far, the deposition included [taps]: summary.json's count, or
    /// for a chain not done the rows of its taps.csv if more (summary.json is
    /// rewritten at checkpoints; a killed chain settles the rows after its last
    /// checkpoint again when resumed).
    int64_t settled = 0;
    int64_t planned = 0;        ///< 1 + taps_discard + taps_record [taps]
    int64_t capped = 0;         ///< taps that hit equilibrium.max_settle_time [taps]
    double cpu_seconds = 0.0;   ///< the CPU clock of the thread that ran it [s]; 0 if not recorded
    int64_t timed = 0;          ///< the settled taps summary.json counted with cpu_seconds [taps]
    /// Its small outputs alone resume it on another machine (docs/outputs.md, "A run
    /// that goes on on another machine"): it has recorded nothing yet, or it kept
    /// checkpoint.discarded.bin. Otherwise, copied without configurations.bin, it would
    /// run again from its deposition.
    bool movable = true;
};

struct RunProgress {
    std::string directory;
    /// complete | running | stopped | interrupted | failed. "stopped": summary.json
    /// says running but no process holds the directory (killed, or its machine went
    /// away): `arches run ... --resume` continues it exactly.
    std::string state;
    std::string message;        ///< summary.json's message of a failed or interrupted run
    long writer_pid = 0;        ///< the running process (state running), else 0
    std::string writer_command; ///< what it recorded it is ("arches run", "arches analyze")
    std::string shard;          ///< "i/n", or empty for a whole run (summary.json's "0/1")
    /// summary.json's physics_fingerprint ("" if the run has none), and this build's on
    /// the run's resolved scenario ("" if it could not be computed): where they differ,
    /// `--resume` with this build is refused (arches/physics_fingerprint.h).
    std::string recorded_fingerprint, build_fingerprint;
    /// Likewise summary.json's box_motion_fingerprint and this machine's ("" if none).
    std::string recorded_box_motion, build_box_motion;
    std::vector<ChainProgress> chains;  ///< this directory's chains, in point then replica order

    int64_t settled() const;
    int64_t planned() const;
    int64_t capped() const;
    double cpu_seconds() const;
    /// CPU s per settled tap over the chains that recorded CPU time, from summary.json's
    /// counts (the taps its cpu_seconds paid for) [CPU s]; 0 if none did.
    double cpu_per_tap() const;
    /// The taps cpu_per_tap() is measured over [taps].
    int64_t timed_taps() const;
};

/// Reads `dir`. Throws std::runtime_error naming the file and what is wrong if `dir`
/// is not a run directory (no summary.json or scenario.resolved.json, or not JSON).
/// With `fingerprint`, also computes this build's physics fingerprint of a run that
/// is not complete (tens of ms).
RunProgress read_run_progress(const std::string& dir, bool fingerprint = true);

}  // namespace arches
