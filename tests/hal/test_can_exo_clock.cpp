// CanExo's timeouts run on the bus's monotonic clock, not in cycles: the loop is stalled
// (a ManualClock moved 100 ms with no read) and the first read() after the stall sees
// what happened meanwhile. Deterministic: nothing here waits for real time.
// These stalls test the master's own supervision: the drives watch the master's
// heartbeat with a timeout longer than the stall (the drives' side: test_master_heartbeat).
#include <gtest/gtest.h>

#include <string>

#include "hal/can_exo.h"
#include "hal/canopen/cob_id.h"
#include "hal/clock/manual_clock.h"
#include "hal/epos2/emulated_drives.h"

namespace exo::hal {
namespace {

constexpr double kDt = 0.001;
constexpr double kStall = 0.100;

DriveConfig config() {
    DriveConfig c = driveConfigFor(PlantParams{});
    c.master_heartbeat_timeout_ms = 500;  // longer than kStall
    return c;
}

class StalledLoop : public ::testing::Test {
  protected:
    void SetUp() override {
        exo.configure();
        exo.activate();
        for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << exo.fault().message.data();
    }
    // One control period on time: read, write, then the period passes.
    bool cycle() {
        const bool ok =
            exo.read(reading) == HwStatus::Ok && exo.write(Vec2(2.0, 1.0)) == HwStatus::Ok;
        clock.advance(kDt);
        return ok;
    }
    std::string message() const { return exo.fault().message.data(); }

    ManualClock clock;
    EmulatedDrives drives{PlantParams{},  parseSubject("s2"), kDt,   1,
                          Vec2(0.2, 0.8), config(),           &clock};
    CanExo exo{drives.masterBus(), config(), kDt};
    HardwareReading reading;
};

// master: frames take their bit time on the wire: times measured on the bus clock move by it (the
// cycle takes its wire time besides the test's period)
// verifies: RC-17
TEST_F(StalledLoop, HeartbeatLossIsReportedByTheFirstReadAfterTheStall) {
    const double last_good = reading.time;
    drives.inject(EmulatedFault::HeartbeatLoss, 1);  // the elbow's drive falls silent
    clock.advance(kStall);                           // the loop stalls: no read for 100 ms
    ASSERT_EQ(exo.read(reading), HwStatus::Fault) << "the stall's end did not see the loss";
    EXPECT_NEAR(reading.time - last_good, kDt + kStall, 1e-9);
    EXPECT_EQ(exo.fault().code, FaultCode::HeartbeatLost) << message();
    EXPECT_EQ(exo.fault().joint, 1);
    EXPECT_NEAR(exo.fault().time, reading.time, 1e-12) << "reported later than the stall's end";
    EXPECT_NE(message().find("heartbeat lost (none for 1"), std::string::npos) << message();
}

// The healthy drives' heartbeats and TPDOs of the first cycle after the stall are fresh:
// a stall alone is no fault.
TEST_F(StalledLoop, AStallWithLiveDrivesIsNoFault) {
    clock.advance(kStall);
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(cycle()) << "cycle " << k << ": " << message();
}

// master: frames take their bit time on the wire: times measured on the bus clock move by it
// verifies: RC-18
TEST_F(StalledLoop, MissingTpdosOverTheStallTripInItsFirstCycle) {
    drives.inject(EmulatedFault::SyncSilence, 0);
    clock.advance(kStall);
    ASSERT_EQ(exo.read(reading), HwStatus::Fault);
    EXPECT_EQ(exo.fault().code, FaultCode::MissingFeedback) << message();
    EXPECT_EQ(exo.fault().joint, 0);
    EXPECT_NE(message().find("no TPDOs for 1 cycles (101.0 ms, limit 3.0 ms)"), std::string::npos)
        << message();
}

// Without a stall, lost TPDOs still need missing_tpdo_cycles periods of silence.
// verifies: RC-18
TEST_F(StalledLoop, MissingTpdosOnTimeTripAfterTheLimit) {
    drives.inject(EmulatedFault::SyncSilence, 0);
    int good = 0;
    while (cycle() && good < 50) ++good;
    EXPECT_EQ(exo.fault().code, FaultCode::MissingFeedback) << message();
    // Each silent cycle also waits tpdo_wait_s for the TPDOs: 1.5 ms per cycle on this clock.
    EXPECT_EQ(good, 2);
}

// master: frames take their bit time on the wire: times measured on the bus clock move by it (the
// SDO request's own bits before the timeout)
TEST(CanExoClock, TheSdoTimeoutRunsOnTheBusClock) {
    ManualClock clock(5.0);
    DriveConfig c = config();
    c.sdo_timeout_s = 0.02;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), kDt, 1, Vec2(0.2, 0.8), c, &clock);
    c.joints[1].node_id = 9;  // nobody there
    CanExo exo(drives.masterBus(), c, kDt);
    EXPECT_THROW(exo.configure(), std::runtime_error);
    EXPECT_EQ(exo.state(), HardwareState::Unconfigured);
    // The listening for another master (two master heartbeat periods), then the timeout.
    const double listening = 2 * c.master_heartbeat_ms * 1e-3;
    EXPECT_NEAR(clock.now(), 5.0 + listening + 0.02, 1e-12)
        << "the timeout was not waited for on the bus clock";
}

// The session's prepare() reads once (configure, read, activate); mlockall and the
// thread's start may then take long before the loop's first cycle, whose TPDOs may be
// late. Their silence counts from that cycle's SYNC, not from prepare()'s read.
// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
TEST(CanExoClock, ASlowStartIsNoFault) {
    ManualClock clock;
    EmulatedDrives drives(PlantParams{}, parseSubject("s2"), kDt, 1, Vec2(0.2, 0.8), config(),
                          &clock);
    CanExo exo(drives.masterBus(), config(), kDt);
    HardwareReading reading;
    exo.configure();
    ASSERT_EQ(exo.read(reading), HwStatus::Ok) << exo.fault().message.data();
    exo.activate();
    clock.advance(0.4);
    drives.network().dropFrames(0x181, 0x7FF, 1);  // the first cycle misses drive 1's TPDO1
    for (int k = 0; k < 100; ++k) {
        ASSERT_EQ(exo.read(reading), HwStatus::Ok)
            << "cycle " << k << ": " << exo.fault().message.data();
        ASSERT_EQ(exo.write(Vec2(2.0, 1.0)), HwStatus::Ok);
        clock.advance(kDt);
    }
    EXPECT_EQ(exo.counters().missed_feedback, 1u) << "the first cycle's TPDO was not missed";
}

TEST(CanExoClock, FramesAreStampedOnTheNetworkClock) {
    ManualClock clock(1.5);
    VirtualCanNetwork net(clock);
    VirtualCanEndpoint& a = net.addEndpoint();
    VirtualCanEndpoint& b = net.addEndpoint();
    CanFrame f;
    f.id = 0x181;
    a.send(f);
    clock.advance(0.25);
    CanFrame got;
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    // Sent at 1.5, received at its last bit (1 Mbit/s): stamped with its arrival.
    EXPECT_NEAR(got.timestamp, 1.5 + frameBits(f) * 1e-6, 1e-12);
    EXPECT_EQ(&b.clock(), &clock);
    // Nothing to receive: the wait takes until the deadline, and no longer.
    EXPECT_EQ(b.receive(got, 2.0), CanStatus::WouldBlock);
    EXPECT_EQ(clock.now(), 2.0);
    EXPECT_EQ(b.receive(got, 1.0), CanStatus::WouldBlock);
    EXPECT_EQ(clock.now(), 2.0);
}

}  // namespace
}  // namespace exo::hal
