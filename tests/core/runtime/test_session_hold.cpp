// The arm held from the first cycle: a cold NN-ITSM gives no torque at enable, so without a
// hold the forearm falls until it has learned; the hold (the device's and the subject's static
// model at the measured posture, with a PD) carries it through the enable sequence and is
// handed over to the controller during the approach, no faster than it proves it tracks.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/model/plant_choice.h"
#include "runtime_test_support.h"

namespace exo {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SessionParams approachParams() {
    SessionParams p = test::defaultSessionParams();
    p.approach.enabled = true;
    return p;
}

std::unique_ptr<ArmHold> holdFor(const char* subject, const SessionParams& p) {
    PlantChoice plant;
    plant.subject = parseSubject(subject);
    return armHoldFor(plant, p.hold);
}

double peakTrackingError(const std::vector<TelemetrySample>& samples, int joint) {
    double peak = 0.0;
    for (const TelemetrySample& s : samples) {
        peak = std::max(peak, std::fabs(s.q_des[joint] - s.q[joint]));
    }
    return peak;
}

// verifies: RC-55
TEST(SessionHold, WithoutTheHoldAColdNnItsmLetsTheForearmFall) {
    // The paper's controller alone, as seed 000 has it: zero torque until it learns.
    test::SessionRig rig(approachParams(), 3.0);
    rig.loop.prepare();
    rig.loop.run();
    ASSERT_EQ(rig.loop.result().final_state, SessionState::Completed);
    EXPECT_GT(peakTrackingError(rig.drainTelemetry(), 1), 10.0 * kDeg);
}

// verifies: RC-55
TEST(SessionHold, AColdNnItsmSessionIsHeldFromTheFirstCycleToTheEnd) {
    const SessionParams p = approachParams();
    test::SessionRig rig(p, 12.0);
    rig.loop.setHold(holdFor("s2", p));
    rig.loop.prepare();
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    ASSERT_EQ(r.final_state, SessionState::Completed) << r.abort_event.message.data();
    EXPECT_TRUE(r.hold_used);
    const auto samples = rig.drainTelemetry();
    ASSERT_FALSE(samples.empty());
    // The first cycle's torque is the hold's: the static model at the measured posture.
    EXPECT_EQ(samples.front().hold_share, 1.0);
    EXPECT_EQ(samples.front().u_cmd, samples.front().u_hold);
    EXPECT_GT(samples.front().u_cmd.cwiseAbs().maxCoeff(), 1.0);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LE(peakTrackingError(samples, j), 2.0 * kDeg) << kJointNames[j];
    }
}

// verifies: RC-55
TEST(SessionHold, TheShareFallsOnlyWhileTheControllerTracksAndNeverJumps) {
    const SessionParams p = approachParams();
    test::SessionRig rig(p, 12.0);
    rig.loop.setHold(holdFor("s2", p));
    rig.loop.prepare();
    rig.loop.run();
    const auto samples = rig.drainTelemetry();
    double previous = 1.0;
    for (const TelemetrySample& s : samples) {
        // At most one period's worth of 1 / release_time either way: bumpless.
        EXPECT_LE(std::fabs(s.hold_share - previous), p.period / p.hold.release_time + 1e-12)
            << s.t;
        previous = s.hold_share;
    }
}

// verifies: RC-55 RC-51
TEST(SessionHold, TheEnableWindowHoldsOnEngagedBrakesAndTheExerciseStillStartsAtZero) {
    const SessionParams p = approachParams();
    test::SessionRig rig(p, 3.0);
    rig.hw.setBrakeDelays(0.030, 0.015);
    rig.loop.setHold(holdFor("s2", p));
    rig.loop.prepare();
    EXPECT_EQ(rig.loop.state(), SessionState::Preparing);
    rig.loop.run();
    const SessionResult r = rig.loop.result();
    ASSERT_EQ(r.final_state, SessionState::Completed) << r.abort_event.message.data();
    EXPECT_NEAR(r.enable_time, 0.030, 0.0015);
    const auto samples = rig.drainTelemetry();
    ASSERT_FALSE(samples.empty());
    EXPECT_EQ(samples.front().state, SessionState::Preparing);
    double t_prev = -1e9;
    bool started = false;
    for (const TelemetrySample& s : samples) {
        EXPECT_GT(s.t, t_prev);  // one clock through the window, the approach and the exercise
        t_prev = s.t;
        if (s.state == SessionState::Preparing) {
            EXPECT_EQ(s.hold_share, 1.0) << s.t;
        }
        if (s.state == SessionState::Running && !started) {
            started = true;
            EXPECT_EQ(s.t, 0.0);
        }
    }
    EXPECT_TRUE(started);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LE(peakTrackingError(samples, j), 2.0 * kDeg) << kJointNames[j];
    }
}

// verifies: RC-51
TEST(SessionHold, ANormalEndEngagesTheBrakesBeforeTheCurrentGoesOff) {
    const SessionParams p = approachParams();
    test::SessionRig rig(p, 2.0);
    rig.hw.setBrakeDelays(0.030, 0.015);
    rig.loop.setHold(holdFor("s2", p));
    rig.loop.prepare();
    rig.loop.run();
    ASSERT_EQ(rig.loop.result().final_state, SessionState::Completed);
    const auto samples = rig.drainTelemetry();
    // The last 15 ms still carry torque (the brakes are engaging), and the arm stays at rest.
    ASSERT_GT(samples.size(), 20u);
    const TelemetrySample& last = samples.back();
    EXPECT_GT(last.u_cmd.cwiseAbs().maxCoeff(), 0.5);
    const Vec2 rest = samples[samples.size() - 16].q;
    EXPECT_LT((rig.hw.simulator().position() - rest).cwiseAbs().maxCoeff(), 0.2 * kDeg);
}

// verifies: RC-55
TEST(SessionHold, WithoutAnApproachTheEnableAndTheFirstCyclesAreSeed000s) {
    // --approach off on the simulator: no window, no hand-over: the controller from t = 0.
    SessionParams p = test::defaultSessionParams();
    test::SessionRig rig(p, 1.0);
    rig.loop.setHold(holdFor("s2", p));
    rig.loop.prepare();
    EXPECT_EQ(rig.loop.state(), SessionState::Running);
    rig.loop.run();
    const auto samples = rig.drainTelemetry();
    ASSERT_FALSE(samples.empty());
    EXPECT_EQ(samples.front().t, 0.0);
    for (const TelemetrySample& s : samples) EXPECT_EQ(s.hold_share, 0.0) << s.t;
}

}  // namespace
}  // namespace exo
