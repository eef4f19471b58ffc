// The approach in the session loop: from the measured posture to the exercise's start,
// before the exercise clock, with its own state; refused before the drives are enabled
// when its path would leave the range of motion.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime_test_support.h"

namespace exo {
namespace {

SessionParams withApproach() {
    SessionParams p = test::defaultSessionParams();
    p.approach.enabled = true;
    return p;
}

// verifies: RC-25
TEST(SessionApproach, RunsBeforeTheExerciseClockWithItsOwnState) {
    test::SessionRig rig(withApproach(), 3.0);
    rig.loop.prepare();
    EXPECT_EQ(rig.loop.state(), SessionState::Approaching);
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    ASSERT_EQ(r.final_state, SessionState::Completed) << r.abort_event.message.data();
    // From (0, 45 deg) to the paper's (18, 27 deg) at 0.2 rad/s peak: 1.875 * 0.314 / 0.2 s.
    EXPECT_NEAR(r.approach_time, 1.875 * 0.1 * M_PI / 0.2, 0.01);
    const auto samples = rig.drainTelemetry();
    ASSERT_FALSE(samples.empty());
    EXPECT_DOUBLE_EQ(samples.front().t, -r.approach_time);
    EXPECT_EQ(samples.front().state, SessionState::Approaching);
    // It starts where the arm is, at rest: no step in what the controller is asked.
    EXPECT_EQ(samples.front().q_des, samples.front().q);
    EXPECT_EQ(samples.front().dq_des, Vec2::Zero());
    bool exercise_started = false;
    for (const TelemetrySample& s : samples) {
        if (s.state == SessionState::Running && !exercise_started) {
            exercise_started = true;
            EXPECT_EQ(s.t, 0.0);  // the exercise's clock starts at exactly 0
            const DesiredState start = desiredAt(paperProtocol(), 0.0);
            EXPECT_LT((s.q_des - start.q).cwiseAbs().maxCoeff(), 1e-12);
        }
        if (s.t < 0.0) {
            EXPECT_EQ(s.state, SessionState::Approaching) << s.t;
            EXPECT_LE(s.dq_des.cwiseAbs().maxCoeff(), 0.2 + 1e-9) << s.t;  // approach_speed
        }
    }
    EXPECT_TRUE(exercise_started);
}

// verifies: RC-8
TEST(SessionApproach, EmergencyStopDuringTheApproachIsTheSafeState) {
    InjectionPlan plan;
    plan.items[0] = Injection{-1.0, Injection::Kind::EmergencyStop, -1, 0.0};
    plan.count = 1;
    test::SessionRig rig(withApproach(), 3.0, plan);
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    ASSERT_EQ(r.final_state, SessionState::Aborted);
    EXPECT_EQ(r.abort_event.code, EventCode::EmergencyStop);
    EXPECT_NEAR(r.abort_event.t, -1.0, 0.002);
    EXPECT_EQ(rig.hw.safe_code, FaultCode::EmergencyStop);
}

// verifies: RC-10
TEST(SessionApproach, PauseAndStopDuringTheApproachWork) {
    test::SessionRig rig(withApproach(), 3.0);
    rig.loop.prepare();
    bool paused = false;
    for (int k = 0; k < 20000 && rig.loop.cycle(); ++k) {
        if (k == 500) rig.commands.post(SessionCommand::Pause);
        if (rig.loop.state() == SessionState::Paused) paused = true;
        if (k == 3000) rig.commands.post(SessionCommand::Stop);
    }
    const SessionResult r = rig.loop.result();
    EXPECT_TRUE(paused);
    EXPECT_EQ(r.final_state, SessionState::Completed);
    for (const TelemetrySample& s : rig.drainTelemetry()) {
        EXPECT_NE(s.state, SessionState::Running) << "the exercise never started, t " << s.t;
    }
    const Vec2 rest = startPosition(paperProtocol());
    EXPECT_LT((rig.hw.simulator().position() - rest).cwiseAbs().maxCoeff(), 0.02);
}

// Starts at +0.8 rad/s on the shoulder: the approach from rest swings back below the start
// to arrive at that speed.
class FastStart final : public Trajectory {
  public:
    DesiredState at(double t) const noexcept override {
        DesiredState d;
        d.q = Vec2(0.02 + 0.8 * t, 0.785);
        d.dq = Vec2(0.8, 0.0);
        return d;
    }
    Vec2 start() const noexcept override { return startPosition(paperProtocol()); }
};

// verifies: RC-25
TEST(SessionApproach, APathLeavingTheRangeOfMotionIsRefusedBeforeTheDrivesAreEnabled) {
    SessionParams p = withApproach();
    p.safety.range_of_motion[0].position_min = -0.05;
    test::RecordingExo hw;
    NnItsmController controller(NnItsmParams{});
    TelemetryRing telemetry(p.telemetry_capacity);
    EventRing events(p.event_capacity);
    CommandMailbox commands;
    const FastStart trajectory;
    SessionLoop loop(hw, controller, trajectory, 1.0, p, telemetry, events, commands);
    try {
        loop.prepare();
        FAIL() << "the approach leaves the shoulder's range";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("joint 1 (shoulder)"), std::string::npos) << m;
        EXPECT_NE(m.find("minimum -0.050 rad"), std::string::npos) << m;
    }
    EXPECT_EQ(hw.writes, 0);
    EXPECT_EQ(hw.state(), HardwareState::Error);  // never enabled: the safe state
    EXPECT_EQ(loop.state(), SessionState::Aborted);
}

}  // namespace
}  // namespace exo
