#pragma once
// The real-time loop's own memory locked in RAM, and nothing else of the process (the way
// PipeWire locks its buffers rather than the whole process): the top of the loop thread's
// stack, its rings and whatever else it names, page-aligned, with mlock(2), which also
// makes every page resident so that the first cycles take no page faults. Unlocked when the
// object goes (the session's end). Ranges that do not fit RLIMIT_MEMLOCK (without
// CAP_IPC_LOCK) are left unlocked and named in why_not(). Not real-time: take it before the
// loop's first cycle.
#include <cstddef>
#include <string>
#include <vector>

#include "core/runtime/memory_region.h"

namespace exo {

// How much of its stack the loop locks: its deepest call chain uses a few kB; the rest of
// the 8 MB default stack is never touched.
inline constexpr std::size_t kLoopStackLockBytes = 256 * 1024;

class MemoryLock {
  public:
    MemoryLock() = default;
    ~MemoryLock();
    MemoryLock(const MemoryLock&) = delete;
    MemoryLock& operator=(const MemoryLock&) = delete;

    // Locks the pages that hold [data, data + bytes); false (and why_not() says why) when
    // refused. `what` names the range in the refusal ("the telemetry ring").
    bool lock(const MemoryRegion& region, const char* what);
    // The top `bytes` of the calling thread's stack (where it runs now and below).
    bool lockOwnStack(std::size_t bytes, const char* what = "the loop's stack");
    void unlockAll() noexcept;

    std::size_t lockedBytes() const noexcept { return locked_bytes_; }
    // Empty when everything asked for was locked.
    const std::string& whyNot() const noexcept { return why_not_; }

  private:
    std::vector<MemoryRegion> locked_;  // page-aligned
    std::size_t locked_bytes_ = 0;
    std::string why_not_;
};

// VmRSS and VmLck of this process (/proc/self/status), bytes; 0 when unreadable.
struct ProcessMemory {
    std::size_t resident = 0;
    std::size_t locked = 0;
};
ProcessMemory processMemory();

}  // namespace exo
