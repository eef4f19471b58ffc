#include "hal/can/interface_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace exo::hal {
namespace {

std::string readAll(int fd) {
    char text[128] = {};
    const ssize_t n = pread(fd, text, sizeof text - 1, 0);
    return n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
}

// "10:31" today, "2026-12-16 10:31" on another day.
std::string clockTime(std::time_t t) {
    std::tm then{};
    std::tm today{};
    const std::time_t now = std::time(nullptr);
    localtime_r(&t, &then);
    localtime_r(&now, &today);
    const bool same_day = then.tm_year == today.tm_year && then.tm_yday == today.tm_yday;
    char text[32] = {};
    std::strftime(text, sizeof text, same_day ? "%H:%M" : "%Y-%m-%d %H:%M", &then);
    return text;
}

std::string holderText(const LockHolder& h) {
    if (h.pid <= 0) return "pid not yet written: it has only just taken the lock";
    return fmt::format("pid {}, since {}", h.pid, clockTime(h.since));
}

}  // namespace

std::string lockRuntimeFolder() {
    const char* dir = std::getenv("XDG_RUNTIME_DIR");
    if (dir != nullptr && *dir != '\0' && access(dir, W_OK) == 0) return dir;
    return "/tmp";
}

std::string interfaceLockPath(const std::string& folder, const std::string& interface_name) {
    std::string name = interface_name;
    for (char& c : name) {
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
        if (!plain) c = '_';
    }
    return folder + "/exorehab-can-" + name + ".lock";
}

LockHolder parseLockHolder(const std::string& text) noexcept {
    long pid = 0;
    long long since = 0;
    LockHolder h;
    if (std::sscanf(text.c_str(), "%ld %lld", &pid, &since) == 2 && pid > 0) {
        h.pid = static_cast<pid_t>(pid);
        h.since = static_cast<std::time_t>(since);
    }
    return h;
}

InterfaceLock::InterfaceLock(const std::string& interface_name, const std::string& folder)
    : path_(interfaceLockPath(folder, interface_name)) {
    // No O_TRUNC: the holder's pid stays readable until we hold the lock ourselves.
    bool writable = true;
    fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0 && errno == EACCES) {
        // Another user's file (in a shared /tmp): it still locks, we just cannot sign it.
        writable = false;
        fd_ = open(path_.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    }
    if (fd_ < 0) {
        throw std::runtime_error(fmt::format(
            "{}: cannot open the lock file {} that keeps a second ExoRehab master off the bus: "
            "{} (the folder is $XDG_RUNTIME_DIR when set and writable, else /tmp)",
            interface_name, path_, std::strerror(errno)));
    }
    int rc = 0;
    while ((rc = flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
    }
    if (rc != 0) {
        const int error = errno;
        const std::string text = readAll(fd_);
        close(fd_);
        fd_ = -1;
        if (error == EWOULDBLOCK) {
            throw std::runtime_error(fmt::format(
                "{} is driven by another ExoRehab process ({}; lock {}): one master per bus. "
                "End that session first (simulated sessions, --backend sim or can-emulated, "
                "may run side by side)",
                interface_name, holderText(parseLockHolder(text)), path_));
        }
        throw std::runtime_error(
            fmt::format("{}: cannot lock {}: {}", interface_name, path_, std::strerror(error)));
    }
    if (writable && ftruncate(fd_, 0) == 0) {
        const std::string text = fmt::format("{} {}\n", static_cast<long>(getpid()),
                                             static_cast<long long>(std::time(nullptr)));
        const ssize_t written = pwrite(fd_, text.data(), text.size(), 0);
        (void)written;  // best effort: the lock is what counts, the text only names us
    }
}

InterfaceLock::~InterfaceLock() {
    if (fd_ >= 0) close(fd_);  // releases the flock
}

}  // namespace exo::hal
