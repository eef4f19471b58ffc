// The emulated EPOS2's homing mode: the drive moves its motor itself (its own velocity
// loop against gravity, no patient, no master torque), by the method of 0x6098, to the
// index pulse past a limit switch or a mechanical stop, or the nearest index; the
// statusword says how it went; the position reads the home's value there afterwards.
#include <gtest/gtest.h>

#include "emulator_fixture.h"

namespace exo::hal {
namespace {

using test::kElbow;
using test::kShoulder;

constexpr double kTurn = 2.0 * std::numbers::pi;
constexpr std::uint16_t kAttained = epos2::kStatusHomingAttained | epos2::kStatusTargetReached;

// The first index pulse above / below a motor angle.
double indexAbove(double theta, double phi) {
    return phi + kTurn * std::floor((theta - phi) / kTurn + 1.0);
}
double indexBelow(double theta, double phi) {
    return phi + kTurn * (std::ceil((theta - phi) / kTurn) - 1.0);
}

class Homing : public test::EmulatorFixture {
  protected:
    // Brake wired and released, the speeds (rpm) and acceleration, homing mode, enabled.
    void prepare(int node, std::int8_t method, std::uint32_t switch_rpm = 800,
                 std::uint32_t zero_rpm = 100) {
        master.wireBrake(node);
        master.sdo(node).writeI8(epos2::kHomingMethod, 0, method);
        master.writeU32(node, epos2::kHomingSpeeds, 1, switch_rpm);
        master.writeU32(node, epos2::kHomingSpeeds, 2, zero_rpm);
        master.writeU32(node, epos2::kHomingAcceleration, 0, 10000);
        master.enable(node, epos2::kHomingMode);
        master.brake(node, true);
        master.cycles(30);  // the brake lets go
    }
    void start(int node) {
        master.writeU16(node, epos2::kControlword, 0, cia402::kEnableOperation);
        master.writeU16(node, epos2::kControlword, 0,
                        cia402::kEnableOperation | epos2::kControlHomingStart);
    }
    // Cycles until attained-and-reached or error; the statusword then.
    std::uint16_t run(int node, int max_cycles = 12000) {
        for (int k = 0; k < max_cycles; ++k) {
            master.cycle();
            const std::uint16_t sw = drives.drive(node - 1).objects().values.statusword;
            if ((sw & kAttained) == kAttained || (sw & epos2::kStatusHomingError) != 0) return sw;
        }
        return drives.drive(node - 1).objects().values.statusword;
    }
    double phi(int joint) { return EmulatedDevice{}.joints[joint].index_angle; }
    double theta(int joint) { return plant().motorAngle(joint); }
    double count() { return kTurn / 2000.0; }
};

// Method 1 on the shoulder (motor +1: its negative direction is the joint's low end):
// to input 1's switch, back off it, on to the first index; the home reads 0.
TEST_F(Homing, NegativeLimitSwitchAndIndex) {
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    prepare(kShoulder, epos2::kHomingNegativeLimitSwitchAndIndex);
    EXPECT_EQ(master.statusword(kShoulder) & epos2::kStatusReferenced, 0);
    start(kShoulder);
    double lowest = theta(0);
    std::uint16_t sw = 0;
    for (int k = 0; k < 12000 && (sw & kAttained) != kAttained; ++k) {
        master.cycle();
        lowest = std::min(lowest, theta(0));
        sw = drives.drive(0).objects().values.statusword;
    }
    ASSERT_EQ(sw & (kAttained | epos2::kStatusHomingError), kAttained) << std::hex << sw;
    EXPECT_NE(sw & epos2::kStatusReferenced, 0);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::OperationEnabled);
    const double edge = 160.0 * plant().lowSwitchAngle(0);
    EXPECT_LT(lowest, edge) << "it went onto the switch";
    const double home = indexAbove(edge, phi(0));
    EXPECT_NEAR((home - edge) / kTurn, 0.40, 0.01);
    EXPECT_NEAR(theta(0), home, 2.5 * count()) << "it stands on the home";
    EXPECT_NEAR(master.position(kShoulder), 0, 2);
    // The home is the index: its count reads 0 wherever the drive stands now.
    const double counts = (theta(0) - home) / count();
    EXPECT_NEAR(master.position(kShoulder), counts, 1.0);
}

TEST_F(Homing, PositiveLimitSwitchAndIndex) {
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    prepare(kShoulder, epos2::kHomingPositiveLimitSwitchAndIndex, 1000);
    start(kShoulder);
    const std::uint16_t sw = run(kShoulder);
    ASSERT_EQ(sw & (kAttained | epos2::kStatusHomingError), kAttained) << std::hex << sw;
    const double edge = 160.0 * plant().highSwitchAngle(0);
    EXPECT_NEAR(theta(0), indexBelow(edge, phi(0)), 2.5 * count());
    EXPECT_NEAR(master.position(kShoulder), 0, 2);
}

// The elbow's motor turns the other way: its negative limit switch is the one at the
// joint's high end (input 2), and a master that configures it so homes there ...
TEST_F(Homing, TheElbowsNegativeSwitchIsAtItsHighEnd) {
    master.limitSwitches(kElbow, epos2::kInputFunctionPositiveLimitSwitch,
                         epos2::kInputFunctionNegativeLimitSwitch);
    prepare(kElbow, epos2::kHomingNegativeLimitSwitchAndIndex);
    start(kElbow);
    const std::uint16_t sw = run(kElbow);
    ASSERT_EQ(sw & (kAttained | epos2::kStatusHomingError), kAttained) << std::hex << sw;
    const double edge = -100.0 * plant().highSwitchAngle(1);
    EXPECT_NEAR(theta(1), indexAbove(edge, phi(1)), 2.5 * count());
    EXPECT_GT(q(1), 2.4);
}

// ... and one that configures input 1 as the negative switch (thinking in joint angles)
// meets the positive switch first: homing error, the drive enabled, at zero speed.
TEST_F(Homing, TheWrongSwitchEndsInAHomingError) {
    master.limitSwitches(kElbow, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    prepare(kElbow, epos2::kHomingNegativeLimitSwitchAndIndex);
    start(kElbow);
    std::uint16_t sw = run(kElbow);
    ASSERT_NE(sw & epos2::kStatusHomingError, 0) << std::hex << sw;
    EXPECT_EQ(sw & (epos2::kStatusHomingAttained | epos2::kStatusReferenced), 0);
    EXPECT_GE(q(1), plant().highSwitchAngle(1)) << "stopped on the (positive) switch";
    master.cycles(500);
    sw = drives.drive(1).objects().values.statusword;
    EXPECT_EQ(drives.drive(1).state(), cia402::State::OperationEnabled);
    EXPECT_NE(sw & epos2::kStatusTargetReached, 0) << "at zero speed";
    EXPECT_LT(std::abs(plant().simulator().velocity()[1]), 0.01);
}

// Without the switch (not configured), the method runs into the mechanical stop: error.
TEST_F(Homing, TheStopWithoutTheSwitchIsAnError) {
    prepare(kShoulder, epos2::kHomingNegativeLimitSwitchAndIndex);
    start(kShoulder);
    const std::uint16_t sw = run(kShoulder);
    ASSERT_NE(sw & epos2::kStatusHomingError, 0) << std::hex << sw;
    EXPECT_LT(q(0), PlantParams{}.stops[0].position_min + 0.001) << "it pushed the stop";
}

// Method -1: against the high stop until the current passes 0x2080, back to an index.
TEST_F(Homing, CurrentThresholdAgainstTheStop) {
    master.writeU16(kShoulder, epos2::kCurrentThresholdForHoming, 0, 4000);
    prepare(kShoulder, epos2::kHomingCurrentThresholdPositiveAndIndex, 1000);
    start(kShoulder);
    double highest = theta(0);
    std::uint16_t sw = 0;
    for (int k = 0;
         k < 12000 && (sw & kAttained) != kAttained && (sw & epos2::kStatusHomingError) == 0; ++k) {
        master.cycle();
        highest = std::max(highest, theta(0));
        sw = drives.drive(0).objects().values.statusword;
    }
    ASSERT_EQ(sw & (kAttained | epos2::kStatusHomingError), kAttained) << std::hex << sw;
    EXPECT_GT(highest, 160.0 * PlantParams{}.stops[0].position_max) << "into the stop";
    EXPECT_NEAR(theta(0), indexBelow(highest, phi(0)), 2.5 * count());
}

// 34 / 33: to the nearest index up / down. One motor turn, 2000 counts, apart.
TEST_F(Homing, IndexPulsesComeOnceAMotorTurn) {
    prepare(kShoulder, epos2::kHomingIndexPositive);
    const double from = theta(0);
    start(kShoulder);
    ASSERT_EQ(run(kShoulder) & kAttained, kAttained);
    const double up = indexAbove(from, phi(0));
    EXPECT_NEAR(theta(0), up, 2.5 * count());
    EXPECT_NEAR(std::remainder(up - phi(0), kTurn), 0.0, 1e-9) << "at the index's phase";
    master.sdo(kShoulder).writeI8(epos2::kHomingMethod, 0, epos2::kHomingIndexNegative);
    const double again = theta(0);
    start(kShoulder);
    EXPECT_EQ(master.statusword(kShoulder) & epos2::kStatusReferenced, 0)
        << "a new homing forgets the old home";
    ASSERT_EQ(run(kShoulder) & kAttained, kAttained);
    const double down = indexBelow(again, phi(0));
    EXPECT_NEAR(theta(0), down, 2.5 * count());
    EXPECT_NEAR(std::remainder(down - up, kTurn), 0.0, 1e-9) << "a whole number of turns";
    EXPECT_NEAR(master.position(kShoulder), 0, 2);
}

// Zero position = home position + home offset (CiA 402): the home reads
// 0x2081 - 0x607C, and the drive stays on the home (it does not move the offset).
TEST_F(Homing, TheHomeOffsetShiftsTheZero) {
    master.writeU32(kElbow, epos2::kHomeOffset, 0, 500);
    master.writeU32(kElbow, epos2::kHomePosition, 0, 1200);
    prepare(kElbow, epos2::kHomingIndexPositive);
    const double from = theta(1);
    start(kElbow);
    ASSERT_EQ(run(kElbow) & kAttained, kAttained);
    EXPECT_NEAR(theta(1), indexAbove(from, phi(1)), 2.5 * count());
    EXPECT_NEAR(master.position(kElbow), 700, 2);
    EXPECT_EQ(static_cast<std::int32_t>(master.read(kElbow, epos2::kHomeOffset, 0, 4)), 500);
}

// Halt (bit 8): to zero speed, homing interrupted (not attained), a new start needed.
TEST_F(Homing, HaltInterrupts) {
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    prepare(kShoulder, epos2::kHomingNegativeLimitSwitchAndIndex);
    start(kShoulder);
    master.cycles(300);
    EXPECT_EQ(master.statusword(kShoulder) & (kAttained | epos2::kStatusHomingError), 0)
        << "in progress";
    master.writeU16(kShoulder, epos2::kControlword, 0,
                    cia402::kEnableOperation | epos2::kControlHomingStart | epos2::kControlHalt);
    master.cycles(300);
    const std::uint16_t sw = master.statusword(kShoulder);
    EXPECT_EQ(sw & (epos2::kStatusHomingAttained | epos2::kStatusHomingError), 0);
    EXPECT_NE(sw & epos2::kStatusTargetReached, 0) << "stopped";
    EXPECT_LT(std::abs(plant().simulator().velocity()[0]), 0.01);
    master.writeU16(kShoulder, epos2::kControlword, 0,
                    cia402::kEnableOperation | epos2::kControlHomingStart);  // no new edge
    master.cycles(50);
    EXPECT_LT(std::abs(plant().simulator().velocity()[0]), 0.01);
    start(kShoulder);
    EXPECT_EQ(run(kShoulder) & kAttained, kAttained);
}

// Subject-free by construction (the fixture's plant is the exoskeleton alone); with a
// subject on the default plant it works too.
class HomingWithSubject : public test::EmulatorFixture {
  protected:
    HomingWithSubject() : EmulatorFixture(EmulatedDevice{}, "s2") {}
};

TEST_F(HomingWithSubject, IndexMethodWorksAgainstTheHeavierArm) {
    master.wireBrake(kShoulder);
    master.sdo(kShoulder).writeI8(epos2::kHomingMethod, 0, epos2::kHomingIndexNegative);
    master.enable(kShoulder, epos2::kHomingMode);
    master.brake(kShoulder, true);
    master.cycles(30);
    master.writeU16(kShoulder, epos2::kControlword, 0,
                    cia402::kEnableOperation | epos2::kControlHomingStart);
    std::uint16_t sw = 0;
    for (int k = 0; k < 12000 && (sw & kAttained) != kAttained; ++k) {
        master.cycle();
        sw = drives.drive(0).objects().values.statusword;
    }
    EXPECT_EQ(sw & (kAttained | epos2::kStatusHomingError), kAttained) << std::hex << sw;
}

}  // namespace
}  // namespace exo::hal
