#include "core/runtime/bare_loop.h"

#include <cmath>
#include <thread>

#include "core/runtime/loop_pacer.h"

namespace exo {
namespace {

void loop(const BareLoopOptions& o, BareLoopResult& r) {
    MemoryLock lock;
    r.setup = setUpLoopThread(o.priority, {}, lock);
    LoopPacer pacer(o.period, true, o.wake_spin_us * 1e-6);
    TimingStats latency, period;
    ControlTimingMonitor monitor(o.limits, o.period);
    const auto cycles = static_cast<std::uint64_t>(std::llround(o.duration / o.period));
    const auto stall_cycle = o.stall_at_s >= 0.0
                                 ? static_cast<std::uint64_t>(std::llround(o.stall_at_s / o.period))
                                 : cycles + 1;
    pacer.start();
    double last = 0.0;
    std::uint64_t k = 0;
    for (; k < cycles; ++k) {
        if (o.cancel != nullptr && o.cancel->load(std::memory_order_relaxed)) break;
        const WakeUp w = pacer.waitNextCycle();
        latency.add((w.woke - w.deadline) * 1e6);
        if (k > 0) {
            period.add((w.woke - last) * 1e6);
            monitor.onGap(w.woke - last);  // what a session's control gap would have been
        }
        last = w.woke;
        if (w.overrun) r.overruns += static_cast<std::uint64_t>(1 + w.skipped);
        if (k == stall_cycle) {  // the machine held the thread, as a busy PC does
            const double until = monotonicSeconds() + o.stall_hold_s;
            while (monotonicSeconds() < until) {
            }
        }
    }
    r.cycles = k;
    r.wakeup_latency_us = latency.figures();
    r.period_us = period.figures();
    r.gaps = monitor.figures();
}

}  // namespace

BareLoopResult runBareLoop(const BareLoopOptions& options) {
    BareLoopResult result;
    std::thread thread([&] { loop(options, result); });
    thread.join();
    return result;
}

}  // namespace exo
