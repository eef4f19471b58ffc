// CanExo over the emulated drives: start-up, the cycle's units, safe state.
#include <algorithm>
#include <cmath>

#include "can_exo_fixture.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/sdo_client.h"
#include "hal/epos2/epos2_objects.h"

namespace exo::hal {
namespace {

using test::CanExoFixture;
using test::kDt;

// verifies: RC-20
TEST_F(CanExoFixture, ConfiguresBothDrivesAndEnablesThem) {
    EXPECT_EQ(exo.state(), HardwareState::Active);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(drives.drive(j).state(), cia402::State::OperationEnabled);
        EXPECT_EQ(drives.drive(j).nmtState(), canopen::NmtState::Operational);
        EXPECT_EQ(exo.identity(j).name, "EPOS2 70/10 (emulated)");  // segmented upload
        EXPECT_EQ(exo.identity(j).device_type, 0x00020192u);
    }
}

// The transmission both ways: q from the counts (homed in place: the power-on posture), the
// torque as the motor current that makes it (the elbow's motor reversed), and that current
// back. A setpoint written in cycle k acts from SYNC k+1, whose TPDO was sampled before it:
// the current shows two reads after the write.
TEST_F(CanExoFixture, ReadsJointUnitsFromMotorUnits) {
    ASSERT_TRUE(cycle());
    EXPECT_NEAR(reading.q[0], kPowerOn[0], 1e-3);
    EXPECT_NEAR(reading.q[1], kPowerOn[1], 1e-3);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(cia402::decodeStatusword(reading.statusword[j]), cia402::State::OperationEnabled);
    }
    const double start = reading.time;
    ASSERT_TRUE(cycle(Vec2::Zero()));  // cycle k
    ASSERT_TRUE(cycle(Vec2(3.479, 1.0)));
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_GT(std::abs(reading.current[j]), 0.1) << "SYNC k+1: still the hold's current";
    }
    ASSERT_TRUE(cycle(Vec2(3.479, 1.0)));
    EXPECT_EQ(reading.current[0], 0.0) << "SYNC k+2: the zero written in cycle k";
    EXPECT_EQ(reading.current[1], 0.0);
    ASSERT_TRUE(cycle(Vec2(3.479, 1.0)));
    // A torque command arrives as the current that makes it: tau / (kt N eta), in mA.
    const double per_amp_0 = PlantParams{}.actuators[0].torquePerAmp();
    const double per_amp_1 = PlantParams{}.actuators[1].torquePerAmp();
    EXPECT_NEAR(reading.current[0], 3.479 / per_amp_0, 1e-3);
    EXPECT_NEAR(reading.current[1], 1.0 / per_amp_1, 1e-3);
    // The elbow's motor turns the joint the other way round: its drive makes the opposite current.
    EXPECT_NEAR(drives.drive(1).objects().values.current, -1000.0 / per_amp_1, 1.0);
    EXPECT_NEAR(drives.drive(0).objects().values.current, 3479.0 / per_amp_0, 1.0);
    // The measured current (0x6078) back as joint torque: the setpoint's conversion inverted.
    EXPECT_NEAR(reading.torque_measured[0], reading.current[0] * per_amp_0, 1e-12);
    EXPECT_NEAR(reading.torque_measured[1], reading.current[1] * per_amp_1, 1e-12);
    EXPECT_NEAR(reading.torque_measured[0], 3.479, 0.5e-3 * per_amp_0);
    EXPECT_NEAR(reading.time, start + 4 * kDt, 1e-9);
}

// The clamp is the master's current_limit (12 A), which configure() also writes as the drive's
// output current limit (0x6410 sub 2; 10 A at power-on).
// verifies: RC-6
TEST_F(CanExoFixture, CommandsAreClampedToTheCurrentLimit) {
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(cycle(Vec2(1000.0, -1000.0)));
    EXPECT_NEAR(reading.current[0], 12.0, 1e-3);
    EXPECT_NEAR(reading.current[1], -12.0, 1e-3);
    EXPECT_NEAR(exo.torqueLimits()[0], PlantParams{}.torqueLimits()[0], 1e-9);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(drives.drive(j).objects().motor.output_current_ma, 12000);
    }
}

TEST_F(CanExoFixture, OrderlyStopShutsTheDrivesDown) {
    ASSERT_TRUE(cycle());
    exo.enterSafeState(FaultCode::None, "end of session");
    EXPECT_EQ(exo.state(), HardwareState::Configured);
    EXPECT_EQ(exo.write(Vec2(1.0, 1.0)), HwStatus::NotActive);
    ASSERT_EQ(exo.read(reading), HwStatus::Ok);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(drives.drive(j).state(), cia402::State::ReadyToSwitchOn);
        EXPECT_EQ(reading.current[j], 0.0);
    }
    exo.activate();  // and back on
    EXPECT_TRUE(cycle());
}

// verifies: RC-5 RC-7
TEST_F(CanExoFixture, NonFiniteTorqueIsRefusedIntoTheSafeState) {
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.write(Vec2(std::nan(""), 0.0)), HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::NonFiniteCommand);
    ASSERT_EQ(exo.read(reading), HwStatus::Fault);
    EXPECT_NE(drives.drive(0).state(), cia402::State::OperationEnabled);
}

// A session's set-up reads once after configure() (the start posture): both drives' samples
// of that SYNC, though the drives' TPDO3s of their entry to operational took the wire first.
TEST_F(CanExoFixture, TheFirstReadAfterConfigureHasBothDrivesSamples) {
    exo.configure();
    ASSERT_EQ(exo.read(reading), HwStatus::Ok) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().missed_feedback, 0u);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(cia402::decodeStatusword(reading.statusword[j]), cia402::State::ReadyToSwitchOn)
            << kJointNames[j];
        EXPECT_TRUE(reading.referenced[j]) << kJointNames[j];
        EXPECT_NEAR(reading.q[j], kPowerOn[j], 1e-3) << kJointNames[j];
    }
}

// verifies: RC-20
TEST_F(CanExoFixture, ConfigureResetsADriveFault) {
    drives.inject(EmulatedFault::DriveFault, 1);
    EXPECT_FALSE(cycle());
    exo.configure();
    enableHolding();  // the enable sequence runs in the cycle
    EXPECT_EQ(drives.drive(1).state(), cia402::State::OperationEnabled);
    EXPECT_TRUE(cycle());
    EXPECT_EQ(exo.fault().code, FaultCode::None);
}

// verifies: RC-20
TEST(CanExoStartUp, AMissingDriveFailsConfigureNamingIt) {
    DriveConfig config = driveConfigFor(PlantParams{});
    config.sdo_timeout_s = 0.02;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), kDt, 1, Vec2(0.2, 0.8), config);
    config.joints[1].node_id = 9;  // nobody there
    CanExo exo(drives.masterBus(), config, kDt);
    exo.setPurpose(CanPurpose::Commissioning);  // no home needed: the missing drive is the matter
    try {
        exo.configure();
        FAIL() << "configure() succeeded";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("drive elbow (node 9)"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("no response"), std::string::npos) << e.what();
    }
    EXPECT_NE(exo.state(), HardwareState::Configured);
}

// Homing attained moves the drive's zero to its home: the counts jump, and the velocity the
// compact mapping derives from them must not (the drive holds its index, at rest).
TEST(CanExoHoming, TheVelocityDoesNotJumpWhereTheHomingMovesTheZero) {
    const Vec2 power_on(0.2, 0.8);
    DriveConfig config = test::homedInPlaceConfig(power_on);
    // Back to the index below, most of a motor turn away (0.04 rad of the joint), slowly.
    config.joints[0].homing_method = epos2::kHomingIndexNegative;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), kDt, 1, power_on, config);
    CanExo exo(drives.masterBus(), config, kDt);
    exo.setPurpose(CanPurpose::Commissioning);
    exo.configure();
    exo.prepareHoming(0);
    exo.activate();
    double fastest = 0.0;  // rad/s, from the first TPDO that says attained (the zero moved)
    int after = 0;
    ASSERT_TRUE(test::cycleUntil(
        exo,
        [&](const HardwareReading& r) {
            if ((r.statusword[0] & epos2::kStatusHomingAttained) == 0) return false;
            fastest = std::max(fastest, std::abs(r.dq[0]));
            return ++after > 20 && exo.homing().stage == CanExo::HomingProgress::Stage::Attained;
        },
        20000))
        << exo.fault().message.data();
    // The zero moved by 0.04 rad in a period: 40 rad/s if taken for motion.
    EXPECT_LT(fastest, 0.1) << "rad/s";
}

TEST(Epos2Emulator, RefusesWhatTheRealDriveRefuses) {
    DriveConfig config = driveConfigFor(PlantParams{});
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), kDt, 1, Vec2(0.2, 0.8), config);
    canopen::SdoClient sdo(drives.masterBus(), 1, 0.05);
    auto abortOf = [](auto&& call) -> std::uint32_t {
        try {
            call();
        } catch (const canopen::SdoError& e) {
            return e.abortCode();
        }
        return 0;
    };
    EXPECT_EQ(abortOf([&] { sdo.writeU16(epos2::kStatusword, 0, 1); }), 0x06010002u);
    EXPECT_EQ(abortOf([&] { sdo.writeI8(epos2::kModesOfOperation, 0, 9); }), 0x06090030u);
    EXPECT_EQ(abortOf([&] { sdo.readUnsigned(0x2345, 0, 2); }), 0x06020000u);
    EXPECT_EQ(abortOf([&] { sdo.writeU8(epos2::kControlword, 0, 1); }), 0x06070010u);
    // Mapping a PDO that is still valid is refused; position is not an RPDO object.
    EXPECT_EQ(abortOf([&] { sdo.writeU8(epos2::kTpdoMapping, 0, 0); }), 0u);  // disabled by default
    sdo.writeU32(epos2::kRpdoCommunication, 1, canopen::rpdoId(0, 1));
    EXPECT_EQ(abortOf([&] { sdo.writeU8(epos2::kRpdoMapping, 0, 0); }), 0x08000022u);
    sdo.writeU32(epos2::kRpdoCommunication, 1, canopen::rpdoId(0, 1) | epos2::kPdoDisabled);
    EXPECT_EQ(abortOf([&] { sdo.writeU32(epos2::kRpdoMapping, 1, 0x60640020); }), 0x06040041u);
}

}  // namespace
}  // namespace exo::hal
