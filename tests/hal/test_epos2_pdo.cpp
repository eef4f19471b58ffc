// The emulated EPOS2's PDOs by CiA 301: a synchronous RPDO acts at the next SYNC, an
// asynchronous one on arrival; synchronous TPDOs leave the drive's processing time after
// the SYNC and take their bits on the wire, every n-th SYNC for type n.
#include <gtest/gtest.h>

#include "emulator_fixture.h"
#include "hal/can/can_bit_timing.h"
#include "hal/canopen/sdo_client.h"

namespace exo::hal {
namespace {

using test::find;
using test::kElbow;
using test::kShoulder;

class Pdos : public test::EmulatorFixture {
  protected:
    CanFrame setpoint(int node, std::int16_t ma) {
        const std::uint32_t v[] = {canopen::asRaw(ma, 16)};
        return epos2::kRpdo1SetpointMapping.encode(canopen::rpdoId(0, node), v);
    }
    CanFrame rpdo2(int node, std::uint16_t controlword, std::uint16_t outputs) {
        const std::uint32_t v[] = {controlword, outputs};
        return epos2::kRpdo2Mapping.encode(canopen::rpdoId(1, node), v);
    }
    // Lets the frames sent so far arrive (no SYNC).
    void settle() {
        CanFrame f;
        while (master.bus().receive(f, clock.now() + 0.0005) == CanStatus::Ok) {
        }
    }
};

TEST_F(Pdos, ASynchronousRpdoActsAtTheNextSync) {
    master.mapPdo(kShoulder, true, 0, epos2::kRpdo1SetpointMapping, 1);
    master.currentMode(kShoulder, 0);
    master.nmt(canopen::NmtCommand::Start, kShoulder);
    master.cycle({setpoint(kShoulder, 1500)});
    EXPECT_EQ(plant().appliedCurrent(0), 0.0) << "applied before the next SYNC";
    master.cycle({setpoint(kShoulder, -700), setpoint(kShoulder, 900)});
    EXPECT_DOUBLE_EQ(plant().appliedCurrent(0), 1.5) << "not applied at the SYNC";
    master.cycle();
    EXPECT_DOUBLE_EQ(plant().appliedCurrent(0), 0.9) << "the last one before the SYNC wins";
}

TEST_F(Pdos, AnAsynchronousRpdoActsOnArrival) {
    master.mapPdo(kElbow, true, 1, epos2::kRpdo2Mapping, epos2::kTransmissionAsync);
    master.wireBrake(kElbow);
    master.nmt(canopen::NmtCommand::Start, kElbow);
    master.cycle();
    master.bus().send(rpdo2(kElbow, cia402::kShutdown, 0));
    settle();
    EXPECT_EQ(drives.drive(1).state(), cia402::State::ReadyToSwitchOn) << "no SYNC came";
    master.bus().send(rpdo2(kElbow, cia402::kEnableOperation, epos2::kBrakeReleaseBit));
    settle();
    EXPECT_EQ(drives.drive(1).state(), cia402::State::OperationEnabled);
    EXPECT_TRUE(plant().brakeCoil(1)) << "the brake's output, in the same frame";
}

TEST_F(Pdos, TheSameRpdoAsTypeOneWaitsForTheSync) {
    master.mapPdo(kElbow, true, 1, epos2::kRpdo2Mapping, epos2::kTransmissionOnSync);
    master.nmt(canopen::NmtCommand::Start, kElbow);
    master.cycle();
    master.bus().send(rpdo2(kElbow, cia402::kShutdown, 0));
    settle();
    EXPECT_EQ(drives.drive(1).state(), cia402::State::SwitchOnDisabled);
    master.cycle();
    EXPECT_EQ(drives.drive(1).state(), cia402::State::ReadyToSwitchOn);
    // An SDO-written controlword acts at once.
    master.writeU16(kElbow, epos2::kControlword, 0, cia402::kEnableOperation);
    EXPECT_EQ(drives.drive(1).state(), cia402::State::OperationEnabled);
}

// SYNC on the wire (its bits), the drives' processing time, then their TPDOs one after
// the other in identifier order, each its own bits long.
TEST_F(Pdos, TpdosLeaveTheProcessingTimeAfterTheSync) {
    for (int node : {kShoulder, kElbow}) {
        master.mapPdo(node, false, 0, epos2::kTpdo1Mapping, 1);
        master.mapPdo(node, false, 1, epos2::kTpdo2Mapping, 1);
        master.nmt(canopen::NmtCommand::Start, node);
    }
    master.cycle();
    const std::vector<CanFrame> got = master.cycle();
    const double t0 = master.lastSync();
    const double sync = frameBits(canopen::makeSyncFrame()) * 1e-6;
    double at = t0 + sync + EmulatedDevice{}.processing_time_s;
    ASSERT_EQ(got.size(), 4u);
    const std::uint32_t order[] = {0x181, 0x182, 0x281, 0x282};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(got[i].id, order[i]);
        at += frameBits(got[i]) * 1e-6;
        EXPECT_NEAR(got[i].timestamp, at, 1e-12) << "frame " << i;
    }
    // 51 + 150 + four 6-byte frames of 100 to 115 bits: past the default 0.5 ms wait.
    EXPECT_GT(got[3].timestamp - t0, 0.0006);
}

TEST_F(Pdos, TypeNGoesOutEveryNthSyncAndTypeZeroOnChange) {
    master.mapPdo(kShoulder, false, 0, epos2::kTpdo1Mapping, 3);
    master.mapPdo(kShoulder, false, 1, epos2::kTpdo2Mapping, 0);
    master.nmt(canopen::NmtCommand::Start, kShoulder);
    int tpdo1 = 0;
    int tpdo2 = 0;
    for (int k = 0; k < 9; ++k) {
        const std::vector<CanFrame> got = master.cycle();
        tpdo1 += find(got, 0x181) != nullptr ? 1 : 0;
        tpdo2 += find(got, 0x281) != nullptr ? 1 : 0;
    }
    EXPECT_EQ(tpdo1, 3);
    EXPECT_EQ(tpdo2, 1) << "braked and off: nothing changed after the first";
    master.currentMode(kShoulder, 1000);
    const std::vector<CanFrame> got = master.cycle();
    EXPECT_NE(find(got, 0x281), nullptr) << "the current changed";
}

// Bitrate 0: the untimed bus of before (frames arrive as they are sent, the TPDOs with
// the SYNC, one period per SYNC on the drives' own clock).
TEST(PdosUntimed, TpdosComeWithTheSync) {
    EmulatedDevice device;
    device.bitrate = 0.0;
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), test::kPeriod, 1, device,
                          driveConfigFor(PlantParams{}));
    EXPECT_FALSE(drives.network().timed());
    CanBus& bus = drives.masterBus();
    canopen::SdoClient sdo(bus, kShoulder);
    sdo.writeU32(epos2::kTpdoCommunication, 1, canopen::tpdoId(0, kShoulder) | epos2::kPdoDisabled);
    sdo.writeU8(epos2::kTpdoMapping, 0, 0);
    sdo.writeU32(epos2::kTpdoMapping, 1, epos2::kTpdo1Mapping.entry(0).mappingWord());
    sdo.writeU8(epos2::kTpdoMapping, 0, 1);
    sdo.writeU8(epos2::kTpdoCommunication, 2, 1);
    sdo.writeU32(epos2::kTpdoCommunication, 1, canopen::tpdoId(0, kShoulder));
    bus.send(canopen::makeNmtFrame(canopen::NmtCommand::Start, kShoulder));
    const double before = drives.clock().now();
    bus.send(canopen::makeSyncFrame());
    CanFrame got;
    ASSERT_EQ(bus.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(got.id, 0x181u);
    EXPECT_EQ(got.timestamp, before);
    EXPECT_NEAR(drives.clock().now(), before + test::kPeriod, 1e-12);
}

}  // namespace
}  // namespace exo::hal
