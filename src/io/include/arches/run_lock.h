// A lock on a run directory, so that two processes never write the same run
// and none reads a run while it is written: `arches run` (new or --resume) and
// `arches analyze` writing into a run take it exclusive, `arches merge` (on its
// inputs) and `arches analyze --out elsewhere` shared, and a second process gets
// a one-line error naming the holder instead of interleaving its taps with the
// first one's.
//
// The lock is flock(2) on DIR/.arches.lock, held while the RunDirectoryLock
// lives; the kernel releases it when the process dies, so a killed run never
// leaves a stale lock. The holder writes "PID command" into the file so that a
// loser can name it; the file is emptied (not removed: removing a lock file
// races with a process that has just opened it) when the lock is released, so
// a finished run directory holds an empty .arches.lock.
#pragma once

#include <stdexcept>
#include <string>

namespace arches {

/// Another process holds the directory.
class RunLockError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class RunDirectoryLock {
public:
    static constexpr const char* kFileName = ".arches.lock";
    enum class Mode { Exclusive, Shared };

    /// Locks the existing directory `dir` for `command` (e.g. "arches run"); a
    /// Shared lock (readers such as merge's inputs) excludes only exclusive
    /// holders; in a read-only directory (or file system) it opens the lock file
    /// read-only, and takes none if there is none (no writer can hold it).
    /// Throws RunLockError naming the holder if it is taken (an
    /// exclusive holder by the PID it recorded; a loser that finds no PID yet
    /// waits up to 2 s for it), or std::runtime_error if the lock file cannot be
    /// created.
    RunDirectoryLock(const std::string& dir, const std::string& command, Mode mode = Mode::Exclusive);
    ~RunDirectoryLock();
    RunDirectoryLock(const RunDirectoryLock&) = delete;

    /// Who writes `dir` now, without waiting for it or blocking it: the PID and
    /// command an exclusive holder recorded, if it still holds the lock (pid 0: no
    /// writer; -1: a writer whose record is not a PID). A holder killed with SIGKILL leaves its PID in the file but not the
    /// lock, so the recorded PID alone is not trusted (after a reboot another
    /// process may have it): a recorded PID is confirmed by a non-blocking shared
    /// flock, taken and dropped at once, which fails only while a writer holds it.
    struct Writer {
        long pid = 0;
        std::string command;
    };
    static Writer current_writer(const std::string& dir);
    RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

private:
    int fd_ = -1;
    bool exclusive_ = true;
};

}  // namespace arches
