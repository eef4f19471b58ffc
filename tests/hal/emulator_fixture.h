#pragma once
// Two emulated EPOS2 drives on the default exoskeleton (no subject) behind a raw-frame
// master, on a test ManualClock at 1 Mbit/s: the emulator's own tests.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "raw_master.h"

namespace exo::hal::test {

inline constexpr int kShoulder = 1;  // node ids
inline constexpr int kElbow = 2;

class EmulatorFixture : public ::testing::Test {
  protected:
    explicit EmulatorFixture(const EmulatedDevice& device = EmulatedDevice{},
                             const char* subject = "exo")
        : drives(PlantParams{}, parseSubject(subject), kPeriod, 1, device,
                 driveConfigFor(PlantParams{}), &clock),
          master(drives, clock) {}

    const EmulatedPlant& plant() { return drives.plant(); }
    double q(int joint) { return drives.plant().jointAngle(joint); }
    // Motor counts per joint radian of joint j, with its polarity.
    double countsPerJointRad(int joint) {
        const PlantParams p;
        return drives.plant().polarity(joint) * p.actuators[joint].gear_ratio *
               p.sensor.encoder_counts_per_motor_rev / (2.0 * std::numbers::pi);
    }

    ManualClock clock;
    EmulatedDrives drives;
    RawMaster master;
};

}  // namespace exo::hal::test
