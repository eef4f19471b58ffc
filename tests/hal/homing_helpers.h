#pragma once
// For the master's tests that are not about homing: the emulated drives homed where the arm
// is (method 35, "current position": the posture a jig would hold the arm in), so that the
// joints are referenced and q reads the power-on posture; and the enable sequence run to the
// brakes released. Homing itself is tested with the real methods (test_can_exo_homing.cpp).
#include <gtest/gtest.h>

#include "hal/can_exo.h"

namespace exo::hal::test {

// drives.yaml's defaults with the home where the arm was at power-on.
inline DriveConfig homedInPlaceConfig(const Vec2& power_on_posture) {
    DriveConfig c = driveConfigFor(PlantParams{});
    for (int j = 0; j < kJoints; ++j) {
        c.joints[j].homing_method = 35;
        c.joints[j].home_angle = power_on_posture[j];
    }
    return c;
}

// Cycles `exo` (zero torque) until `done` or `max_cycles`; false on a fault or a timeout.
template <typename Done>
bool cycleUntil(CanExo& exo, Done done, int max_cycles = 3000) {
    HardwareReading r;
    for (int k = 0; k < max_cycles; ++k) {
        if (exo.read(r) == HwStatus::Fault) return false;
        if (done(r)) return true;
        exo.write(Vec2::Zero());
    }
    return false;
}

// Homes each joint with its configured method, cycling with `cycle_until` (a loop's own
// cycleUntil: this file's, or PacedLoop's); leaves `exo` Configured for a session.
template <typename CycleUntil>
void homeDrivesWith(CanExo& exo, CycleUntil cycle_until) {
    exo.setPurpose(CanPurpose::Commissioning);
    for (int j = 0; j < kJoints; ++j) {
        exo.configure();
        exo.prepareHoming(j);
        exo.activate();
        ASSERT_TRUE(cycle_until(
            [&](const HardwareReading&) {
                return exo.homing().stage == CanExo::HomingProgress::Stage::Attained;
            },
            120000))
            << "homing the " << kJointNames[j] << ": " << exo.fault().message.data();
        exo.engageBrake();
        ASSERT_TRUE(cycle_until(
            [](const HardwareReading& r) { return r.brake == BrakeState::Engaged; }, 3000));
        exo.enterSafeState(FaultCode::None, "homed");
        exo.finishHoming();
    }
    exo.setPurpose(CanPurpose::Session);
    exo.configure();
}

// Homes each joint with its configured method, unpaced; leaves `exo` Configured for a session.
inline void homeDrives(CanExo& exo) {
    homeDrivesWith(exo,
                   [&exo](auto done, int max_cycles) { return cycleUntil(exo, done, max_cycles); });
}

// activate(), then the cycle until the brakes are released.
inline void enableAndRelease(CanExo& exo) {
    exo.activate();
    ASSERT_TRUE(cycleUntil(
        exo, [](const HardwareReading& r) { return r.brake == BrakeState::Released; }, 1000))
        << exo.fault().message.data();
}

}  // namespace exo::hal::test
