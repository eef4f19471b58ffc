#pragma once
// CanExo on the virtual bus with two emulated EPOS2 drives on the s2 plant, configured
// and enabled; cycles at 1 kHz holding a small torque.
#include <gtest/gtest.h>

#include "hal/can_exo.h"
#include "hal/epos2/emulated_drives.h"
#include "homing_helpers.h"

namespace exo::hal::test {

inline constexpr double kDt = 0.001;

class CanExoFixture : public ::testing::Test {
  protected:
    CanExoFixture()
        : drives(PlantParams{}, parseSubject("s2"), kDt, 1, kPowerOn, config()),
          exo(drives.masterBus(), config(), kDt) {}

    inline static const Vec2 kPowerOn = Vec2(0.2, 0.8);  // where the arm is at power-on
    static DriveConfig config() { return homedInPlaceConfig(kPowerOn); }

    // Homed where the arm is, configured for a session, enabled, brakes released.
    void SetUp() override {
        homeDrives(exo);
        enableAndRelease(exo);
    }

    // One control period; false once the hardware reports a fault.
    bool cycle(const Vec2& torque = Vec2(2.0, 1.0)) {
        if (exo.read(reading) == HwStatus::Fault) return false;
        return exo.write(torque) != HwStatus::Fault;
    }
    // Cycles until a fault or `max_cycles`; returns the number of good cycles.
    int runUntilFault(int max_cycles) {
        for (int k = 0; k < max_cycles; ++k) {
            if (!cycle()) return k;
        }
        return max_cycles;
    }

    EmulatedDrives drives;
    CanExo exo;
    HardwareReading reading;
};

}  // namespace exo::hal::test
