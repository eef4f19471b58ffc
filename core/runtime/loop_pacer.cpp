#include "core/runtime/loop_pacer.h"

#include <cerrno>
#include <cmath>
#include <ctime>

namespace exo {
namespace {

timespec toTimespec(double seconds) noexcept {
    timespec ts;
    ts.tv_sec = static_cast<time_t>(std::floor(seconds));
    ts.tv_nsec = static_cast<long>((seconds - std::floor(seconds)) * 1e9);
    if (ts.tv_nsec >= 1000000000L) {
        ts.tv_sec += 1;
        ts.tv_nsec -= 1000000000L;
    }
    return ts;
}

}  // namespace

double monotonicSeconds() noexcept {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

LoopPacer::LoopPacer(double period, bool wall_clock, double spin_margin) noexcept
    : period_(period), wall_clock_(wall_clock), spin_margin_(spin_margin) {}

void LoopPacer::start() noexcept { next_deadline_ = monotonicSeconds() + period_; }

WakeUp LoopPacer::waitNextCycle() noexcept {
    WakeUp w;
    w.deadline = next_deadline_;
    if (!wall_clock_) {
        w.woke = monotonicSeconds();
        w.deadline = w.woke;  // free running: no lateness to speak of
        return w;
    }
    const double now = monotonicSeconds();
    w.overrun = now > next_deadline_;
    if (!w.overrun) {
        const timespec ts = toTimespec(next_deadline_ - spin_margin_);
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
        }
        while (spin_margin_ > 0.0 && monotonicSeconds() < next_deadline_) {
        }
    } else {
        w.skipped = static_cast<long>(std::floor((now - next_deadline_) / period_));
    }
    w.woke = monotonicSeconds();
    // Absolute deadlines: the next one follows the schedule, not the wake-up.
    next_deadline_ += static_cast<double>(1 + w.skipped) * period_;
    return w;
}

}  // namespace exo
