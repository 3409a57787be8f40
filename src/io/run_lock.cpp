// flock(2)-based exclusive lock of a run directory (see arches/run_lock.h).
#include "arches/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace arches {
namespace {

// What the holder wrote into the lock file ("PID command"), trimmed.
std::string holder_of(int fd) {
    char buf[256] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

// How long a loser waits for an exclusive holder to record its PID (it does so
// right after it takes the lock) before it names no PID.
constexpr std::chrono::milliseconds kPidWait{2000};

}  // namespace

RunDirectoryLock::RunDirectoryLock(const std::string& dir, const std::string& command, Mode mode)
    : exclusive_(mode == Mode::Exclusive) {
    const std::string path = dir + "/" + kFileName;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0 && !exclusive_ && (errno == EACCES || errno == EROFS)) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        // A read-only directory without a lock file: no writer can hold it (a run
        // creates the file first), so a reader needs none.
        if (fd_ < 0 && errno == ENOENT) return;
    }
    if (fd_ < 0) throw std::runtime_error(path + ": cannot create the run directory's lock file: " + std::strerror(errno));
    // The holder's PID is in the file only from just after its flock until just
    // before its unlock, and readers (Shared) record none: a loser that finds the
    // file empty retries the lock, asks whether only readers hold it, and waits a
    // little for a writer's PID, so that its message names the holder (two runs
    // started together on an empty directory would otherwise often race into
    // "PID not yet recorded").
    const auto give_up = std::chrono::steady_clock::now() + kPidWait;
    std::string holder;
    bool readers = false;
    int err = 0;
    for (;;) {
        if (::flock(fd_, (exclusive_ ? LOCK_EX : LOCK_SH) | LOCK_NB) == 0) {
            err = 0;
            break;
        }
        err = errno;
        if (err == EINTR) continue;
        if (err != EWOULDBLOCK) break;
        holder = holder_of(fd_);
        if (!holder.empty()) break;
        if (exclusive_ && ::flock(fd_, LOCK_SH | LOCK_NB) == 0) {
            // No writer holds it: readers do (or the holder has just let go).
            if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
                err = 0;
                break;
            }
            ::flock(fd_, LOCK_UN);
            readers = true;
            break;
        }
        if (std::chrono::steady_clock::now() >= give_up) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (err != 0) {
        ::close(fd_);
        fd_ = -1;
        if (err != EWOULDBLOCK)
            throw std::runtime_error(path + ": cannot lock the run directory: " + std::strerror(err));
        if (readers)
            throw RunLockError(dir + ": the run directory is being read by another arches process (arches merge or "
                                     "arches analyze, which record no PID in " + path + "); wait for it to finish or stop it");
        const size_t space = holder.find(' ');
        const std::string who = holder.empty() ? "another process that recorded no PID in " + path
                                               : "PID " + holder.substr(0, space) +
                                                     (space == std::string::npos ? "" : " (" + holder.substr(space + 1) + ")");
        throw RunLockError(dir + ": the run directory is in use by " + who + "; wait for it to finish or stop it");
    }
    if (exclusive_) {
        const std::string me = std::to_string(::getpid()) + " " + command + "\n";
        if (::ftruncate(fd_, 0) == 0) {
            const ssize_t w = ::pwrite(fd_, me.data(), me.size(), 0);
            (void)w;  // the PID only improves a loser's message
        }
    }
}

RunDirectoryLock::Writer RunDirectoryLock::current_writer(const std::string& dir) {
    Writer w;
    const int fd = ::open((dir + "/" + kFileName).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return w;  // no lock file: nothing ever ran there
    const std::string holder = holder_of(fd);
    // Empty: released (or a writer in the microseconds before it records itself).
    if (!holder.empty()) {
        int r;
        do {
            r = ::flock(fd, LOCK_SH | LOCK_NB);
        } while (r != 0 && errno == EINTR);
        if (r == 0) {
            ::flock(fd, LOCK_UN);  // free: the recorded PID is a killed writer's
        } else if (errno == EWOULDBLOCK) {
            const size_t space = holder.find(' ');
            w.pid = std::strtol(holder.c_str(), nullptr, 10);
            if (w.pid <= 0) w.pid = -1;  // held, but its record is not a PID
            w.command = space == std::string::npos ? std::string() : holder.substr(space + 1);
        }
    }
    ::close(fd);
    return w;
}

RunDirectoryLock::~RunDirectoryLock() {
    if (fd_ < 0) return;
    if (exclusive_ && ::ftruncate(fd_, 0) != 0) {
        // An unreadable PID in a released lock misleads nobody: the lock itself is free.
    }
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
}

}  // namespace arches
