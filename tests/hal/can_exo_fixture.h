#pragma once
// CanExo on the virtual bus with two emulated EPOS2 drives on the s2 plant, homed where the arm
// is, configured and enabled; cycles at 1 kHz holding the arm at its power-on posture (or with
// the torque a test gives).
#include <gtest/gtest.h>

#include "hal/can_exo.h"
#include "hal/epos2/emulated_drives.h"
#include "held_arm.h"
#include "homing_helpers.h"

namespace exo::hal::test {

inline constexpr double kDt = 0.001;

class CanExoFixture : public ::testing::Test {
  protected:
    CanExoFixture()
        : drives(PlantParams{}, parseSubject("s2"), kDt, 1, kPowerOn, config()),
          exo(drives.masterBus(), config(), kDt),
          arm(kPowerOn) {}

    inline static const Vec2 kPowerOn = Vec2(0.2, 0.8);  // where the arm is at power-on
    static DriveConfig config() { return homedInPlaceConfig(kPowerOn); }

    // Homed where the arm is, configured for a session, enabled with the arm held, brakes
    // released.
    void SetUp() override {
        homeDrives(exo);
        if (HasFatalFailure()) return;
        enableHolding();
    }

    // activate(), then the cycle with the hold until the brakes are released.
    void enableHolding() {
        exo.activate();
        for (int k = 0; k < 1000; ++k) {
            ASSERT_TRUE(cycle()) << exo.fault().message.data();
            if (reading.brake == BrakeState::Released) return;
        }
        FAIL() << "the brakes were not released within 1 s";
    }

    // One control period holding the arm; false once the hardware reports a fault.
    bool cycle() {
        if (exo.read(reading) == HwStatus::Fault) return false;
        return exo.write(arm.torque(reading, kDt)) != HwStatus::Fault;
    }
    // One control period with `torque`.
    bool cycle(const Vec2& torque) {
        if (exo.read(reading) == HwStatus::Fault) return false;
        return exo.write(torque) != HwStatus::Fault;
    }
    // Cycles holding the arm until a fault or `max_cycles`; returns the number of good cycles.
    int runUntilFault(int max_cycles) {
        for (int k = 0; k < max_cycles; ++k) {
            if (!cycle()) return k;
        }
        return max_cycles;
    }

    // Schedules `fault` for the SYNC `seconds` after the last cycle's: the drives' clock counts
    // SYNCs since their power-on (homing included), the reading's time since configure().
    // Returns the reading's time at which it acts.
    double scheduleIn(EmulatedFault fault, double seconds, int joint) {
        drives.schedule(fault, drives.drive(0).time() + seconds, joint);
        return reading.time + seconds;
    }
    // The emulated bus runs on for `seconds` while the master neither sends nor reads: what
    // was sent reaches the drives, and what they send waits in the master's queue.
    void runBus(double seconds) {
        if (idle_ == nullptr) idle_ = &drives.network().addEndpoint();
        const double until = drives.clock().now() + seconds;
        CanFrame frame;
        while (idle_->receive(frame, until) == CanStatus::Ok) {
        }
    }

    EmulatedDrives drives;
    CanExo exo;
    HeldArm arm;
    HardwareReading reading;

  private:
    VirtualCanEndpoint* idle_ = nullptr;  // receives for runBus()
};

}  // namespace exo::hal::test
