// flock(2)-based exclusive lock of a run directory (see arches/run_lock.h).
#include "arches/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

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

}  // namespace

RunDirectoryLock::RunDirectoryLock(const std::string& dir, const std::string& command, Mode mode)
    : exclusive_(mode == Mode::Exclusive) {
    const std::string path = dir + "/" + kFileName;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0 && !exclusive_ && errno == EACCES) fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot create the run directory's lock file: " + std::strerror(errno));
    if (::flock(fd_, (exclusive_ ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
        const int err = errno;
        std::string holder = holder_of(fd_);
        ::close(fd_);
        fd_ = -1;
        if (err != EWOULDBLOCK)
            throw std::runtime_error(path + ": cannot lock the run directory: " + std::strerror(err));
        const size_t space = holder.find(' ');
        const std::string who = holder.empty() ? "another arches process (PID not yet recorded)"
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

RunDirectoryLock::~RunDirectoryLock() {
    if (fd_ < 0) return;
    if (exclusive_ && ::ftruncate(fd_, 0) != 0) {
        // An unreadable PID in a released lock misleads nobody: the lock itself is free.
    }
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
}

}  // namespace arches
