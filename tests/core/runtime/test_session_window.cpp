// The application window's watch (issue 27): the GUI arms it and beats it; its silence past
// safety.window_silence ends the session early with the smooth stop. Paced sessions (the watch
// measures wall time); the beats are driven cycle by cycle here, nothing waits on a timer.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime_test_support.h"

namespace exo {
namespace {

using test::defaultSessionParams;
using test::SessionRig;

SessionParams pacedParams() {
    SessionParams p = defaultSessionParams();
    p.realtime = true;
    p.safety.window_silence = 0.5;
    test::tolerateStalls(p);  // a loaded test machine may stall
    return p;
}

// Runs the loop to its end, beating the window every 100 cycles while `beating(k)`.
template <typename Beating>
SessionResult runBeating(SessionRig& rig, Beating beating) {
    rig.loop.prepare();
    for (long k = 0; rig.loop.cycle(); ++k) {
        if (beating(k) && k % 100 == 0) rig.commands.windowBeat();
    }
    return rig.loop.result();
}

}  // namespace

// The window falls silent 1.5 s into a 4 s exercise: the smooth stop, ended early (not
// aborted), with the silence and the limit in the event and the reason's words.
// verifies: RC-57
TEST(SessionWindowWatch, SilenceEndsTheExerciseEarlyWithTheSmoothStop) {
    SessionRig rig(pacedParams(), 4.0);
    rig.commands.armWindowWatch();
    const SessionResult r = runBeating(rig, [](long k) { return k < 1500; });
    EXPECT_EQ(r.final_state, SessionState::EndedEarly);
    EXPECT_TRUE(r.ended_early);
    EXPECT_FALSE(r.aborted);
    EXPECT_EQ(r.fault_event.code, EventCode::WindowSilent);
    EXPECT_GE(r.fault_event.values[0], 0.5);  // the silence
    EXPECT_DOUBLE_EQ(r.fault_event.values[1], 0.5);
    // Not before 0.5 s after the last beat (at cycle 1400); a late wake-up only delays it.
    EXPECT_GE(r.fault_event.t, 1.4 + 0.5 - 0.002);
    EXPECT_LT(r.fault_event.t, 4.0);
    EXPECT_NE(std::string(r.fault_event.message.data())
                  .find("the application window stopped responding for"),
              std::string::npos)
        << r.fault_event.message.data();
    // Returned to rest, brakes on.
    EXPECT_EQ(rig.hw.state(), HardwareState::Configured);
}

// A window that beats keeps its session: it completes.
// verifies: RC-57
TEST(SessionWindowWatch, BeatingWindowCompletes) {
    SessionRig rig(pacedParams(), 2.0);
    rig.commands.armWindowWatch();
    const SessionResult r = runBeating(rig, [](long) { return true; });
    EXPECT_EQ(r.final_state, SessionState::Completed);
    EXPECT_FALSE(r.ended_early);
}

// The CLI arms nothing: no beat at all, and the session completes.
// verifies: RC-57
TEST(SessionWindowWatch, UnarmedWatchIgnoresSilence) {
    SessionRig rig(pacedParams(), 2.0);
    const SessionResult r = runBeating(rig, [](long) { return false; });
    EXPECT_EQ(r.final_state, SessionState::Completed);
    EXPECT_FALSE(r.ended_early);
}

TEST(SessionWindowWatch, ShortSilenceIsRefusedWithTheFormExpected) {
    SessionParams p = pacedParams();
    p.safety.window_silence = 0.1;
    try {
        p.validate();
        FAIL() << "0.1 s accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("safety.window_silence must be at least 0.3 s"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace exo
