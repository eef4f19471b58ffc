// The approach: a QuinticMove from the measured posture to the exercise's state at t = 0,
// speed-limited, inside the range of motion, with no step in q_d, dq_d or ddq_d anywhere.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/exercise/quintic_move.h"
#include "core/exercise/trajectory.h"
#include "core/runtime/approach.h"
#include "core/runtime/session_trajectory.h"

namespace exo {
namespace {

constexpr double kDt = 0.001;

DesiredState state(Vec2 q, Vec2 dq, Vec2 ddq) {
    DesiredState d;
    d.q = q;
    d.dq = dq;
    d.ddq = ddq;
    return d;
}

TEST(QuinticMove, DerivativesMatchFiniteDifferences) {
    const QuinticMove move(Vec2(0.0, 0.8), state(Vec2(0.4, 0.5), Vec2(0.12, -0.3), Vec2(-0.2, 0.6)),
                           2.5);
    const double h = 1e-5;
    for (double t = 0.05; t < 2.5; t += 0.1) {
        const DesiredState d = move.at(t);
        const Vec2 dq_fd = (move.at(t + h).q - move.at(t - h).q) / (2 * h);
        const Vec2 ddq_fd = (move.at(t + h).dq - move.at(t - h).dq) / (2 * h);
        EXPECT_LT((d.dq - dq_fd).cwiseAbs().maxCoeff(), 1e-8) << "t " << t;
        EXPECT_LT((d.ddq - ddq_fd).cwiseAbs().maxCoeff(), 1e-6) << "t " << t;
    }
}

// verifies: RC-25
TEST(QuinticMove, StartsAtRestAndArrivesWithTheTargetsDerivatives) {
    const DesiredState to = state(Vec2(0.4, 0.5), Vec2(0.12, -0.3), Vec2(-0.2, 0.6));
    const QuinticMove move(Vec2(0.0, 0.8), to, 2.5);
    const DesiredState a = move.at(0.0);
    EXPECT_EQ(a.q, Vec2(0.0, 0.8));
    EXPECT_EQ(a.dq, Vec2::Zero());
    EXPECT_EQ(a.ddq, Vec2::Zero());
    const DesiredState b = move.at(2.5);
    EXPECT_LT((b.q - to.q).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((b.dq - to.dq).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((b.ddq - to.ddq).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(QuinticMove, RestToRestIsTheClassicQuinticDigitForDigit) {
    // The return to rest ran this polynomial before the approach shared its code.
    const Vec2 from(0.3, 1.1), rest(0.0, 0.785);
    const double T = 2.2;
    const QuinticMove move(from, DesiredState{rest}, T);
    for (double t = 0.0; t <= T; t += 0.013) {
        const double u = t / T;
        const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
        const double ds = 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
        const Vec2 delta = rest - from;
        ASSERT_EQ(move.at(t).q, Vec2(from + s * delta));
        ASSERT_EQ(move.at(t).dq, Vec2(ds * delta));
    }
}

// verifies: RC-25
TEST(QuinticMove, PlanKeepsThePeakSpeedAndAWholeNumberOfPeriods) {
    const DesiredState to = state(Vec2(0.314, 0.471), Vec2(0.126, 0.0), Vec2(0.0, 0.079));
    const QuinticMove move = planQuinticMove(Vec2(0.0, 0.785), to, 0.2, 1.0, kDt);
    EXPECT_LE(move.peakSpeed(kDt), 0.2 * (1 + 1e-9));
    EXPECT_GT(move.peakSpeed(kDt), 0.15);  // not needlessly slow
    const double periods = move.duration() / kDt;
    EXPECT_NEAR(periods, std::round(periods), 1e-6);
    // A short move still takes the minimum time.
    const QuinticMove near =
        planQuinticMove(Vec2(0.0, 0.785), DesiredState{Vec2(0.01, 0.785)}, 0.2, 1.0, kDt);
    EXPECT_NEAR(near.duration(), 1.0, 1e-12);
}

// verifies: RC-25
TEST(Approach, APathLeavingTheRangeOfMotionIsRefusedNamingTheJointAndLimit) {
    std::array<JointLimits, kJoints> rom = PlantParams{}.limits;
    rom[0].position_min = 0.0;
    // Arriving fast the other way, the path dips below the shoulder's minimum on its way.
    const DesiredState to = state(Vec2(0.05, 1.0), Vec2(0.8, 0.0), Vec2::Zero());
    ApproachSettings settings;
    try {
        planApproach(Vec2(0.1, 1.0), to, settings, rom, kDt);
        FAIL() << "the path leaves the range of motion";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("joint 1 (shoulder)"), std::string::npos) << m;
        EXPECT_NE(m.find("minimum 0.000 rad"), std::string::npos) << m;
    }
    // Inside the range, the same start is fine.
    rom[0].position_min = -0.5;
    EXPECT_NO_THROW(planApproach(Vec2(0.1, 1.0), to, settings, rom, kDt));
}

// No step in q_d, dq_d or ddq_d where the approach starts, where it hands over to the exercise
// and on into the exercise: each step changes q_d by about dq_d dt, dq_d by about ddq_d dt.
// verifies: RC-25 RC-10
TEST(Approach, SessionTrajectoryHasNoStepAnywhere) {
    const Exercise e = paperProtocol();
    const ExerciseTrajectory source(e);
    SessionTrajectory traj(source, 40.0, 1.5, 0.3);
    const Vec2 rest = startPosition(e);
    const QuinticMove move =
        planApproach(rest, traj.exerciseStart(), ApproachSettings{}, PlantParams{}.limits, kDt);
    traj.beginWithApproach(move);
    const long approach_steps = std::lround(move.duration() / kDt);
    DesiredState previous = traj.next(kDt);
    EXPECT_EQ(previous.q, rest);
    EXPECT_EQ(previous.dq, Vec2::Zero());
    EXPECT_EQ(previous.ddq, Vec2::Zero());
    double worst_q = 0, worst_dq = 0, worst_ddq = 0;
    for (long k = 1; k < approach_steps + 3000; ++k) {
        EXPECT_EQ(traj.approaching(), k < approach_steps) << k;
        const DesiredState d = traj.next(kDt);
        worst_q = std::max(worst_q, (d.q - previous.q - previous.dq * kDt).cwiseAbs().maxCoeff());
        worst_dq =
            std::max(worst_dq, (d.dq - previous.dq - previous.ddq * kDt).cwiseAbs().maxCoeff());
        worst_ddq = std::max(worst_ddq, (d.ddq - previous.ddq).cwiseAbs().maxCoeff());
        if (k == approach_steps) {
            // The exercise's own state at its t = 0.
            const DesiredState start = desiredAt(e, 0.0);
            EXPECT_LT((d.q - start.q).cwiseAbs().maxCoeff(), 1e-12);
            EXPECT_LT((d.dq - start.dq).cwiseAbs().maxCoeff(), 1e-12);
            EXPECT_LT((d.ddq - start.ddq).cwiseAbs().maxCoeff(), 1e-12);
        }
        previous = d;
    }
    EXPECT_LT(worst_q, 1e-6);    // ~ ddq dt^2 / 2
    EXPECT_LT(worst_dq, 1e-6);   // ~ dddq dt^2 / 2
    EXPECT_LT(worst_ddq, 1e-3);  // ~ dddq dt: no jump
}

// verifies: RC-10
TEST(Approach, StopDuringTheApproachSlowsToAHoldAndReturnsToRest) {
    const Exercise e = paperProtocol();
    const ExerciseTrajectory source(e);
    SessionTrajectory traj(source, 40.0, 1.5, 0.3);
    traj.beginWithApproach(planApproach(startPosition(e), traj.exerciseStart(), ApproachSettings{},
                                        PlantParams{}.limits, kDt));
    DesiredState previous = traj.next(kDt);
    double worst_dq_step = 0.0;
    for (int k = 1; k < 12000; ++k) {
        if (k == 1000) traj.stop();
        const DesiredState d = traj.next(kDt);
        worst_dq_step = std::max(worst_dq_step, (d.dq - previous.dq).cwiseAbs().maxCoeff());
        previous = d;
    }
    EXPECT_EQ(traj.phase(), TrajectoryPhase::AtRest);
    EXPECT_LT((previous.q - startPosition(e)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(worst_dq_step, 1e-3);
    EXPECT_TRUE(traj.approaching());  // the exercise never started
}

}  // namespace
}  // namespace exo
