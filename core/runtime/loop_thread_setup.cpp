#include "core/runtime/loop_thread_setup.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/runtime/realtime_setup.h"

namespace exo {
namespace {

std::string megabytes(std::size_t bytes) {
    return fmt::format("{:.1f} MB", static_cast<double>(bytes) / (1024.0 * 1024.0));
}

std::string grantedBy(const RealtimeGrant& g) {
    return g.cap_sys_nice ? "granted by CAP_SYS_NICE"
                          : fmt::format(
                                "this login may take up to {} (RLIMIT_RTPRIO, the '{}' "
                                "group's rule)",
                                g.rtprio_limit, kRealtimeGroup);
}

}  // namespace

LoopThreadSetup setUpLoopThread(int priority, std::span<const MemoryRegion> regions,
                                MemoryLock& lock) {
    LoopThreadSetup s;
    s.grant = queryRealtimeGrant();
    s.asked = priority;
    const int within = std::min(priority, s.grant.maxPriority());
    if (within <= 0) {
        s.scheduling_refused = realtimeAdviceText(s.grant);
    } else if (std::string why; useFifoScheduling(within, why)) {
        s.priority = within;
    } else {
        s.scheduling_refused = why +
                               " (this login is granted it, but the kernel refused: a "
                               "container or a control group without real-time time?)";
    }
    s.cpu = pinToLastCpu();
    bool all = lock.lockOwnStack(kLoopStackLockBytes);
    for (const MemoryRegion& r : regions) all = lock.lock(r, "the loop's rings") && all;
    s.memory_locked = all;
    s.locked_bytes = lock.lockedBytes();
    if (!all) {
        s.lock_refused = lock.whyNot();
        if (!s.grant.cap_ipc_lock) {
            s.lock_refused +=
                fmt::format(" (this login may lock {}", s.grant.memlock_limit == UINT64_MAX
                                                            ? std::string("any amount")
                                                            : megabytes(s.grant.memlock_limit));
            const std::string advice = realtimeAdviceText(s.grant);
            s.lock_refused += advice.empty() ? ")" : "; " + advice + ")";
        }
    }
    return s;
}

std::string LoopThreadSetup::text() const {
    std::string t;
    if (priority > 0) {
        t = fmt::format("real-time scheduling in effect: SCHED_FIFO priority {}", priority);
        if (priority < asked) {
            t += fmt::format(", below the {} asked for ({})", asked, grantedBy(grant));
        } else if (grant.cap_sys_nice) {
            t += " (granted by CAP_SYS_NICE)";
        } else {
            t += fmt::format(" (the '{}' group's rule allows up to {})", kRealtimeGroup,
                             grant.rtprio_limit);
        }
    } else {
        t = "real-time scheduling NOT in effect (normal scheduling: other programs may hold the "
            "loop up): " +
            scheduling_refused;
    }
    t += memory_locked
             ? fmt::format("; the loop's memory locked ({}: its stack{})", megabytes(locked_bytes),
                           locked_bytes > kLoopStackLockBytes ? " and rings" : "")
             : "; the loop's memory NOT all locked: " + lock_refused;
    t += cpu >= 0 ? fmt::format("; pinned to CPU {}", cpu) : std::string("; not pinned");
    return t;
}

}  // namespace exo
