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

constexpr double kInjectAt = 0.2;  // s, session time
constexpr int kCycles = 600;

struct Expected {
    EmulatedFault fault;
    int joint;
    FaultCode code;
    const char* reason;  // a part of the message
};

class FaultReaction : public CanExoFixture, public ::testing::WithParamInterface<Expected> {};

// Within 3 control periods of the injection, the hardware is in Error with the reason,
// and both drives stopped applying torque.
// master: RPDO1 (type 1) acts at the next SYNC: the shutdown of the safe state / stop needs an
// asynchronous RPDO (README: RPDO2, type 255); and the TPDOs now arrive 628 us after the SYNC
// (classic mapping, 1 Mbit/s, 150 us processing), past tpdo_wait_s = 0.5 ms, and can-emulated's
// clock jumps to the next period as the SYNC is sent, after read() took its time
// verifies: RC-19 RC-18 RC-7
TEST_P(FaultReaction, SafeStateWithinThreePeriods) {
    const Expected& e = GetParam();
    drives.schedule(e.fault, kInjectAt, e.joint);
    runUntilFault(kCycles);
    ASSERT_EQ(exo.state(), HardwareState::Error) << faultName(e.fault);
    const HardwareFault& f = exo.fault();
    RecordProperty("reaction_ms", std::to_string((f.time - kInjectAt) * 1e3));
    EXPECT_EQ(f.code, e.code);
    EXPECT_GE(f.time, kInjectAt - 1e-9) << "tripped before the injection";
    EXPECT_LE(f.time - kInjectAt, 3 * kDt + 1e-9) << f.message.data();
    EXPECT_NE(std::string(f.message.data()).find(e.reason), std::string::npos) << f.message.data();
    if (e.code != FaultCode::BusOff) {
        EXPECT_EQ(f.joint, e.joint);
    }
    drives.network().pump();  // the drives take the safe-state RPDOs off the bus
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_NE(drives.drive(j).state(), cia402::State::OperationEnabled) << "drive " << j;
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
        Expected{EmulatedFault::EncoderJump, 1, FaultCode::EncoderJump, "encoder jump"},
        Expected{EmulatedFault::BusOff, 0, FaultCode::BusOff, "bus-off"}),
    [](const ::testing::TestParamInfo<Expected>& p) {
        std::string name(faultName(p.param.fault));
        for (char& c : name) c = c == '-' ? '_' : c;
        return name;
    });

// verifies: RC-17
TEST_F(CanExoFixture, HeartbeatLossWithinTheConsumerTimeout) {
    drives.schedule(EmulatedFault::HeartbeatLoss, kInjectAt, 1);
    runUntilFault(kCycles);
    ASSERT_EQ(exo.state(), HardwareState::Error);
    const HardwareFault& f = exo.fault();
    RecordProperty("reaction_ms", std::to_string((f.time - kInjectAt) * 1e3));
    EXPECT_EQ(f.code, FaultCode::HeartbeatLost);
    EXPECT_EQ(f.joint, 1);
    const double timeout = 0.030;
    // The last heartbeat came at most one producer period (10 ms) before the injection.
    EXPECT_LE(f.time - kInjectAt, timeout + 1e-9);
    EXPECT_GE(f.time - kInjectAt, timeout - 0.010 - 1e-9) << "tripped on a live heartbeat";
    EXPECT_NE(std::string(f.message.data()).find("heartbeat lost"), std::string::npos);
}

TEST_F(CanExoFixture, NoFaultWithoutInjection) {
    EXPECT_EQ(runUntilFault(kCycles), kCycles) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().wrong_length + exo.counters().unknown_frames, 0u);
}

// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
// verifies: RC-19
TEST_F(CanExoFixture, ACorruptFrameIsCountedAndIgnored) {
    drives.schedule(EmulatedFault::CorruptFrame, kInjectAt, 0);
    EXPECT_EQ(runUntilFault(kCycles), kCycles) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().wrong_length, 1u);
    EXPECT_EQ(exo.counters().unknown_frames, 1u);
    EXPECT_EQ(exo.counters().missed_feedback, 1u);  // that cycle's TPDO1 was unusable
    EXPECT_EQ(exo.state(), HardwareState::Active);
}

// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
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
    stranger.send(frame(canopen::tpdoId(1, 2), 8));    // TPDO2 of the elbow, too long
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

// master: the TPDOs now arrive 628 us after the SYNC (classic mapping, 1 Mbit/s, 150 us
// processing), past tpdo_wait_s = 0.5 ms, and can-emulated's clock jumps to the next period as the
// SYNC is sent, after read() took its time
// verifies: RC-18
TEST_F(CanExoFixture, LostTpdosForFewerCyclesThanTheLimitAreTolerated) {
    ASSERT_TRUE(cycle());
    drives.network().dropFrames(canopen::tpdoId(0, 1), 0x7FF, 2);  // two cycles of TPDO1
    EXPECT_EQ(runUntilFault(20), 20) << exo.fault().message.data();
    EXPECT_EQ(exo.counters().missed_feedback, 2u);
    drives.network().dropFrames(canopen::tpdoId(1, 2), 0x7FF, 3);  // three of the elbow's TPDO2
    runUntilFault(20);
    EXPECT_EQ(exo.fault().code, FaultCode::MissingFeedback);
    EXPECT_EQ(exo.fault().joint, 1);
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
