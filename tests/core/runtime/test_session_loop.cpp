// The session runtime, as fast as possible and deterministic, on the simulated plant.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime_test_support.h"

namespace exo {
namespace {

using test::defaultSessionParams;
using test::SessionRig;

bool hasEvent(const std::vector<SessionEvent>& events, EventCode code) {
    for (const auto& e : events) {
        if (e.code == code) return true;
    }
    return false;
}

}  // namespace

// verifies: RC-10
TEST(SessionLoop, RunsTheExerciseReturnsToRestAndCompletes) {
    SessionRig rig(defaultSessionParams(), 12.0);
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.final_state, SessionState::Completed);
    EXPECT_FALSE(r.aborted);
    const auto samples = rig.drainTelemetry();
    ASSERT_EQ(samples.size(), r.cycles);
    // Tracking between 10 and 12 s, as in `simulate`.
    double sq = 0.0;
    int n = 0;
    for (const auto& s : samples) {
        if (s.t >= 10.0 && s.t < 12.0) {
            sq += (s.q_des - s.q).squaredNorm();
            ++n;
        }
    }
    EXPECT_LT(std::sqrt(sq / n), 0.01);
    // Back at the start posture, at rest, brakes on.
    EXPECT_LT((rig.hw.simulator().position() - startPosition(paperProtocol())).norm(), 0.03);
    EXPECT_EQ(rig.hw.state(), HardwareState::Configured);
    const auto events = rig.drainEvents();
    std::string transitions;
    for (const auto& e : events) {
        if (e.code == EventCode::StateChanged) transitions += std::string(e.message.data()) + ";";
    }
    EXPECT_EQ(transitions,
              "idle -> preparing;preparing -> running;running -> stopping;stopping -> completed;");
}

// verifies: RC-10
TEST(SessionLoop, PauseHoldsAndResumesWithoutAJump) {
    SessionRig rig(defaultSessionParams(), 14.0);
    rig.loop.prepare();
    bool paused_seen = false;
    long cycle = 0;
    while (rig.loop.cycle()) {
        ++cycle;
        if (cycle == 6000) rig.commands.post(SessionCommand::Pause);
        if (rig.loop.state() == SessionState::Paused && !paused_seen) {
            paused_seen = true;
            cycle = 100000;  // resume 1 s later
        }
        if (cycle == 101000) rig.commands.post(SessionCommand::Resume);
    }
    EXPECT_TRUE(paused_seen);
    EXPECT_EQ(rig.loop.result().final_state, SessionState::Completed);
    const auto samples = rig.drainTelemetry();
    double worst_q = 0.0, worst_dq = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
        worst_q =
            std::max(worst_q, (samples[i].q_des - samples[i - 1].q_des).cwiseAbs().maxCoeff());
        worst_dq =
            std::max(worst_dq, (samples[i].dq_des - samples[i - 1].dq_des).cwiseAbs().maxCoeff());
    }
    // Peak speeds: 0.157 rad/s in the exercise, 0.3 rad/s in the return to rest.
    EXPECT_LT(worst_q, 0.3e-3 * 1.01);
    EXPECT_LT(worst_dq, 0.3e-3);
    const auto events = rig.drainEvents();
    EXPECT_TRUE(hasEvent(events, EventCode::StateChanged));
}

TEST(SessionLoop, ExerciseClockHoldsInAPauseAndEndsExactlyAtTheDuration) {
    // The live display's exercise clock: k * dt exactly at full speed, held while paused,
    // and exactly the duration on the sample where the exercise ends.
    SessionRig rig(defaultSessionParams(), 5.0);
    rig.loop.prepare();
    long cycle = 0;
    while (rig.loop.cycle()) {
        if (++cycle == 2000) rig.commands.post(SessionCommand::Pause);
        if (cycle == 4000) rig.commands.post(SessionCommand::Resume);
    }
    ASSERT_EQ(rig.loop.result().final_state, SessionState::Completed);
    const auto samples = rig.drainTelemetry();
    ASSERT_GT(samples.size(), 4000u);
    EXPECT_EQ(samples[0].exercise_time, 0.0);
    EXPECT_EQ(samples[1000].exercise_time, 1000 * 0.001);
    double held = -1.0;
    bool ended = false;
    for (std::size_t i = 1; i < samples.size(); ++i) {
        const TelemetrySample& s = samples[i];
        if (s.state == SessionState::Paused) {
            if (held < 0.0) held = s.exercise_time;
            EXPECT_EQ(s.exercise_time, held) << "t = " << s.t;
        }
        EXPECT_GE(s.exercise_time, samples[i - 1].exercise_time) << "t = " << s.t;
        if (!ended && s.state == SessionState::Stopping) {
            ended = true;
            EXPECT_GE(s.exercise_time, 5.0);
            EXPECT_LT(samples[i - 1].exercise_time, 5.0);
        }
    }
    // Paused at 2 s; the smoothstep slow-down to the hold adds half its ramp time.
    const double ramp = defaultSessionParams().pause_ramp_time;
    EXPECT_NEAR(held, 2.0 + 0.5 * ramp, 0.01);
    EXPECT_TRUE(ended);
    // The paused time is not exercise: the exercise ended about 2 s after t = 5.
    EXPECT_GT(samples.back().t, 7.0);
}

// verifies: RC-10
TEST(SessionLoop, StopCommandReturnsToRest) {
    SessionRig rig(defaultSessionParams(), 40.0);
    rig.loop.prepare();
    long cycle = 0;
    while (rig.loop.cycle()) {
        if (++cycle == 8000 || cycle == 8500) rig.commands.post(SessionCommand::Stop);
    }
    EXPECT_EQ(rig.loop.result().final_state, SessionState::Completed);
    // The therapist's stop is an event of its own (a second click adds none).
    const auto events = rig.drainEvents();
    EXPECT_EQ(
        std::count_if(events.begin(), events.end(),
                      [](const SessionEvent& e) { return e.code == EventCode::StopRequested; }),
        1);
    EXPECT_LT(rig.loop.result().cycles, 20000u);
    EXPECT_LT((rig.hw.simulator().position() - startPosition(paperProtocol())).norm(), 0.03);
}

// verifies: RC-8 RC-7
TEST(SessionLoop, EmergencyStopFromEveryStateGoesStraightToTheSafeState) {
    for (SessionState when : {SessionState::Running, SessionState::Pausing, SessionState::Paused,
                              SessionState::Stopping}) {
        SessionRig rig(defaultSessionParams(), 8.0);
        rig.loop.prepare();
        long cycle = 0;
        bool posted = false;
        while (rig.loop.cycle()) {
            ++cycle;
            if (cycle == 3000 && when != SessionState::Running) {
                rig.commands.post(when == SessionState::Stopping ? SessionCommand::Stop
                                                                 : SessionCommand::Pause);
            }
            if (!posted && rig.loop.state() == when && cycle > 3000) {
                rig.commands.post(SessionCommand::EmergencyStop);
                posted = true;
            }
        }
        ASSERT_TRUE(posted) << toString(when);
        EXPECT_EQ(rig.loop.result().final_state, SessionState::Aborted) << toString(when);
        EXPECT_EQ(rig.hw.state(), HardwareState::Error);
        EXPECT_EQ(rig.hw.safe_code, FaultCode::EmergencyStop);
        // The cycle that took the command wrote no torque: the latched flag is read first
        // in the cycle, before the hardware's read (prepare() reads once, writing nothing).
        EXPECT_EQ(rig.hw.writes, rig.hw.safe_state_at_read - 1);
        const auto events = rig.drainEvents();
        EXPECT_TRUE(hasEvent(events, EventCode::EmergencyStop));
        EXPECT_TRUE(hasEvent(events, EventCode::SafeStateReached));
    }
}

// verifies: RC-8
TEST(SessionLoop, EmergencyStopBeforeTheFirstCycle) {
    SessionRig rig;
    rig.loop.prepare();
    rig.commands.post(SessionCommand::EmergencyStop);
    rig.loop.run();
    EXPECT_EQ(rig.loop.result().final_state, SessionState::Aborted);
    EXPECT_EQ(rig.hw.writes, 0);
}

// verifies: RC-5
TEST(SessionLoop, NonFiniteControllerOutputAborts) {
    InjectionPlan plan;
    plan.items[0] = {2.5, Injection::Kind::NonFiniteTorque, -1};
    plan.count = 1;
    SessionRig rig(defaultSessionParams(), 8.0, plan);
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.final_state, SessionState::Aborted);
    EXPECT_EQ(r.abort_event.code, EventCode::NonFinite);
    EXPECT_EQ(r.abort_event.values[0], static_cast<double>(NonFiniteSignal::Torque));
    EXPECT_NEAR(r.abort_event.t, 2.5, 1e-9);
    EXPECT_EQ(rig.hw.writes, rig.hw.safe_state_at_read - 2);  // NaN never written
    EXPECT_TRUE(rig.hw.simulator().position().allFinite());
}

// verifies: RC-3
TEST(SessionLoop, TrackingErrorTripsInTheSameCycle) {
    SessionParams p = defaultSessionParams();
    p.safety.tracking_error_limit = 0.35;  // the paper's transient reaches about 0.41 rad
    SessionRig rig(p, 8.0);
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.abort_event.code, EventCode::TrackingError);
    EXPECT_GT(std::fabs(r.abort_event.values[0]), 0.35);
    EXPECT_EQ(rig.hw.writes, rig.hw.safe_state_at_read - 2);
    EXPECT_EQ(rig.hw.safe_code, FaultCode::SafetyTrip);
}

// verifies: RC-1
TEST(SessionLoop, PositionLimitTrips) {
    SessionParams p = defaultSessionParams();
    PlantParams plant;
    plant.disturbance.offset = Vec2(-60.0, 0.0);  // pushes the shoulder back hard
    plant.disturbance.start_time = 3.0;
    p.safety.tracking_error_limit = 5.0;
    p.safety.velocity_limit = Vec2(50.0, 50.0);
    SessionRig rig(p, 8.0, {}, plant);
    rig.loop.prepare();
    rig.loop.run();
    EXPECT_EQ(rig.loop.result().abort_event.code, EventCode::PositionLimit);
    EXPECT_EQ(rig.loop.result().abort_event.joint, 0);
}

// verifies: RC-7
TEST(SessionLoop, HardwareFaultAbortsWithItsReason) {
    SessionRig rig(defaultSessionParams(), 8.0);
    rig.hw.fail_from_read = 1500;
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.abort_event.code, EventCode::HardwareFault);
    EXPECT_NE(std::string(r.abort_event.message.data()).find("drive 2 reports a fault"),
              std::string::npos);
    EXPECT_EQ(rig.hw.writes, 1500 - 1 - 1);  // prepare's read + the failing cycle wrote nothing
}

// verifies: RC-4
TEST(SessionLoop, SaturationThatPersistsTrips) {
    SessionParams p = defaultSessionParams();
    p.safety.saturation_cycles_limit = 50;
    PlantParams plant;
    plant.actuators[0].current_limit = 1.0;  // 3.5 N m: too weak for subject 2
    SessionRig rig(p, 8.0, {}, plant);
    rig.loop.prepare();
    rig.loop.run();
    EXPECT_EQ(rig.loop.result().abort_event.code, EventCode::TorqueSaturation);
    EXPECT_GT(rig.loop.result().saturated_cycles, 50);
}

// The watchdog measures time on the monotonic clock, not cycles: paced at 1 kHz, the
// heartbeats stop after 0.5 s and the loop trips once 0.2 s have passed without one.
// verifies: RC-14
TEST(SessionLoop, CommandWatchdogTripsWithoutHeartbeats) {
    SessionParams p = defaultSessionParams();
    p.realtime = true;
    p.safety.watchdog_enabled = true;
    p.safety.watchdog_timeout = 0.2;
    test::tolerateStalls(p);  // a loaded test machine may stall
    SessionRig rig(p, 8.0);
    rig.loop.prepare();
    for (int k = 0; k < 3000 && rig.loop.cycle(); ++k) {
        if (k < 500) rig.commands.heartbeat();
    }
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.abort_event.code, EventCode::CommandWatchdog);
    // Not before 0.2 s after the last heartbeat (session time follows the wall clock when
    // paced); a late wake-up may only make it later.
    EXPECT_GE(r.abort_event.t, 0.499 + 0.2 - 0.002);
    EXPECT_LT(r.abort_event.t, 3.0);
}

TEST(SessionLoop, FullTelemetryRingIsCountedAndTheLoopGoesOn) {
    SessionParams p = defaultSessionParams();
    p.telemetry_capacity = 64;
    SessionRig rig(p, 3.0);
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    EXPECT_EQ(r.final_state, SessionState::Completed);
    EXPECT_EQ(r.telemetry_dropped, r.cycles - 64);
}

// verifies: RC-26
TEST(SessionLoop, StartPostureIsChecked) {
    SessionRig rig;
    Exercise moved = paperProtocol();
    moved.start_position = Vec2(0.5, 0.785);  // the arm is at 0.0
    SessionLoop loop(rig.hw, rig.controller, moved, 5.0, defaultSessionParams(), rig.telemetry,
                     rig.events, rig.commands);
    try {
        loop.prepare();
        FAIL() << "prepared with the arm away from the start posture";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("start posture: joint 1 (shoulder)"),
                  std::string::npos);
    }
    EXPECT_EQ(loop.state(), SessionState::Aborted);
    EXPECT_EQ(rig.hw.state(), HardwareState::Error);
}

// With a ramp-in the trajectory starts at the centre A at rest, and that is the posture the
// loop checks: the same exercise without its ramp-in starts elsewhere and is refused.
// verifies: RC-26 RC-27
TEST(SessionLoop, StartPostureIsTheRampedTrajectorysStart) {
    Exercise ramped;
    ramped.name = "ramped";
    ramped.duration = 3.0;
    ramped.ramp_in = 2.0;
    ramped.joints[0] = {0.0, 0.3, 0.4, 1.0};  // A is where the rig's arm hangs: (0, pi/4)
    ramped.joints[1] = {startPosition(paperProtocol())[1], 0.3, 0.5, 0.5};
    {
        SessionRig rig;
        SessionLoop loop(rig.hw, rig.controller, ramped, 3.0, defaultSessionParams(), rig.telemetry,
                         rig.events, rig.commands);
        loop.prepare();
        loop.run();
        EXPECT_EQ(loop.result().final_state, SessionState::Completed);
        const std::vector<TelemetrySample> samples = rig.drainTelemetry();
        ASSERT_FALSE(samples.empty());
        EXPECT_EQ(samples.front().q_des, Vec2(ramped.joints[0].A, ramped.joints[1].A));
        EXPECT_EQ(samples.front().dq_des, Vec2::Zero());
    }
    Exercise plain = ramped;
    plain.ramp_in = 0.0;  // starts at A + B sin(phi): 0.25 rad away on the shoulder
    SessionRig rig;
    SessionLoop loop(rig.hw, rig.controller, plain, 3.0, defaultSessionParams(), rig.telemetry,
                     rig.events, rig.commands);
    EXPECT_THROW(loop.prepare(), std::runtime_error);
}

}  // namespace exo
