#pragma once
// One ExoRehab master per CAN interface on this machine: an exclusive flock(2) on
// <runtime folder>/exorehab-can-<iface>.lock, held for the lock object's lifetime. The
// runtime folder is $XDG_RUNTIME_DIR when it is set and writable, else /tmp. The kernel
// releases the lock with its holder's last descriptor, so a process that died (even by
// SIGKILL) leaves nothing to clean up. After taking it the holder writes its pid and
// start time (Unix seconds) into the file: "4242 1797500000\n", so that a refused
// process can name it. Another PC on the same bus is not seen here (CanExo listens for
// its traffic before its set-up).
#include <sys/types.h>
#include <ctime>
#include <string>

namespace exo::hal {

// $XDG_RUNTIME_DIR when set and writable, else /tmp.
std::string lockRuntimeFolder();

// The lock file of `interface_name` in `folder`. Characters other than letters, digits,
// '.', '-' and '_' become '_'.
std::string interfaceLockPath(const std::string& folder, const std::string& interface_name);

class InterfaceLock {
  public:
    // Takes the lock without waiting. Throws std::runtime_error when another process (or
    // another InterfaceLock in this one) holds it, naming the holder ("can0 is driven by
    // another ExoRehab process (pid 4242, since 10:31)"), or when the file cannot be
    // opened.
    explicit InterfaceLock(const std::string& interface_name,
                           const std::string& folder = lockRuntimeFolder());
    ~InterfaceLock();
    InterfaceLock(const InterfaceLock&) = delete;
    InterfaceLock& operator=(const InterfaceLock&) = delete;

    const std::string& path() const noexcept { return path_; }

  private:
    std::string path_;
    int fd_ = -1;
};

// What a lock file says about its holder; pid 0 when it says nothing readable.
struct LockHolder {
    pid_t pid = 0;
    std::time_t since = 0;
};
LockHolder parseLockHolder(const std::string& text) noexcept;

}  // namespace exo::hal
