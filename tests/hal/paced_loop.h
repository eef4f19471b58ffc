#pragma once
// For the master's tests on their own ManualClock (stalls, timeouts): the loop paced as a real
// one is, each cycle waking at its period's start, so that the frames' wire time and the TPDO
// wait fall inside the period; and the drives homed in place on that paced loop (unpaced, the
// next SYNC would follow the TPDOs at once, the wire would be full and the heartbeats starved).
#include <gtest/gtest.h>

#include "hal/can_exo.h"
#include "hal/clock/manual_clock.h"
#include "homing_helpers.h"

namespace exo::hal::test {

class PacedLoop {
  public:
    PacedLoop(ManualClock& clock, double dt) : clock_(clock), dt_(dt) {}
    // Wakes at the next period's start.
    void wake() {
        clock_.advanceTo(next_period_);
        next_period_ = clock_.now() + dt_;
    }
    // The loop oversleeps its next period by `seconds`, then wakes.
    void stall(double seconds) {
        next_period_ += seconds;
        wake();
    }
    // Paced cycles (zero torque) until `done` or `max_cycles`; false on a fault or a timeout.
    template <typename Done>
    bool cycleUntil(CanExo& exo, Done done, int max_cycles = 3000) {
        HardwareReading r;
        for (int k = 0; k < max_cycles; ++k) {
            wake();
            if (exo.read(r) == HwStatus::Fault) return false;
            if (done(r)) return true;
            exo.write(Vec2::Zero());
        }
        return false;
    }
    // homing_helpers.h's homeDrives() on this loop: each joint homed with its configured method
    // (homedInPlaceConfig(): where it is); `exo` left Configured for a session.
    void homeDrives(CanExo& exo) {
        homeDrivesWith(exo, [this, &exo](auto done, int max_cycles) {
            return cycleUntil(exo, done, max_cycles);
        });
    }

  private:
    ManualClock& clock_;
    double dt_;
    double next_period_ = 0.0;
};

}  // namespace exo::hal::test
