// A drive that loses its supply and comes back (--inject power-cycle[:elbow]@S): power
// stage and outputs off at once, its object dictionary as at power-on, a boot-up
// message, pre-operational, the position counting from 0 where the motor is, the home
// lost; the brake falls on by itself.
#include <gtest/gtest.h>

#include "emulator_fixture.h"
#include "hal/epos2/emulated_fault_injector.h"
#include "scripted_peer.h"

namespace exo::hal {
namespace {

using test::kElbow;
using test::kShoulder;

class PowerCycle : public test::EmulatorFixture {
  protected:
    // Both drives set up as a master would: heartbeats, TPDO1, homed (method 35: here),
    // then current mode with the brake released and a current that lifts the shoulder.
    void SetUp() override {
        for (int node : {kShoulder, kElbow}) {
            master.mapPdo(node, false, 0, epos2::kTpdo1Mapping, 1);
            master.writeU16(node, epos2::kProducerHeartbeat, 0, 10);
            master.writeU32(node, epos2::kConsumerHeartbeat, 1, 0x007F0032);
            master.sdo(node).writeI8(epos2::kHomingMethod, 0, epos2::kHomingActualPosition);
            master.wireBrake(node);
            master.enable(node, epos2::kHomingMode);
            master.writeU16(node, epos2::kControlword, 0,
                            cia402::kEnableOperation | epos2::kControlHomingStart);
            master.nmt(canopen::NmtCommand::Start, node);
        }
        master.cycles(3);
        for (int node : {kShoulder, kElbow}) {
            ASSERT_NE(master.statusword(node) & epos2::kStatusReferenced, 0);
            master.sdo(node).writeI8(epos2::kModesOfOperation, 0, epos2::kCurrentMode);
        }
        master.writeU16(kShoulder, epos2::kCurrentModeSetpoint, 0, 3000);
        master.writeU16(kElbow, epos2::kCurrentModeSetpoint, 0, static_cast<std::uint16_t>(-300));
        master.brake(kShoulder, true);
        master.brake(kElbow, true);
        master.cycles(150);
        ASSERT_GT(q(0), 0.05) << "the shoulder rose";
        master.heard();
    }
};

TEST_F(PowerCycle, TheDriveBootsAgainFromScratch) {
    const double at = q(0);
    const std::int32_t counted = master.position(kShoulder);
    EXPECT_GT(counted, 1000);
    drives.inject(EmulatedFault::PowerCycle, 0);
    EXPECT_EQ(plant().appliedCurrent(0), 0.0) << "the power stage at once";
    EXPECT_FALSE(plant().brakeCoil(0)) << "the outputs at once";
    EXPECT_EQ(drives.drive(0).state(), cia402::State::SwitchOnDisabled);
    EXPECT_EQ(drives.drive(0).nmtState(), canopen::NmtState::PreOperational);
    const std::vector<CanFrame> heard = master.heard(0.001);
    const CanFrame* boot = test::find(heard, 0x701);
    ASSERT_NE(boot, nullptr);
    EXPECT_EQ(test::bytesOf(*boot), (std::vector<std::uint8_t>{0x00}));
    // The dictionary as at power-on.
    EXPECT_EQ(master.read(kShoulder, epos2::kConsumerHeartbeat, 1, 4), 0u);
    EXPECT_EQ(master.read(kShoulder, epos2::kProducerHeartbeat, 0, 2), 0u);
    EXPECT_NE(master.read(kShoulder, epos2::kTpdoCommunication, 1, 4) & epos2::kPdoDisabled, 0u);
    EXPECT_EQ(master.read(kShoulder, epos2::kTpdoMapping, 0, 1), 0u);
    EXPECT_EQ(master.read(kShoulder, epos2::kModesOfOperationDisplay, 0, 1), 0u);
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalOutputConfiguration, 2, 2), 14u);
    EXPECT_EQ(master.read(kShoulder, epos2::kDigitalOutputFunctionalities, 1, 2), 0u);
    EXPECT_EQ(master.read(kShoulder, epos2::kCurrentModeSetpoint, 0, 2), 0u);
    // Counting from where the motor was; no home.
    EXPECT_EQ(master.statusword(kShoulder) & epos2::kStatusReferenced, 0);
    EXPECT_FALSE(drives.drive(0).referenced());
    const double cycled_at = q(0);
    EXPECT_NEAR(master.position(kShoulder), 0, 1);
    std::vector<CanFrame> got;
    for (int k = 0; k < 40; ++k) {
        const std::vector<CanFrame> c = master.cycle();
        got.insert(got.end(), c.begin(), c.end());
    }
    EXPECT_EQ(test::find(got, 0x181), nullptr) << "pre-operational, PDOs off";
    EXPECT_NE(test::find(got, 0x182), nullptr) << "the elbow's drive goes on";
    EXPECT_EQ(test::find(got, 0x701), nullptr) << "and its heartbeat is off";
    EXPECT_TRUE(plant().brakeEngaged(0)) << "the brake fell on by itself";
    const double held = q(0);
    master.cycles(20);
    EXPECT_EQ(q(0), held);
    EXPECT_NEAR(master.position(kShoulder), countsPerJointRad(0) * (held - cycled_at), 1.0);
    EXPECT_NE(at, 0.0);
    EXPECT_EQ(drives.drive(1).state(), cia402::State::OperationEnabled);
}

TEST_F(PowerCycle, IsInjectedByNameAtItsTime) {
    EmulatedFaultInjector injector(drives);
    EXPECT_EQ(injector.faultId("heartbeat-loss"), 0) << "the other faults keep their ids";
    EXPECT_EQ(injector.faultId("bus-off"), 14);
    const int id = injector.faultId("power-cycle:elbow");
    EXPECT_EQ(id, 17);
    injector.inject(id);
    EXPECT_NE(test::find(master.heard(0.001), 0x702), nullptr);
    EXPECT_FALSE(drives.drive(1).referenced());
    EXPECT_TRUE(drives.drive(0).referenced());
    // Scheduled: at the first SYNC at or after its session time.
    drives.schedule(EmulatedFault::PowerCycle, drives.drive(0).time() + 0.010, 0);
    master.cycles(9);
    EXPECT_TRUE(drives.drive(0).referenced());
    master.cycles(2);
    EXPECT_FALSE(drives.drive(0).referenced());
}

}  // namespace
}  // namespace exo::hal
