// Proves that CanExo's real-time path (read: SYNC, TPDO collection and decoding,
// supervision; write: RPDOs), the virtual bus, the emulated drives, the frame
// recorder and SimulatedExo never touch the heap, faults included.

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "hal/can/candump_log.h"
#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/nmt.h"
#include "hal/canopen/sdo_client.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/emulated_drives.h"
#include "hal/epos2/epos2_objects.h"
#include "hal/simulated_exo.h"

namespace exo::hal {
namespace {

// verifies: RC-15
TEST(HalNoAllocation, CanExoCyclesAndFaultsAllocateNothing) {
    const DriveConfig config = driveConfigFor(PlantParams{});
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), 0.001, 1, Vec2(0.2, 0.8), config);
    RecordingCanBus recorder(drives.masterBus(), 1 << 16);
    CanExo exo(recorder, config, 0.001);
    exo.configure();
    exo.activate();
    LoggedCanFrame drained;
    while (recorder.ring().pop(drained)) {
    }
    HardwareReading reading;
    long good = 0;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < 2000; ++k) {
        if (k == 500) drives.inject(EmulatedFault::CorruptFrame, 0);
        if (k == 1500) drives.inject(EmulatedFault::EmcyOverCurrent, 1);
        if (exo.read(reading) == HwStatus::Ok && exo.write(Vec2(3.0, -2.0)) == HwStatus::Ok) ++good;
        while (recorder.ring().pop(drained)) {
        }
    }
    test::countAllocations(false);
    EXPECT_EQ(good, 1500);
    EXPECT_EQ(exo.fault().code, FaultCode::DriveEmergency);
    EXPECT_EQ(test::allocationCount(), 0);
}

// The monotonic-clock paths: a stall, the heartbeat loss it reveals, missing TPDOs over
// it, the counters read back, an orderly stop and the safe state.
// verifies: RC-15
TEST(HalNoAllocation, CanExoStallsTimeoutsCountersAndSafeStateAllocateNothing) {
    DriveConfig config = driveConfigFor(PlantParams{});
    config.master_heartbeat_timeout_ms = 500;  // the drives outlast the stalls: master side
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), 0.001, 1, Vec2(0.2, 0.8), config,
                          &clock);
    CanExo exo(drives.masterBus(), config, 0.001);
    exo.configure();
    exo.activate();
    HardwareReading reading;
    CanCounters counters;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < 200; ++k) {
        exo.read(reading);
        exo.write(Vec2(3.0, -2.0));
        counters = exo.counters();
        clock.advance(0.001);
    }
    clock.advance(0.1);  // a stall with live drives
    exo.read(reading);
    exo.enterSafeState(FaultCode::None, "orderly stop");
    exo.read(reading);
    drives.inject(EmulatedFault::SyncSilence, 0);
    clock.advance(0.1);
    const HwStatus after_silence = exo.read(reading);
    exo.enterSafeState(FaultCode::SafetyTrip, "a second reason, ignored");
    exo.read(reading);
    counters = exo.counters();
    test::countAllocations(false);
    EXPECT_EQ(after_silence, HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::MissingFeedback);
    EXPECT_GT(counters.frames_sent, 600u);
    EXPECT_EQ(test::allocationCount(), 0);
}

// verifies: RC-15
TEST(HalNoAllocation, CanExoHeartbeatLossAfterAStallAllocatesNothing) {
    DriveConfig config = driveConfigFor(PlantParams{});
    config.master_heartbeat_timeout_ms = 500;
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), 0.001, 1, Vec2(0.2, 0.8), config,
                          &clock);
    CanExo exo(drives.masterBus(), config, 0.001);
    exo.configure();
    exo.activate();
    HardwareReading reading;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < 50; ++k) {
        exo.read(reading);
        exo.write(Vec2(3.0, -2.0));
        clock.advance(0.001);
    }
    drives.inject(EmulatedFault::HeartbeatLoss, 1);
    clock.advance(0.1);
    const HwStatus status = exo.read(reading);
    test::countAllocations(false);
    EXPECT_EQ(status, HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::HeartbeatLost);
    EXPECT_EQ(test::allocationCount(), 0);
}

// The master's heartbeat goes out from the cycle; the drives watching it fault when the
// loop stalls past their timeout, and the master's first read after the stall finds it.
// master: frames take their bit time on the wire: times measured on the bus clock move by it (the
// heartbeat count over 300 longer cycles)
// verifies: RC-15
TEST(HalNoAllocation, CanExoMasterHeartbeatAndTheDrivesTimeoutAllocateNothing) {
    const DriveConfig config = driveConfigFor(PlantParams{});
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), 0.001, 1, Vec2(0.2, 0.8), config,
                          &clock);
    RecordingCanBus recorder(drives.masterBus(), 1 << 16);
    CanExo exo(recorder, config, 0.001);
    exo.configure();
    exo.activate();
    LoggedCanFrame drained;
    while (recorder.ring().pop(drained)) {
    }
    HardwareReading reading;
    int heartbeats = 0;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < 300; ++k) {
        exo.read(reading);
        exo.write(Vec2(3.0, -2.0));
        while (recorder.ring().pop(drained)) {
            if (drained.frame.id == 0x77F) ++heartbeats;  // only the master sends it
        }
        clock.advance(0.001);
    }
    clock.advance(0.1);  // past the drives' 50 ms
    const HwStatus status = exo.read(reading);
    test::countAllocations(false);
    EXPECT_EQ(heartbeats, 30);
    EXPECT_EQ(status, HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::DriveEmergency);
    EXPECT_EQ(exo.fault().detail, 0x8130u);
    EXPECT_EQ(test::allocationCount(), 0);
}

// The emulator's own real-time paths on the timed bus, without our master: SYNC, the
// TPDOs after the processing time, synchronous and asynchronous RPDOs, the brake, the
// homing loop, a limit switch fault, a power cycle.
TEST(HalNoAllocation, TheEmulatedDrivesOnTheTimedBusAllocateNothing) {
    const DriveConfig config = driveConfigFor(PlantParams{});
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("exo"), 0.001, 1, Vec2(0.0, 0.785), config,
                          &clock);
    CanBus& bus = drives.masterBus();
    for (int node = 1; node <= 2; ++node) {
        canopen::SdoClient sdo(bus, node);
        auto map = [&](std::uint16_t comm, std::uint16_t mapping, std::uint32_t cob,
                       const canopen::PdoMapping& m, std::uint8_t type) {
            sdo.writeU32(comm, 1, cob | epos2::kPdoDisabled);
            sdo.writeU8(mapping, 0, 0);
            for (int i = 0; i < m.size(); ++i) {
                sdo.writeU32(mapping, static_cast<std::uint8_t>(i + 1), m.entry(i).mappingWord());
            }
            sdo.writeU8(mapping, 0, static_cast<std::uint8_t>(m.size()));
            sdo.writeU8(comm, 2, type);
            sdo.writeU32(comm, 1, cob);
        };
        map(epos2::kRpdoCommunication, epos2::kRpdoMapping, canopen::rpdoId(0, node),
            epos2::kRpdo1SetpointMapping, 1);
        map(epos2::kRpdoCommunication + 1, epos2::kRpdoMapping + 1, canopen::rpdoId(1, node),
            epos2::kRpdo2Mapping, 255);
        map(epos2::kTpdoCommunication, epos2::kTpdoMapping, canopen::tpdoId(0, node),
            epos2::kTpdo1CompactMapping, 1);
        map(epos2::kTpdoCommunication + 2, epos2::kTpdoMapping + 2, canopen::tpdoId(2, node),
            epos2::kTpdo3Mapping, 255);
        sdo.writeU16(epos2::kDigitalOutputConfiguration, 2, epos2::kOutputFunctionReadyFault);
        sdo.writeU16(epos2::kDigitalInputConfiguration, 1,
                     epos2::kInputFunctionNegativeLimitSwitch);
        sdo.writeU16(epos2::kProducerHeartbeat, 0, 10);
        sdo.writeI8(epos2::kHomingMethod, 0, epos2::kHomingIndexPositive);
        sdo.writeI8(epos2::kModesOfOperation, 0,
                    node == 1 ? epos2::kHomingMode : epos2::kCurrentMode);
        bus.send(canopen::makeNmtFrame(canopen::NmtCommand::Start, node));
    }
    auto rpdo2 = [](int node, std::uint16_t cw) {
        const std::uint32_t v[] = {cw, epos2::kBrakeReleaseBit};
        return epos2::kRpdo2Mapping.encode(canopen::rpdoId(1, node), v);
    };
    CanFrame got;
    double t = clock.now();
    long frames = 0;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < 3000; ++k) {
        clock.advanceTo(t);
        bus.send(canopen::makeSyncFrame());
        while (bus.receive(got, t + 0.0006) == CanStatus::Ok) ++frames;
        if (k == 2 || k == 3) {
            bus.send(rpdo2(1, k == 2 ? cia402::kShutdown : cia402::kEnableOperation));
            bus.send(rpdo2(2, k == 2 ? cia402::kShutdown : cia402::kEnableOperation));
        }
        if (k == 40) bus.send(rpdo2(1, cia402::kEnableOperation | epos2::kControlHomingStart));
        const std::uint32_t v[] = {canopen::asRaw(2000, 16)};  // the elbow down onto its switch
        bus.send(epos2::kRpdo1SetpointMapping.encode(canopen::rpdoId(0, 2), v));
        if (k == 2500) drives.inject(EmulatedFault::PowerCycle, 0);
        while (bus.receive(got, t + 0.00099) == CanStatus::Ok) ++frames;
        t += 0.001;
    }
    test::countAllocations(false);
    EXPECT_GT(frames, 6000);
    EXPECT_EQ(test::allocationCount(), 0);
}

TEST(HalNoAllocation, SimulatedExoAllocatesNothing) {
    SimulatedExo exo(PlantParams{}, parseSubject("s2"), 0.001, 1, Vec2(0.2, 0.8));
    HardwareReading before;
    test::resetAllocationCount();
    test::countAllocations(true);
    const HwStatus unconfigured = exo.read(before);
    test::countAllocations(false);
    EXPECT_EQ(unconfigured, HwStatus::NotActive);
    exo.configure();
    exo.activate();
    HardwareReading reading;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < 1000; ++k) {
        exo.read(reading);
        exo.write(Vec2(3.0, -2.0));
    }
    exo.enterSafeState(FaultCode::EmergencyStop, "test");
    exo.enterSafeState(FaultCode::SafetyTrip, "a second reason, ignored");
    exo.read(reading);
    test::countAllocations(false);
    EXPECT_EQ(reading.torque_measured, Vec2::Zero());
    EXPECT_EQ(test::allocationCount(), 0);
}

TEST(HalNoAllocation, TheCounterSeesAnAllocation) {
    test::resetAllocationCount();
    test::countAllocations(true);
    auto* p = new std::vector<double>(100);
    test::countAllocations(false);
    delete p;
    EXPECT_GE(test::allocationCount(), 1);
}

}  // namespace
}  // namespace exo::hal
