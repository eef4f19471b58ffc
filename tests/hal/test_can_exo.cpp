// CanExo over the emulated drives: start-up, the cycle's units, safe state.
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

// master: the setpoint is a motor current (the elbow's motor is wired -1), RPDO1 acts at the next
// SYNC and its TPDO shows it a SYNC later, the brake needs output 1 (0x2078) and output 2
// ready/fault, and the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
TEST_F(CanExoFixture, ReadsJointUnitsFromMotorUnits) {
    ASSERT_TRUE(cycle(Vec2::Zero()));
    // The drives' encoders are incremental and count from 0 at power-on: before a homing
    // the master reads 0 wherever the arm is (here (0.2, 0.8)).
    EXPECT_NEAR(reading.q[0], 0.0, 1e-4);
    EXPECT_NEAR(reading.q[1], 0.0, 1e-4);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(cia402::decodeStatusword(reading.statusword[j]), cia402::State::OperationEnabled);
    }
    // A torque command arrives as the current that makes it: tau / (kt N eta), in mA.
    ASSERT_TRUE(cycle(Vec2(3.479, 1.0)));
    ASSERT_TRUE(cycle(Vec2(3.479, 1.0)));
    const double per_amp_0 = PlantParams{}.actuators[0].torquePerAmp();
    const double per_amp_1 = PlantParams{}.actuators[1].torquePerAmp();
    EXPECT_NEAR(reading.current[0], 3.479 / per_amp_0, 1e-3);
    EXPECT_NEAR(reading.current[1], 1.0 / per_amp_1, 1e-3);
    // The measured current (0x6078) back as joint torque: the setpoint's conversion inverted.
    EXPECT_NEAR(reading.torque_measured[0], reading.current[0] * per_amp_0, 1e-12);
    EXPECT_NEAR(reading.torque_measured[1], reading.current[1] * per_amp_1, 1e-12);
    EXPECT_NEAR(reading.torque_measured[0], 3.479, 0.5e-3 * per_amp_0);
    EXPECT_NEAR(reading.time, 2 * kDt, 1e-12);
}

// master: 0x6410 sub 2 (output current limit) is 10 A at power-on: write 12 A; and the TPDOs now
// arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us processing), past tpdo_wait_s =
// 0.5 ms, and can-emulated's clock jumps to the next period as the SYNC is sent, after read() took
// its time
// verifies: RC-6
TEST_F(CanExoFixture, CommandsAreClampedToTheCurrentLimit) {
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(cycle(Vec2(1000.0, -1000.0)));
    EXPECT_NEAR(reading.current[0], 12.0, 1e-3);
    EXPECT_NEAR(reading.current[1], -12.0, 1e-3);
    EXPECT_NEAR(exo.torqueLimits()[0], PlantParams{}.torqueLimits()[0], 1e-9);
}

// master: RPDO1 (type 1) acts at the next SYNC: the shutdown of the safe state / stop needs an
// asynchronous RPDO (README: RPDO2, type 255)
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

// master: RPDO1 (type 1) acts at the next SYNC: the shutdown of the safe state / stop needs an
// asynchronous RPDO (README: RPDO2, type 255)
// verifies: RC-5 RC-7
TEST_F(CanExoFixture, NonFiniteTorqueIsRefusedIntoTheSafeState) {
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.write(Vec2(std::nan(""), 0.0)), HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::NonFiniteCommand);
    ASSERT_EQ(exo.read(reading), HwStatus::Fault);
    EXPECT_NE(drives.drive(0).state(), cia402::State::OperationEnabled);
}

// verifies: RC-20
TEST_F(CanExoFixture, ConfigureResetsADriveFault) {
    drives.inject(EmulatedFault::DriveFault, 1);
    EXPECT_FALSE(cycle());
    exo.configure();
    exo.activate();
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
