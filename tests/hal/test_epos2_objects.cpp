// The emulated EPOS2's objects of hal/README.md: identity and versions for the
// commissioning record, motor data (current mode clamps its setpoint), the stored
// following error, quick-stop option and software position limits (enforced once
// referenced), the digital outputs, and what a PDO may map.
#include <gtest/gtest.h>

#include "emulator_fixture.h"
#include "hal/canopen/emcy.h"

namespace exo::hal {
namespace {

using test::kElbow;
using test::kShoulder;

class Objects : public test::EmulatorFixture {};

TEST_F(Objects, IdentityAndVersions) {
    EXPECT_EQ(master.read(kShoulder, epos2::kIdentity, 0, 1), 4u);
    EXPECT_EQ(master.read(kShoulder, epos2::kIdentity, 1, 4), 0x000000FBu) << "maxon";
    EXPECT_EQ(master.read(kShoulder, epos2::kIdentity, 2, 4), 375711u);
    EXPECT_EQ(master.read(kShoulder, epos2::kIdentity, 3, 4), 0x00010000u);
    const std::uint32_t s1 = master.read(kShoulder, epos2::kIdentity, 4, 4);
    const std::uint32_t s2 = master.read(kElbow, epos2::kIdentity, 4, 4);
    EXPECT_EQ(s1, EmulatedDevice{}.joints[0].serial_number);
    EXPECT_NE(s1, s2);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kIdentity, 4, 1, 4), 0x06010002u);
    EXPECT_EQ(master.read(kShoulder, epos2::kVersion, 1, 2), 0x2126u);
    EXPECT_EQ(master.read(kShoulder, epos2::kVersion, 2, 2), 0x6220u);
}

TEST(ObjectsSerial, TheSerialNumberIsTheDevices) {
    EmulatedDevice device;
    device.joints[1].serial_number = 0x12345678;
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), test::kPeriod, 1, device,
                          driveConfigFor(PlantParams{}), &clock);
    test::RawMaster master(drives, clock);
    EXPECT_EQ(master.read(kElbow, epos2::kIdentity, 4, 4), 0x12345678u);
}

// Current mode: the setpoint clamped to the output current limit (0x6410 sub 2) and the
// amplifier's own maximum; the statusword's internal limit bit says so.
TEST_F(Objects, CurrentModeClampsToTheMotorDataAndTheHardware) {
    EXPECT_EQ(master.read(kShoulder, epos2::kMotorData, 1, 2), 5000u);
    EXPECT_EQ(master.read(kShoulder, epos2::kMotorData, 2, 2), 10000u);
    master.enable(kShoulder, epos2::kCurrentMode);
    master.writeU16(kShoulder, epos2::kCurrentModeSetpoint, 0, 11000);
    EXPECT_DOUBLE_EQ(plant().appliedCurrent(0), 10.0) << "the power-on output limit";
    EXPECT_NE(master.statusword(kShoulder) & epos2::kStatusInternalLimit, 0);
    master.writeU16(kShoulder, epos2::kMotorData, 2, 3000);
    EXPECT_DOUBLE_EQ(plant().appliedCurrent(0), 3.0);
    master.writeU16(kShoulder, epos2::kCurrentModeSetpoint, 0, static_cast<std::uint16_t>(-2500));
    EXPECT_DOUBLE_EQ(plant().appliedCurrent(0), -2.5);
    EXPECT_EQ(master.statusword(kShoulder) & epos2::kStatusInternalLimit, 0);
    master.writeU16(kShoulder, epos2::kMotorData, 2, 20000);
    master.writeU16(kShoulder, epos2::kCurrentModeSetpoint, 0, 15000);
    EXPECT_DOUBLE_EQ(plant().appliedCurrent(0), PlantParams{}.actuators[0].current_limit);
    EXPECT_EQ(static_cast<std::int16_t>(master.read(kShoulder, epos2::kCurrentActual, 0, 2)),
              12000);
}

TEST_F(Objects, StoredParametersReadBack) {
    master.writeU32(kShoulder, epos2::kMaxFollowingError, 0, 12345);
    EXPECT_EQ(master.read(kShoulder, epos2::kMaxFollowingError, 0, 4), 12345u);
    EXPECT_EQ(master.read(kShoulder, epos2::kQuickStopOptionCode, 0, 2), 2u);
    master.writeU16(kShoulder, epos2::kQuickStopOptionCode, 0, 6);
    EXPECT_EQ(master.read(kShoulder, epos2::kQuickStopOptionCode, 0, 2), 6u);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kQuickStopOptionCode, 0, 3, 2), 0x06090030u);
    EXPECT_EQ(master.read(kShoulder, epos2::kSoftwarePositionLimit, 0, 1), 2u);
    master.writeU32(kShoulder, epos2::kSoftwarePositionLimit, 1, static_cast<std::uint32_t>(-500));
    master.writeU32(kShoulder, epos2::kSoftwarePositionLimit, 2, 700);
    EXPECT_EQ(
        static_cast<std::int32_t>(master.read(kShoulder, epos2::kSoftwarePositionLimit, 1, 4)),
        -500);
    EXPECT_EQ(master.read(kShoulder, epos2::kSoftwarePositionLimit, 2, 4), 700u);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kSoftwarePositionLimit, 1, 1, 2), 0x06070010u);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kHomingMethod, 0, 7, 1), 0x06090030u)
        << "a method we do not emulate";
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalOutputConfiguration, 0, 1), 5u);
    master.writeU16(kShoulder, epos2::kDigitalOutputConfiguration, 2, 0);
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalOutputConfiguration, 2, 2), 0u);
    master.writeU16(kShoulder, epos2::kDigitalOutputFunctionalities, 1, 0x8000);
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalOutputFunctionalities, 1, 2), 0x8000u);
}

// Not referenced, the limits are not enforced; referenced, leaving them faults the
// powered drive with EMCY 0xFF09.
TEST_F(Objects, SoftwarePositionLimitsActOnceReferenced) {
    master.writeU32(kShoulder, epos2::kSoftwarePositionLimit, 1, static_cast<std::uint32_t>(-400));
    master.writeU32(kShoulder, epos2::kSoftwarePositionLimit, 2, 400);
    master.currentMode(kShoulder, 2500);
    master.cycles(200);
    EXPECT_GT(master.position(kShoulder), 400);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::OperationEnabled) << "not referenced";
    // Home here (method 35), then back to current mode: the shoulder rises on.
    master.writeU16(kShoulder, epos2::kCurrentModeSetpoint, 0, 0);
    master.sdo(kShoulder).writeI8(epos2::kHomingMethod, 0, epos2::kHomingActualPosition);
    master.sdo(kShoulder).writeI8(epos2::kModesOfOperation, 0, epos2::kHomingMode);
    master.writeU16(kShoulder, epos2::kControlword, 0,
                    cia402::kEnableOperation | epos2::kControlHomingStart);
    master.cycles(2);
    ASSERT_TRUE(drives.drive(0).referenced());
    master.sdo(kShoulder).writeI8(epos2::kModesOfOperation, 0, epos2::kCurrentMode);
    master.writeU16(kShoulder, epos2::kCurrentModeSetpoint, 0, 2500);
    master.heard();
    int k = 0;
    for (; k < 2000 && drives.drive(0).state() != cia402::State::Fault; ++k) master.cycle();
    ASSERT_EQ(drives.drive(0).state(), cia402::State::Fault);
    EXPECT_NEAR(master.position(kShoulder), 400, 60) << "at the limit";
    bool emcy = false;
    for (const CanFrame& f : master.heard()) {
        const auto e = f.id == canopen::emcyId(kShoulder) ? canopen::decodeEmcy(f) : std::nullopt;
        if (e && e->error_code == 0xFF09) emcy = true;
    }
    EXPECT_TRUE(emcy);
}

TEST_F(Objects, WhatAPdoMayMap) {
    using epos2::rpdoMappableBits;
    using epos2::tpdoMappableBits;
    EXPECT_EQ(tpdoMappableBits(epos2::kDigitalInputFunctionalities, 1), 16);
    EXPECT_EQ(tpdoMappableBits(epos2::kDigitalInputFunctionalities, 2), 0);
    EXPECT_EQ(rpdoMappableBits(epos2::kDigitalOutputFunctionalities, 1), 16);
    EXPECT_EQ(rpdoMappableBits(epos2::kPositionActual, 0), 0);
    master.writeU32(kShoulder, epos2::kRpdoCommunication + 1, 1,
                    canopen::rpdoId(1, kShoulder) | epos2::kPdoDisabled);
    master.writeU8(kShoulder, epos2::kRpdoMapping + 1, 0, 0);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kRpdoMapping + 1, 2, 0x20780110, 4), 0u);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kRpdoMapping + 1, 1, 0x20780210, 4), 0x06040041u);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kTpdoCommunication, 3, 10, 2), 0u);
    master.writeU32(kShoulder, epos2::kTpdoCommunication, 1, canopen::tpdoId(0, kShoulder));
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kTpdoCommunication, 3, 10, 2), 0x08000022u)
        << "no inhibit time change while the PDO is valid";
}

}  // namespace
}  // namespace exo::hal
