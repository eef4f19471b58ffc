// The emergency stop is always heard: a latched flag beside the mailbox, read before the drives
// are enabled and first in every cycle, so neither a full queue nor a press while preparing
// can lose it. What counts is what reached the hardware, not what the log says.
#include <gtest/gtest.h>

#include "runtime_test_support.h"

namespace exo {
namespace {

// verifies: RC-56
TEST(SessionEmergencyStop, PressedWhilePreparingTheDrivesAreNeverEnabled) {
    test::SessionRig rig(test::defaultSessionParams(), 2.0);
    rig.commands.post(SessionCommand::EmergencyStop);
    EXPECT_THROW(rig.loop.prepare(), std::runtime_error);
    EXPECT_EQ(rig.loop.state(), SessionState::Aborted);
    EXPECT_EQ(rig.hw.activations, 0);
    EXPECT_EQ(rig.hw.writes, 0);
    EXPECT_NE(rig.hw.state(), HardwareState::Active);
    EXPECT_EQ(rig.loop.result().abort_event.code, EventCode::EmergencyStop);
}

// verifies: RC-56
TEST(SessionEmergencyStop, AFullMailboxCannotHoldItBack) {
    test::SessionRig rig(test::defaultSessionParams(), 2.0);
    rig.loop.prepare();
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(rig.loop.cycle());
    int accepted = 0;
    while (rig.commands.post(SessionCommand::Pause)) ++accepted;  // the queue is full
    EXPECT_EQ(accepted, 64);
    EXPECT_TRUE(rig.commands.post(SessionCommand::EmergencyStop));
    const long writes_before = rig.hw.writes;
    rig.loop.cycle();
    EXPECT_EQ(rig.loop.state(), SessionState::Aborted);
    EXPECT_EQ(rig.hw.writes, writes_before);  // no torque written after the press
    EXPECT_EQ(rig.hw.safe_code, FaultCode::EmergencyStop);
    EXPECT_EQ(rig.hw.last_torque, Vec2::Zero());
}

// verifies: RC-56
TEST(SessionEmergencyStop, TheStopIsLatchedToo) {
    test::SessionRig rig(test::defaultSessionParams(), 3.0);
    rig.loop.prepare();
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(rig.loop.cycle());
    while (rig.commands.post(SessionCommand::Pause)) {
    }
    EXPECT_TRUE(rig.commands.post(SessionCommand::Stop));
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.final_state, SessionState::Completed);
    bool stop_seen = false;
    for (const SessionEvent& e : rig.drainEvents()) {
        stop_seen = stop_seen || e.code == EventCode::StopRequested;
    }
    EXPECT_TRUE(stop_seen);
}

}  // namespace
}  // namespace exo
