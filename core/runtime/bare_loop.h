#pragma once
// The bare loop: a thread set up as a session's (loop_thread_setup.h) that only sleeps to the
// same absolute deadlines, so the machine's own wake-up latency and stalls show without any
// control work: `timing-baseline` and the station check before a session (services/station).
// Its gaps (from one wake-up to the next) are graded as a session grades its control gaps.
#include <atomic>
#include <cstdint>

#include "core/runtime/control_timing.h"
#include "core/runtime/loop_thread_setup.h"
#include "core/runtime/session_params.h"
#include "core/runtime/timing_stats.h"

namespace exo {

struct BareLoopOptions {
    double duration = 10.0;  // s
    double period = 0.001;   // s
    double wake_spin_us = 0.0;
    int priority = 80;    // SCHED_FIFO, within what this login is granted
    SafetyLimits limits;  // stall_warning and max_control_gap grade the gaps
    // For tests: the thread held `stall_hold_s` at `stall_at_s` into the loop (none: < 0).
    double stall_at_s = -1.0;
    double stall_hold_s = 0.0;
    const std::atomic<bool>* cancel = nullptr;  // set: the loop ends at its next wake-up
};

struct BareLoopResult {
    std::uint64_t cycles = 0;
    TimingFigures wakeup_latency_us;
    TimingFigures period_us;
    std::uint64_t overruns = 0;  // deadlines missed (late or skipped)
    ControlTimingFigures gaps;
    LoopThreadSetup setup;
};

// Blocks for `duration` on a thread of its own; the caller's thread is left as it was.
BareLoopResult runBareLoop(const BareLoopOptions& options);

}  // namespace exo
