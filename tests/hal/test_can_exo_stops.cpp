// The stops reach the drives at once, each of its kind (issue 26): at a fault or an emergency
// stop the power stage goes off when the drives handle the asynchronous RPDO2 (category 0),
// without waiting for a SYNC that a failed loop would never send; at a normal end the brakes
// engage first and the current goes off after their delay (category 1), so the arm does not
// drop. Measured at the emulated drives, on the emulated bus's clock.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "core/model/plant_choice.h"
#include "core/runtime/arm_hold.h"
#include "hal/can_exo.h"
#include "hal/canopen/sdo_client.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/epos2_objects.h"
#include "homing_helpers.h"

namespace exo::hal::test {
namespace {

constexpr double kDt = 0.001;
const Vec2 kPosture(0.2, 0.9);

class Stops : public ::testing::Test {
  protected:
    Stops()
        : drives(PlantParams{}, parseSubject("s2"), kDt, 1, kPosture, homedInPlaceConfig(kPosture)),
          exo(drives.masterBus(), homedInPlaceConfig(kPosture), kDt) {
        PlantChoice plant;
        plant.subject = parseSubject("s2");
        hold = armHoldFor(plant, HoldSettings{});
    }
    void SetUp() override {
        homeDrives(exo);
        enableAndRelease(exo);
        for (int k = 0; k < 300; ++k) ASSERT_TRUE(holdCycle());
    }
    // One cycle holding the arm at the posture with the s2 model.
    bool holdCycle() {
        if (exo.read(reading) == HwStatus::Fault) return false;
        return exo.write(hold->torque(reading.q, reading.dq, DesiredState{kPosture}, kDt)) ==
               HwStatus::Ok;
    }
    // Lets the emulated bus run `seconds` with no SYNC (the master's loop has ended).
    void idle(double seconds) {
        const double until = drives.clock().now() + seconds;
        CanFrame f;
        while (drives.clock().now() < until - 1e-12) {
            drives.masterBus().receive(f, std::min(until, drives.clock().now() + 0.0001));
        }
    }
    // Time passing after a stop: the emulated plant moves with the SYNCs, so the reads go on
    // (no torque is written: the master's part is over).
    void passTime(double seconds) {
        for (double t = 0.0; t < seconds; t += kDt) exo.read(reading);
    }
    bool currentOff() const {
        return drives.plant().appliedCurrent(0) == 0.0 && drives.plant().appliedCurrent(1) == 0.0;
    }
    Vec2 armAngle() const { return drives.plant().simulator().position(); }

    EmulatedDrives drives;
    CanExo exo;
    std::unique_ptr<ArmHold> hold;
    HardwareReading reading;
};

// verifies: RC-50
TEST_F(Stops, TheSafeStateTakesTheCurrentOffAtTheDrivesWithinOnePeriod) {
    ASSERT_FALSE(currentOff());
    const double fault_at = drives.clock().now();
    exo.enterSafeState(FaultCode::EmergencyStop, "emergency stop");
    double off_at = -1.0;
    while (drives.clock().now() < fault_at + 0.1) {
        idle(0.00005);
        if (currentOff()) {
            off_at = drives.clock().now();
            break;
        }
    }
    ASSERT_GE(off_at, 0.0) << "the current stayed on";
    std::printf("fault to zero current at the drives: %.0f us\n", (off_at - fault_at) * 1e6);
    EXPECT_LE(off_at - fault_at, kDt);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_NE(drives.drive(j).state(), cia402::State::OperationEnabled);
    }
}

// verifies: RC-50
TEST_F(Stops, ASynchronousZeroAloneWaitsForTheDrivesOwnHeartbeatWatch) {
    // Before: a stop sent only as a synchronous setpoint after the loop's last SYNC is never
    // applied; the drives keep the last current until they miss the master's heartbeat.
    ASSERT_FALSE(currentOff());
    const double stop_at = drives.clock().now();
    exo.write(Vec2::Zero());
    double off_at = -1.0;
    while (drives.clock().now() < stop_at + 0.2) {
        idle(0.0005);
        if (currentOff()) {
            off_at = drives.clock().now();
            break;
        }
    }
    ASSERT_GE(off_at, 0.0);
    std::printf("a synchronous zero with no SYNC after it: current off after %.1f ms\n",
                (off_at - stop_at) * 1e3);
    EXPECT_GT(off_at - stop_at, 0.040);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::Fault);  // EMCY 0x8130, by the drive
}

// verifies: RC-50 RC-51
TEST_F(Stops, ANormalEndHoldsTheArmWhileTheBrakesEngage) {
    const Vec2 before = armAngle();
    exo.engageBrake();
    for (int k = 0; k < 100 && reading.brake != BrakeState::Engaged; ++k) ASSERT_TRUE(holdCycle());
    ASSERT_EQ(reading.brake, BrakeState::Engaged);
    exo.enterSafeState(FaultCode::None, "session completed");
    passTime(0.1);
    const double moved = (armAngle() - before).cwiseAbs().maxCoeff();
    std::printf("a normal end, brakes first: the arm moved %.2f mrad\n", moved * 1e3);
    EXPECT_LT(moved, 0.002);
    EXPECT_TRUE(currentOff());
}

// verifies: RC-51
TEST_F(Stops, CurrentOffBeforeTheBrakesLetsTheArmDrop) {
    // What a stop without the brake's delay does: the joints fall for the engage delay.
    const Vec2 before = armAngle();
    exo.enterSafeState(FaultCode::None, "current off first");
    passTime(0.1);
    const double moved = (armAngle() - before).cwiseAbs().maxCoeff();
    std::printf("current off first: the arm moved %.2f mrad\n", moved * 1e3);
    EXPECT_GT(moved, 0.002);
}

// verifies: RC-52
TEST_F(Stops, ALimitSwitchReachedStopsTheDriveNamingTheJointAndItsEnd) {
    // The elbow pushed down onto its low switch (its motor is reversed: the drive's positive
    // limit switch, EMCY 0xFF07).
    HwStatus status = HwStatus::Ok;
    for (int k = 0; k < 3000 && status == HwStatus::Ok; ++k) {
        status = exo.read(reading);
        if (status == HwStatus::Ok)
            exo.write(
                Vec2(hold->torque(reading.q, reading.dq, DesiredState{kPosture}, kDt)[0], -2.0));
    }
    ASSERT_EQ(status, HwStatus::Fault);
    const std::string why = exo.fault().message.data();
    EXPECT_NE(why.find("drive elbow (node 2) stopped at the limit switch at the low end"),
              std::string::npos)
        << why;
    EXPECT_EQ(exo.fault().detail, 0xFF07u);
    exo.read(reading);  // the inputs' TPDO3 may come a cycle after the drive's EMCY
    EXPECT_TRUE(reading.limit_low[1]);
    EXPECT_FALSE(reading.limit_high[1]);
    EXPECT_LT(armAngle()[1], PlantParams{}.limits[1].position_min);  // beyond the range, not
    EXPECT_GT(armAngle()[1], PlantParams{}.stops[1].position_min);   // at the stop
}

// verifies: RC-54
TEST_F(Stops, TheDrivesOwnLimitsAreWrittenAndHeld) {
    const DriveConfig config = homedInPlaceConfig(kPosture);
    for (int j = 0; j < kJoints; ++j) {
        canopen::SdoClient sdo(drives.masterBus(), config.joints[j].node_id);
        const epos2::DriveParameters expected =
            epos2::driveParametersFor(config.joints[j], config.software_limit_margin, true);
        EXPECT_EQ(sdo.readUnsigned(epos2::kMotorData, 1, 2), expected.continuous_current_ma);
        EXPECT_EQ(sdo.readUnsigned(epos2::kMotorData, 2, 2), expected.output_current_ma);
        EXPECT_EQ(sdo.readUnsigned(epos2::kMaxFollowingError, 0, 4), expected.max_following_error);
        EXPECT_EQ(static_cast<std::int32_t>(sdo.readUnsigned(epos2::kSoftwarePositionLimit, 1, 4)),
                  expected.software_limit_min);
        EXPECT_EQ(static_cast<std::int32_t>(sdo.readUnsigned(epos2::kSoftwarePositionLimit, 2, 4)),
                  expected.software_limit_max);
        EXPECT_LT(expected.software_limit_min, expected.software_limit_max);
        EXPECT_EQ(exo.parameters(j).output_current_ma, expected.output_current_ma);
    }
}

}  // namespace
}  // namespace exo::hal::test
