#include <cmath>

#include <gtest/gtest.h>

#include "core/exercise/trajectory.h"
#include "core/runtime/session_trajectory.h"

namespace exo {
namespace {

constexpr double kDt = 0.001;

}  // namespace

TEST(SessionTrajectory, FollowsTheExerciseWhileRunning) {
    const Exercise e = paperProtocol();
    const ExerciseTrajectory source(e);
    SessionTrajectory traj(source, 40.0, 1.5, 0.3);
    for (int k = 0; k < 3000; ++k) {
        const DesiredState d = traj.next(kDt);
        const DesiredState ref = desiredAt(e, k * kDt);
        // Exactly the exercise at k * dt (not a running sum of dt): a recorded run
        // replays on the same times, digit for digit.
        ASSERT_EQ(d.q, ref.q) << "step " << k;
        ASSERT_EQ(d.dq, ref.dq) << "step " << k;
    }
}

// verifies: RC-10
TEST(SessionTrajectory, PauseAndResumeAreContinuous) {
    const Exercise e = paperProtocol();
    const ExerciseTrajectory source(e);
    SessionTrajectory traj(source, 40.0, 1.5, 0.3);
    DesiredState previous = traj.next(kDt);
    double worst_q = 0.0, worst_dq = 0.0;
    Vec2 held = Vec2::Zero();
    for (int k = 1; k < 12000; ++k) {
        if (k == 2000) traj.pause();
        if (k == 6000) {
            EXPECT_EQ(traj.phase(), TrajectoryPhase::Paused);
            held = previous.q;
        }
        if (k > 6000 && k < 7000) {
            ASSERT_LT((previous.q - held).norm(), 1e-15);
        }
        if (k == 7000) traj.resume();
        const DesiredState d = traj.next(kDt);
        worst_q = std::max(worst_q, (d.q - previous.q).cwiseAbs().maxCoeff());
        worst_dq = std::max(worst_dq, (d.dq - previous.dq).cwiseAbs().maxCoeff());
        previous = d;
    }
    EXPECT_EQ(traj.phase(), TrajectoryPhase::Running);
    // Peak |dq_d| is B omega = 0.157 rad/s, peak |ddq_d| about 0.08 rad/s^2 plus the
    // ramp term: per 1 ms step the changes stay of that order, never a jump.
    EXPECT_LT(worst_q, 0.16 * kDt * 1.01);
    EXPECT_LT(worst_dq, 0.3 * kDt);
}

// verifies: RC-10
TEST(SessionTrajectory, StopSlowsThenReturnsToRest) {
    const Exercise e = paperProtocol();
    const ExerciseTrajectory source(e);
    const Vec2 rest = startPosition(e);
    SessionTrajectory traj(source, 40.0, 1.5, 0.3);
    DesiredState previous = traj.next(kDt);
    double worst_dq = 0.0;
    for (int k = 1; k < 20000; ++k) {
        if (k == 3000) traj.stop();
        const DesiredState d = traj.next(kDt);
        worst_dq = std::max(worst_dq, (d.dq - previous.dq).cwiseAbs().maxCoeff());
        previous = d;
    }
    EXPECT_EQ(traj.phase(), TrajectoryPhase::AtRest);
    EXPECT_LT((previous.q - rest).norm(), 1e-12);
    EXPECT_LT(previous.dq.norm(), 1e-12);
    EXPECT_LT(worst_dq, 0.3 * kDt);
}

// verifies: RC-10
TEST(SessionTrajectory, EndOfTheExerciseStopsByItself) {
    const Exercise e = paperProtocol();
    const ExerciseTrajectory source(e);
    SessionTrajectory traj(source, 2.0, 0.5, 0.3);
    for (int k = 0; k < 2002; ++k) traj.next(kDt);
    EXPECT_EQ(traj.phase(), TrajectoryPhase::Decelerating);
}

}  // namespace exo
