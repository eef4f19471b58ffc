// Proves that CanExo's real-time path (read: SYNC, TPDO collection and decoding,
// supervision; write: RPDOs), the virtual bus, the emulated drives, the frame
// recorder and SimulatedExo never touch the heap, faults included.

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "hal/can/candump_log.h"
#include "hal/can_exo.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/emulated_drives.h"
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
