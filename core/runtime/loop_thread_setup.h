#pragma once
// A paced loop's thread set up the one way (a session's, the station check's bare loop), on
// that thread before its first cycle: SCHED_FIFO at the priority asked for, or the highest
// this login is granted when that is lower (realtime_grant.h); pinned to the last CPU; its
// own memory locked (the top of its stack and the regions given), never the whole process.
// What it got, as data and as one plain line for the log, the session's record and its
// report, saying what to do about what it did not get.
#include <cstddef>
#include <span>
#include <string>

#include "core/runtime/memory_lock.h"
#include "core/runtime/memory_region.h"
#include "core/runtime/realtime_grant.h"

namespace exo {

struct LoopThreadSetup {
    int asked = 0;                   // the priority asked for (session.realtime_priority)
    int priority = 0;                // SCHED_FIFO priority obtained; 0: normal scheduling
    std::string scheduling_refused;  // why not (and what to do) when below `asked`
    int cpu = -1;                    // pinned to; -1: not pinned
    bool memory_locked = false;      // every range asked for is locked
    std::size_t locked_bytes = 0;
    std::string lock_refused;
    RealtimeGrant grant;

    bool fifo() const noexcept { return priority > 0; }
    // "real-time scheduling in effect: SCHED_FIFO priority 80 ...; memory locked: ...".
    std::string text() const;
};

// `lock` holds the locks until it goes (the session's end).
LoopThreadSetup setUpLoopThread(int priority, std::span<const MemoryRegion> regions,
                                MemoryLock& lock);

}  // namespace exo
