#pragma once
// A clock that moves only when told: tests advance it to stall the loop, and the
// emulated backend (can-emulated) advances it one control period per SYNC, the time of
// its emulated drives and plant. A virtual bus on a ManualClock jumps it to a receive
// deadline when nothing can arrive (see VirtualCanNetwork). Single-threaded.
#include "hal/clock/monotonic_clock.h"

namespace exo::hal {

class ManualClock final : public MonotonicClock {
  public:
    explicit ManualClock(double start = 0.0) noexcept : now_(start) {}

    double now() const noexcept override { return now_; }
    void advance(double seconds) noexcept {
        if (seconds > 0.0) now_ += seconds;
    }
    // Moves forward to `time`; an earlier time leaves the clock where it is.
    void advanceTo(double time) noexcept {
        if (time > now_) now_ = time;
    }

  private:
    double now_;
};

}  // namespace exo::hal
