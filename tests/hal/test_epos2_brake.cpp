// The holding brakes: output 1 (general purpose A) switches each brake's coil, in series
// with output 2 (ready/fault); the brake frees its joint the release delay after the
// coil comes on and holds it the engage delay after it goes off; a faulted drive
// engages its brake by itself. Each joint has its own.
#include <gtest/gtest.h>

#include "emulator_fixture.h"

namespace exo::hal {
namespace {

using test::kElbow;
using test::kShoulder;

EmulatedDevice raisedArm() {
    EmulatedDevice d;
    d.power_on_posture = Vec2(0.8, 0.785);  // gravity pulls both joints down
    return d;
}

class Brake : public test::EmulatorFixture {
  protected:
    Brake() : EmulatorFixture(raisedArm()) {}
    // Cycles until joint j moves; the SYNC time that saw it move first (or -1).
    double firstMove(int j, int max_cycles) {
        const double start = q(j);
        for (int k = 0; k < max_cycles; ++k) {
            master.cycle();
            if (q(j) != start) return master.lastSync();
        }
        return -1.0;
    }
};

TEST_F(Brake, ReleasesTheReleaseDelayAfterBothOutputsAreOn) {
    master.currentMode(kShoulder, 0);  // brake wired and released (SDO), no current
    const double released_at = clock.now();
    EXPECT_TRUE(plant().brakeCoil(0));
    const double moved = firstMove(0, 100);
    ASSERT_GT(moved, 0.0) << "the brake never let go";
    // The period that begins after the delay is the first to move.
    EXPECT_GE(moved - released_at, EmulatedDevice{}.brake_release_delay_s);
    EXPECT_LE(moved - released_at, EmulatedDevice{}.brake_release_delay_s + 0.0021);
    EXPECT_EQ(q(1), 0.785) << "the elbow's brake holds on";
}

TEST_F(Brake, OutputOneAloneDoesNotEnergiseTheCoil) {
    master.enable(kShoulder, epos2::kCurrentMode);
    master.brake(kShoulder, true);  // output 2 is still general purpose B at power-on
    EXPECT_FALSE(plant().brakeCoil(0));
    EXPECT_LT(firstMove(0, 60), 0.0);
    master.writeU16(kShoulder, epos2::kDigitalOutputFunctionalities, 1,
                    epos2::kBrakeReleaseBit | (1u << 14));  // both outputs on
    EXPECT_TRUE(plant().brakeCoil(0));
    // The mask switches an output off, the polarity inverts it.
    master.writeU16(kShoulder, epos2::kDigitalOutputFunctionalities, 2, 0x7FFF);
    EXPECT_FALSE(plant().brakeCoil(0));
    master.writeU16(kShoulder, epos2::kDigitalOutputFunctionalities, 2, 0xFFFF);
    master.writeU16(kShoulder, epos2::kDigitalOutputFunctionalities, 1, 1u << 14);
    master.writeU16(kShoulder, epos2::kDigitalOutputFunctionalities, 3, 0x8000);
    EXPECT_TRUE(plant().brakeCoil(0));
}

TEST_F(Brake, AFaultedDriveEngagesItByItself) {
    master.currentMode(kShoulder, 0);
    ASSERT_GT(firstMove(0, 100), 0.0);
    master.cycles(20);
    drives.inject(EmulatedFault::DriveFault, 0);
    const double fault_at = clock.now();
    EXPECT_FALSE(plant().brakeCoil(0)) << "ready/fault is off";
    double held = -1.0;
    double last = q(0);
    for (int k = 0; k < 40; ++k) {
        master.cycle();
        if (q(0) == last) {
            held = master.lastSync();
            break;
        }
        last = q(0);
    }
    ASSERT_GT(held, 0.0) << "still falling";
    EXPECT_GE(held - fault_at, EmulatedDevice{}.brake_engage_delay_s);
    EXPECT_LE(held - fault_at, EmulatedDevice{}.brake_engage_delay_s + 0.0021);
}

// The coil is the outputs' business, not the power stage's: a drive disabled with its
// brake output still on lets the arm fall.
TEST_F(Brake, ADisabledDriveWithTheOutputOnLetsTheArmFall) {
    master.currentMode(kElbow, 0);
    master.writeU16(kElbow, epos2::kControlword, 0, cia402::kDisableVoltage);
    EXPECT_EQ(drives.drive(1).state(), cia402::State::SwitchOnDisabled);
    EXPECT_GT(firstMove(1, 100), 0.0);
    EXPECT_EQ(q(0), 0.8) << "the shoulder's brake holds";
}

}  // namespace
}  // namespace exo::hal
