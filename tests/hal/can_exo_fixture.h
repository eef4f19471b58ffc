#pragma once
// CanExo on the virtual bus with two emulated EPOS2 drives on the s2 plant, configured
// and enabled; cycles at 1 kHz holding a small torque.
#include <gtest/gtest.h>

#include "hal/can_exo.h"
#include "hal/epos2/emulated_drives.h"

namespace exo::hal::test {

inline constexpr double kDt = 0.001;

class CanExoFixture : public ::testing::Test {
  protected:
    CanExoFixture()
        : drives(PlantParams{}, parseSubject("s2"), kDt, 1, Vec2(0.2, 0.8), config()),
          exo(drives.masterBus(), config(), kDt) {}

    static DriveConfig config() { return driveConfigFor(PlantParams{}); }

    void SetUp() override {
        exo.configure();
        exo.activate();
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
