// The linear-in-parameters models against the dynamics they stand for, on random states:
//   M(q) z + C(q, x) y + P(q) + D(y) = known + Y(q, x, y, z) theta.
#include <random>

#include <gtest/gtest.h>

#include "core/exercise/line_trajectory.h"
#include "core/model/arm_dynamics.h"
#include "core/model/exo_regressor.h"
#include "core/model/payload_arm_regressor.h"
#include "core/model/plant_choice.h"

namespace exo {
namespace {

struct RandomStates {
    std::mt19937_64 rng{7};
    std::uniform_real_distribution<double> angle{-3.0, 3.0};
    std::uniform_real_distribution<double> rate{-2.0, 2.0};
    Vec2 q() { return Vec2(angle(rng), angle(rng)); }
    Vec2 v() { return Vec2(rate(rng), rate(rng)); }
};

void expectNear(const Vec2& a, const Vec2& b, double tol) {
    EXPECT_NEAR(a[0], b[0], tol);
    EXPECT_NEAR(a[1], b[1], tol);
}

class ExoRegressorTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ExoRegressorTest, ReproducesArmDynamicsOnRandomStates) {
    PlantParams plant;
    plant.passive[0].rest_angle = 0.2;  // exercise the spring-offset parameters too
    plant.passive[1].rest_angle = -0.1;
    PlantChoice choice;
    choice.params = plant;
    choice.subject = parseSubject(GetParam());
    const ArmDynamics arm(plant, choice.subject.body);
    const auto model = makeLinearModel(choice);
    const ParamVector theta = trueParameters(choice);
    ASSERT_EQ(theta.size(), ExoRegressor::kParameters);
    RandomStates r;
    Regressor Y;
    for (int i = 0; i < 200; ++i) {
        const Vec2 q = r.q(), x = r.v(), y = r.v(), z = r.v();
        const Vec2 expected = arm.inertia(q) * z + arm.coriolis(q, x) * y + arm.potentialTorque(q) +
                              arm.dissipation(y);
        expectNear(model->torque(q, x, y, z, theta, Y), expected, 1e-12);
        EXPECT_TRUE(model->inertia(q, theta).isApprox(arm.inertia(q), 1e-14));
        EXPECT_TRUE(model->coriolis(q, x, theta).isApprox(arm.coriolis(q, x), 1e-14));
    }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutSubject, ExoRegressorTest,
                         ::testing::Values("exo", "s1", "s2"));

TEST(ExoRegressor, DeviceParametersLeaveTheSubjectOut) {
    PlantChoice choice;
    choice.subject = parseSubject("s2");
    const ParamVector device = deviceParameters(choice);
    const ParamVector full = trueParameters(choice);
    EXPECT_LT(device[4], full[4]);  // the subject's arm adds to the gravity moment
    EXPECT_EQ(device[10], 0.0);     // no passive spring without a subject
    EXPECT_GT(full[10], 0.0);
}

TEST(PayloadArmRegressor, ReproducesTheAppendixModelOnRandomStates) {
    for (double payload : {0.0, 0.7, 2.0}) {
        const PayloadArmDynamics arm(payload);
        const PayloadArmRegressor model;
        const ParamVector theta = ParamVector::Constant(1, payload);
        RandomStates r;
        Regressor Y;
        for (int i = 0; i < 200; ++i) {
            const Vec2 q = r.q(), x = r.v(), y = r.v(), z = r.v();
            const Vec2 expected = arm.inertia(q) * z + arm.coriolis(q, x) * y;
            expectNear(model.torque(q, x, y, z, theta, Y), expected, 1e-12);
        }
    }
}

TEST(PayloadArm, AppendixValuesAndSkewSymmetry) {
    const PayloadArmDynamics arm(2.0);
    const Mat2 m = arm.inertia(Vec2(0.4, 0.0));  // cos q2 = 1
    EXPECT_NEAR(m(0, 0), 8.77 + 1.02 + 2.0 * 4.0, 1e-12);
    EXPECT_NEAR(m(0, 1), 0.76 + 0.51 + 2.0 * 2.0, 1e-12);
    EXPECT_NEAR(m(1, 0), m(0, 1), 0.0);  // M21 read as 1 + cos q2
    EXPECT_NEAR(m(1, 1), 0.62 + 2.0, 1e-12);
    // dM/dt - 2C is skew symmetric (C from Christoffel symbols).
    const Vec2 q(0.3, 1.1), dq(0.7, -1.3);
    const double h = 1e-6;
    const Mat2 mdot = (arm.inertia(q + h * dq) - arm.inertia(q - h * dq)) / (2.0 * h);
    const Mat2 n = mdot - 2.0 * arm.coriolis(q, dq);
    EXPECT_NEAR((n + n.transpose()).norm(), 0.0, 1e-8);
}

TEST(LineTrajectory, FollowsTheStraightLineWithAQuinticThenHolds) {
    const LineTrajectory line;
    const Vec2 start = LineTrajectory::tip(line.at(0.0).q);
    EXPECT_NEAR(start[0], -1.25, 1e-12);
    EXPECT_NEAR(start[1], 1.25, 1e-12);
    for (double t = 0.0; t <= 1.5; t += 0.05) {
        EXPECT_NEAR(LineTrajectory::tip(line.at(t).q)[1], 1.25, 1e-12) << t;
    }
    const Vec2 end = LineTrajectory::tip(line.at(1.5).q);
    EXPECT_NEAR(end[0], 1.25, 1e-12);
    EXPECT_NEAR(LineTrajectory::tip(line.at(0.75).q)[0], 0.0, 1e-12);  // half way at T/2
    const DesiredState held = line.at(3.0);
    EXPECT_TRUE(held.q.isApprox(line.at(1.5).q, 1e-12));
    EXPECT_EQ(held.dq.norm(), 0.0);
    EXPECT_EQ(held.ddq.norm(), 0.0);
    // Velocity and acceleration are the derivatives of the angles.
    const double h = 1e-5;
    for (double t : {0.2, 0.6, 1.0, 1.3}) {
        const DesiredState d = line.at(t);
        const Vec2 dq_fd = (line.at(t + h).q - line.at(t - h).q) / (2.0 * h);
        const Vec2 ddq_fd = (line.at(t + h).dq - line.at(t - h).dq) / (2.0 * h);
        expectNear(d.dq, dq_fd, 1e-6);
        expectNear(d.ddq, ddq_fd, 1e-5);
    }
}

TEST(LineTrajectory, RefusesALineOutOfReach) {
    LineSpec far;
    far.to = Vec2(2.5, 1.25);
    EXPECT_THROW(LineTrajectory{far}, std::invalid_argument);
}

}  // namespace
}  // namespace exo
