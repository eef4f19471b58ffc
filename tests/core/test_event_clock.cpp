// The one clock of a session's events (core/metrics/event_clock.h): each event takes the
// exercise's clock tau of its own cycle's sample (it waits for it, in order), and where tau
// stands still (the approach, a pause, the return to rest) the phase and its elapsed time.
#include <gtest/gtest.h>

#include "core/metrics/event_clock.h"

namespace exo {
namespace {

SessionEvent changed(double t, SessionState from, SessionState to) {
    SessionEvent e;
    e.t = t;
    e.code = EventCode::StateChanged;
    e.values = {static_cast<double>(from), static_cast<double>(to)};
    return e;
}

SessionEvent event(double t, EventCode code) {
    SessionEvent e;
    e.t = t;
    e.code = code;
    return e;
}

TelemetrySample sample(double t, double tau) {
    TelemetrySample s;
    s.t = t;
    s.exercise_time = tau;
    return s;
}

TEST(EventClock, AnEventWaitsForItsCyclesSampleAndTakesItsExerciseClock) {
    EventClock clock;
    // The start's, before the first cycle (stamped t = 0 while the approach starts at -3 s):
    // told by the first sample, at once.
    clock.onEvent(changed(0.0, SessionState::Idle, SessionState::Preparing));
    clock.onEvent(changed(-3.0, SessionState::Preparing, SessionState::Approaching));
    clock.onSample(sample(-3.0, -3.0));
    const auto start = clock.take();
    ASSERT_EQ(start.size(), 2u);
    EXPECT_EQ(start[1].time.tau, -3.0);
    EXPECT_EQ(start[1].time.phase, ClockPhase::Approach);
    clock.onSample(sample(1.0, 1.0));
    clock.onEvent(event(1.5, EventCode::ControlStall));
    EXPECT_TRUE(clock.waiting());
    EXPECT_TRUE(clock.take().empty());
    clock.onSample(sample(1.499, 1.2));  // before it: still waiting
    EXPECT_TRUE(clock.take().empty());
    clock.onSample(sample(1.5, 1.3));
    const auto timed = clock.take();
    ASSERT_EQ(timed.size(), 1u);
    EXPECT_EQ(timed[0].time.tau, 1.3);
    EXPECT_EQ(timed[0].time.phase, ClockPhase::Exercise);
    // An event that comes after its sample (the loop's last state change) finds it.
    clock.onSample(sample(1.501, 1.301));
    clock.onEvent(event(1.5, EventCode::SafeStateReached));
    const auto late = clock.take();
    ASSERT_EQ(late.size(), 1u);
    EXPECT_EQ(late[0].time.tau, 1.3);
    // Nothing comes: the end flushes by the last sample.
    clock.onEvent(event(9.0, EventCode::EmergencyStop));
    clock.flush();
    const auto flushed = clock.take();
    ASSERT_EQ(flushed.size(), 1u);
    EXPECT_EQ(flushed[0].time.tau, 1.301);
}

// The approach, the exercise, a pause and its resume, a stop and the end at rest: each event
// by tau, or by the phase it falls in and the time since that phase began.
TEST(EventClock, WhereTauStandsStillThePhaseAndItsElapsedTimeTellTheEvent) {
    using S = SessionState;
    struct Step {
        SessionEvent e;
        double tau;
    };
    const Step steps[] = {
        {changed(-3.0, S::Idle, S::Preparing), -3.0},
        {changed(-3.0, S::Preparing, S::Approaching), -3.0},
        {event(-1.0, EventCode::ControlStall), -1.0},  // on the approach
        {changed(0.0, S::Approaching, S::Running), 0.0},
        {changed(4.0, S::Running, S::Pausing), 4.0},  // the therapist's Pause
        {changed(5.5, S::Pausing, S::Paused), 4.75},
        {changed(9.5, S::Paused, S::Running), 4.75},  // the Resume, 5.5 s after the Pause
        {event(20.0, EventCode::StopRequested), 13.0},
        {changed(20.0, S::Running, S::Stopping), 13.0},
        {changed(24.5, S::Stopping, S::Completed), 13.7},  // 4.5 s into the return
    };
    EventClock clock;
    for (const Step& s : steps) {
        clock.onEvent(s.e);
        clock.onSample(sample(s.e.t, s.tau));
    }
    const auto timed = clock.take();
    ASSERT_EQ(timed.size(), std::size(steps));
    const auto at = [&](std::size_t i) { return timed[i].time; };
    EXPECT_EQ(at(1).phase, ClockPhase::Approach);
    EXPECT_EQ(at(1).phase_elapsed, 0.0);
    EXPECT_EQ(at(2).phase, ClockPhase::Approach);
    EXPECT_DOUBLE_EQ(at(2).phase_elapsed, 2.0);
    EXPECT_EQ(at(3).phase, ClockPhase::Exercise);  // the exercise starts at tau = 0
    EXPECT_EQ(at(3).tau, 0.0);
    EXPECT_EQ(at(4).phase, ClockPhase::Exercise);  // the Pause, at its tau
    EXPECT_EQ(at(4).tau, 4.0);
    EXPECT_EQ(at(6).phase, ClockPhase::Hold);  // the Resume, by the pause's own time
    EXPECT_DOUBLE_EQ(at(6).phase_elapsed, 5.5);
    EXPECT_EQ(at(7).phase, ClockPhase::Exercise);  // the Stop, at its tau
    EXPECT_EQ(at(7).tau, 13.0);
    EXPECT_EQ(at(9).phase, ClockPhase::Return);
    EXPECT_DOUBLE_EQ(at(9).phase_elapsed, 4.5);
    EXPECT_EQ(at(9).tau, 13.7);
    EXPECT_STREQ(toString(ClockPhase::Hold), "hold");
}

}  // namespace
}  // namespace exo
