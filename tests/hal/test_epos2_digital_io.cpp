// The emulated EPOS2's digital inputs as the EPOS2 reads them (0x2070 functionality per
// input, 0x2071 state / mask / polarity / execution mask), the limit switches wired to
// inputs 1 (the joint's low end) and 2 (its high end), the fault a limit switch makes,
// and TPDO3 on change with its inhibit time.
#include <gtest/gtest.h>

#include "emulator_fixture.h"
#include "hal/canopen/emcy.h"

namespace exo::hal {
namespace {

using test::kElbow;
using test::kShoulder;

EmulatedDevice poweredOnAt(double shoulder, double elbow) {
    EmulatedDevice d;
    d.power_on_posture = Vec2(shoulder, elbow);
    return d;
}

std::uint16_t inputs(test::RawMaster& m, int node) {
    return static_cast<std::uint16_t>(m.read(node, epos2::kDigitalInputFunctionalities, 1, 2));
}

std::vector<canopen::EmcyMessage> emcys(const std::vector<CanFrame>& frames, int node) {
    std::vector<canopen::EmcyMessage> out;
    for (const CanFrame& f : frames) {
        if (f.id != canopen::emcyId(node)) continue;
        if (const auto e = canopen::decodeEmcy(f)) out.push_back(*e);
    }
    return out;
}

// The shoulder rests on its low-end switch (stop -0.70, switch 0.06 inside it), the
// elbow in the middle of its range.
class OnTheLowSwitch : public test::EmulatorFixture {
  protected:
    OnTheLowSwitch() : EmulatorFixture(poweredOnAt(-0.66, 0.785)) {}
};

TEST_F(OnTheLowSwitch, InputsReadAsConfigured) {
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalInputConfiguration, 1, 2), 15u);
    EXPECT_EQ(inputs(master, kShoulder), 1u << 15) << "input 1 (general purpose A) is on";
    EXPECT_EQ(inputs(master, kElbow), 0u);
    master.writeU16(kShoulder, epos2::kDigitalInputConfiguration, 1,
                    epos2::kInputFunctionNegativeLimitSwitch);
    EXPECT_EQ(inputs(master, kShoulder), 1u);
    master.writeU16(kShoulder, epos2::kDigitalInputFunctionalities, 3, 0x0001);  // active low
    EXPECT_EQ(inputs(master, kShoulder), 0u);
    master.writeU16(kShoulder, epos2::kDigitalInputFunctionalities, 3, 0x0000);
    master.writeU16(kShoulder, epos2::kDigitalInputFunctionalities, 2, 0xFFFE);  // masked
    EXPECT_EQ(inputs(master, kShoulder), 0u);
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kDigitalInputFunctionalities, 1, 0, 2), 0x06010002u)
        << "the state is read-only";
    EXPECT_EQ(master.abortOf(kShoulder, epos2::kDigitalInputConfiguration, 1, 16, 2), 0x06090030u);
}

TEST_F(OnTheLowSwitch, ALimitSwitchFaultsThePoweredDrive) {
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    master.writeU16(kShoulder, epos2::kControlword, 0, cia402::kShutdown);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::ReadyToSwitchOn) << "not powered yet";
    master.heard();
    master.writeU16(kShoulder, epos2::kControlword, 0, cia402::kSwitchOn);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::Fault);
    const auto e = emcys(master.heard(), kShoulder);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].error_code, 0xFF06);
    EXPECT_EQ(e[0].error_register, 0x81) << "generic and manufacturer-specific";
    EXPECT_EQ(master.read(kShoulder, epos2::kErrorRegister, 0, 1), 0x81u);
}

TEST_F(OnTheLowSwitch, OnlyTheExecutionMaskMakesItAFault) {
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalInputFunctionalities, 4, 2), 0x0003u);
    master.writeU16(kShoulder, epos2::kDigitalInputFunctionalities, 4, 0x0000);
    master.enable(kShoulder, epos2::kCurrentMode);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::OperationEnabled);
}

TEST_F(OnTheLowSwitch, InHomingModeTheSwitchIsNoFault) {
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    master.enable(kShoulder, epos2::kHomingMode);
    master.cycles(3);
    EXPECT_EQ(drives.drive(0).state(), cia402::State::OperationEnabled);
}

// Reading 0x2071 sub 1 by TPDO3 (asynchronous): sent when it changes, then no sooner
// than the inhibit time (5 ms here) after the last, with the value of that moment.
TEST_F(OnTheLowSwitch, Tpdo3GoesOutOnChangeWithItsInhibitTime) {
    const canopen::PdoMapping tpdo3{{epos2::kDigitalInputFunctionalities, 1, 16}};
    master.mapPdo(kShoulder, false, 2, tpdo3, epos2::kTransmissionAsync, 50);
    master.listener().setFilters(nullptr, 0);
    master.heard();
    master.nmt(canopen::NmtCommand::Start, kShoulder);
    master.cycles(2);
    auto tpdo3s = [&] {
        std::vector<CanFrame> out;
        for (const CanFrame& f : master.heard()) {
            if (f.id == 0x381) out.push_back(f);
        }
        return out;
    };
    std::vector<CanFrame> got = tpdo3s();
    ASSERT_EQ(got.size(), 1u) << "the first on entering operational";
    EXPECT_EQ(got[0].data[1], 0x80) << "input 1 = general purpose A (bit 15)";
    const double first = got[0].timestamp;
    master.cycles(10);
    EXPECT_TRUE(tpdo3s().empty()) << "no change, nothing sent";
    master.writeU16(kShoulder, epos2::kDigitalInputConfiguration, 1,
                    epos2::kInputFunctionNegativeLimitSwitch);  // bit 15 -> bit 0
    master.cycle();
    master.writeU16(kShoulder, epos2::kDigitalInputFunctionalities, 3, 0x0001);  // -> 0
    master.cycle();
    got = tpdo3s();
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].data[0], 0x01);
    const double second = got[0].timestamp;
    EXPECT_GT(second - first, 0.005);
    master.cycles(6);
    got = tpdo3s();
    ASSERT_EQ(got.size(), 1u) << "the change held back by the inhibit time";
    EXPECT_EQ(got[0].data[0], 0x00);
    EXPECT_NEAR(got[0].timestamp - second, 0.005, 0.0002) << "at the inhibit time's end";
}

// Driven into its low-end switch, the powered shoulder faults there: the current goes
// off at once, the brake falls on after its delay, the joint stops near the switch.
TEST(LimitSwitch, DrivingOntoItFaultsTheDriveAtTheSwitch) {
    EmulatedDevice device = poweredOnAt(-0.45, 0.785);
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), test::kPeriod, 1, device,
                          driveConfigFor(PlantParams{}), &clock);
    test::RawMaster master(drives, clock);
    master.limitSwitches(kShoulder, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    master.currentMode(kShoulder, -3000);
    const double low_switch = drives.plant().lowSwitchAngle(0);
    EXPECT_NEAR(low_switch, -0.64, 1e-12);
    int k = 0;
    for (; k < 3000 && drives.drive(0).state() != cia402::State::Fault; ++k) master.cycle();
    ASSERT_EQ(drives.drive(0).state(), cia402::State::Fault) << "never reached the switch";
    EXPECT_NEAR(drives.plant().jointAngle(0), low_switch, 0.005);
    EXPECT_EQ(drives.plant().appliedCurrent(0), 0.0);
    EXPECT_FALSE(drives.plant().brakeCoil(0));
    master.cycles(15);
    EXPECT_TRUE(drives.plant().brakeEngaged(0));
    EXPECT_GT(drives.plant().jointAngle(0), drives.plant().params().stops[0].position_min);
}

TEST(LimitSwitch, ThePositiveOneAtTheHighEnd) {
    EmulatedDevice device = poweredOnAt(0.0, 2.56);  // the elbow past its high switch
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), test::kPeriod, 1, device,
                          driveConfigFor(PlantParams{}), &clock);
    test::RawMaster master(drives, clock);
    // Input 2 is the switch at the high end whatever the motor's polarity.
    EXPECT_EQ(inputs(master, kElbow), 1u << 14);
    master.limitSwitches(kElbow, epos2::kInputFunctionNegativeLimitSwitch,
                         epos2::kInputFunctionPositiveLimitSwitch);
    master.heard();
    master.enable(kElbow, epos2::kCurrentMode);
    EXPECT_EQ(drives.drive(1).state(), cia402::State::Fault);
    const auto e = emcys(master.heard(), kElbow);
    ASSERT_FALSE(e.empty());
    EXPECT_EQ(e[0].error_code, 0xFF07);
}

}  // namespace
}  // namespace exo::hal
