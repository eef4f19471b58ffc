// Every injected fault reaches the safe state in time, with the reason; malformed
// frames are counted and ignored.
#include <string>

#include "can_exo_fixture.h"
#include "hal/canopen/cob_id.h"
#include "hal/canopen/emcy.h"

namespace exo::hal {
namespace {

using test::CanExoFixture;
using test::kDt;

constexpr double kInjectIn = 0.2;  // s after the set-up's last cycle
constexpr int kCycles = 600;

struct Expected {
    EmulatedFault fault;
    int joint;
    FaultCode code;
    const char* reason;          // a part of the message
    const char* name = nullptr;  // the case's name when not the fault's
};

class FaultReaction : public CanExoFixture, public ::testing::WithParamInterface<Expected> {};

// Within 3 control periods of the injection, the hardware is in Error with the reason,
// and both drives stopped applying torque.
// verifies: RC-19 RC-18 RC-7
TEST_P(FaultReaction, SafeStateWithinThreePeriods) {
    const Expected& e = GetParam();
    const double inject_at = scheduleIn(e.fault, kInjectIn, e.joint);
    runUntilFault(kCycles);
    ASSERT_EQ(exo.state(), HardwareState::Error) << faultName(e.fault);
    const HardwareFault& f = exo.fault();
    RecordProperty("reaction_ms", std::to_string((f.time - inject_at) * 1e3));
    EXPECT_EQ(f.code, e.code);
    EXPECT_GE(f.time, inject_at - 1e-9) << "tripped before the injection";
    EXPECT_LE(f.time - inject_at, 3 * kDt + 1e-9) << f.message.data();
    EXPECT_NE(std::string(f.message.data()).find(e.reason), std::string::npos) << f.message.data();
    if (e.code != FaultCode::BusOff) {
        EXPECT_EQ(f.joint, e.joint);
    }
    // The safe state's RPDO2 acts on arrival: the drives have it before the next SYNC.
    runBus(0.5 * kDt);
    EXPECT_LE(drives.clock().now() - exo.clockEpoch() - inject_at, 3 * kDt + 1e-9);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_NE(drives.drive(j).state(), cia402::State::OperationEnabled) << "drive " << j;
        EXPECT_EQ(drives.drive(j).objects().values.current, 0) << "drive " << j;
    }
    EXPECT_EQ(exo.write(Vec2(1.0, 1.0)), HwStatus::Fault);
}

INSTANTIATE_TEST_SUITE_P(
    EachFault, FaultReaction,
    ::testing::Values(
        Expected{EmulatedFault::EmcyOverCurrent, 0, FaultCode::DriveEmergency,
                 "EMCY 0x2310 over-current"},
        Expected{EmulatedFault::EmcyFollowingError, 1, FaultCode::DriveEmergency,
                 "EMCY 0x8611 following error"},
        Expected{EmulatedFault::DriveFault, 1, FaultCode::DriveFault, "CiA 402 state 'Fault'"},
        Expected{EmulatedFault::SyncSilence, 0, FaultCode::MissingFeedback,
                 "no TPDOs for 3 cycles"},
        // A quarter turn of the shoulder from 0.2 rad stays inside its software limits: the
        // master's own check sees the jump.
        Expected{EmulatedFault::EncoderJump, 0, FaultCode::EncoderJump, "encoder jump"},
        // The elbow's quarter turn leaves its software limits (0x607D, the drive homed): the
        // drive faults by itself before the master sees the position.
        Expected{EmulatedFault::EncoderJump, 1, FaultCode::DriveEmergency, "EMCY 0xFF09",
                 "encoder_jump_past_the_software_limit"},
        Expected{EmulatedFault::BusOff, 0, FaultCode::BusOff, "bus-off"}),
    [](const ::testing::TestParamInfo<Expected>& p) {
        std::string name(p.param.name != nullptr ? p.param.name : faultName(p.param.fault));
        for (char& c : name) c = c == '-' ? '_' : c;
        return name;
    });

// verifies: RC-17
TEST_F(CanExoFixture, HeartbeatLossWithinTheConsumerTimeout) {
    const double inject_at = scheduleIn(EmulatedFault::HeartbeatLoss, kInjectIn, 1);
    runUntilFault(kCycles);
    ASSERT_EQ(exo.state(), HardwareState::Error);
    const HardwareFault& f = exo.fault();
    RecordProperty("reaction_ms", std::to_string((f.time - inject_at) * 1e3));
    EXPECT_EQ(f.code, FaultCode::HeartbeatLost);
    EXPECT_EQ(f.joint, 1);
    const double timeout = 0.030;
    // The last heartbeat came at most one producer period (10 ms) before the injection.
    EXPECT_LE(f.time - inject_at, timeout + 1e-9);
    EXPECT_GE(f.time - inject_at, timeout - 0.010 - 1e-9) << "tripped on a live heartbeat";
    EXPECT_NE(std::string(f.message.data()).find("heartbeat lost"), std::string::npos);
}

// Held at its posture, the arm stays clear of the stops and switches for the whole run.
TEST_F(CanExoFixture, NoFaultWithoutInjection) {
    EXPECT_EQ(runUntilFault(kCycles), kCycles) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().wrong_length + exo.counters().unknown_frames, 0u);
    EXPECT_NEAR(reading.q[0], kPowerOn[0], 0.01);
    EXPECT_NEAR(reading.q[1], kPowerOn[1], 0.01);
}

// verifies: RC-19
TEST_F(CanExoFixture, ACorruptFrameIsCountedAndIgnored) {
    const std::uint64_t missed = exo.counters().missed_feedback;
    scheduleIn(EmulatedFault::CorruptFrame, kInjectIn, 0);
    EXPECT_EQ(runUntilFault(kCycles), kCycles) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().wrong_length, 1u);
    EXPECT_EQ(exo.counters().unknown_frames, 1u);
    // That cycle's TPDO1 was unusable.
    EXPECT_EQ(exo.counters().missed_feedback - missed, 1u);
    EXPECT_EQ(exo.state(), HardwareState::Active);
}

// verifies: RC-19
TEST_F(CanExoFixture, MalformedFramesFromAnotherNodeAreCountedAndIgnored) {
    VirtualCanEndpoint& stranger = drives.network().addEndpoint();
    auto frame = [](std::uint32_t id, std::uint8_t dlc) {
        CanFrame f;
        f.id = id;
        f.dlc = dlc;
        f.data.fill(0xA5);
        return f;
    };
    ASSERT_TRUE(cycle());
    stranger.send(frame(0x123, 8));                    // unknown COB-ID
    stranger.send(frame(canopen::tpdoId(0, 2), 6));    // TPDO1 of the elbow, too short (compact)
    stranger.send(frame(canopen::emcyId(1), 3));       // EMCY, too short
    stranger.send(frame(canopen::heartbeatId(2), 2));  // heartbeat, too long
    stranger.send(frame(canopen::tpdoId(0, 42), 6));   // a node we do not drive
    CanFrame extended = frame(0x181, 6);
    extended.extended = true;
    stranger.send(extended);
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.counters().wrong_length, 3u);
    EXPECT_EQ(exo.counters().unknown_frames, 3u);
    EXPECT_EQ(exo.counters().emcy, 0u);
    EXPECT_EQ(runUntilFault(50), 50);
}

// verifies: RC-18
TEST_F(CanExoFixture, LostTpdosForFewerCyclesThanTheLimitAreTolerated) {
    ASSERT_TRUE(cycle());
    const std::uint64_t missed = exo.counters().missed_feedback;
    drives.network().dropFrames(canopen::tpdoId(0, 1), 0x7FF, 2);  // two cycles of TPDO1
    EXPECT_EQ(runUntilFault(20), 20) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().missed_feedback - missed, 2u);
    drives.network().dropFrames(canopen::tpdoId(0, 2), 0x7FF, 3);  // three of the elbow's
    runUntilFault(20);
    EXPECT_EQ(exo.fault().code, FaultCode::MissingFeedback);
    EXPECT_EQ(exo.fault().joint, 1);
}

// A TPDO that comes after its cycle's deadline is not the next cycle's: that cycle waits for
// its own, so both joints' samples stay those of one SYNC (a setpoint shows on both joints in the
// same read).
TEST_F(CanExoFixture, ATpdoPastItsDeadlineIsNotTheNextCycles) {
    ASSERT_TRUE(cycle());
    const std::uint64_t missed = exo.counters().missed_feedback;
    // The elbow's next TPDO1 waits for two more frames (this cycle's RPDO1s, sent at the
    // deadline): it arrives before the next SYNC.
    drives.network().delayFrames(canopen::tpdoId(0, 2), 0x7FF, 1, 2);
    ASSERT_TRUE(cycle());
    EXPECT_EQ(exo.counters().missed_feedback - missed, 1u);
    ASSERT_TRUE(cycle(Vec2::Zero()));  // cycle k
    ASSERT_TRUE(cycle());
    ASSERT_TRUE(cycle());  // SYNC k+2
    EXPECT_EQ(reading.current[0], 0.0);
    EXPECT_EQ(reading.current[1], 0.0);
    EXPECT_EQ(exo.counters().missed_feedback - missed, 1u);
}

// verifies: RC-19
TEST_F(CanExoFixture, AnErrorResetEmcyIsNotAFault) {
    ASSERT_TRUE(cycle());
    drives.network().addEndpoint().send(canopen::encodeEmcy(1, 0x0000, 0));
    EXPECT_TRUE(cycle());
    EXPECT_EQ(exo.counters().emcy, 1u);
}

}  // namespace
}  // namespace exo::hal
