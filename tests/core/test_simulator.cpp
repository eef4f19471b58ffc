#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sim/simulator.h"

namespace exo {

// verifies: RC-6
TEST(Simulator, AppliesTorqueWithinTheActuatorLimits) {
    const PlantParams plant;
    Simulator sim(plant, parseSubject("s2"), 0.001, 1);
    sim.reset(Vec2(0.3, 0.8), Vec2::Zero());
    const Vec2 limits = plant.torqueLimits();
    EXPECT_NEAR(limits[0], 0.0302 * 160 * 0.72 * 12.0, 1e-9);
    const Vec2 applied = sim.step(Vec2(1000.0, -1000.0));
    EXPECT_DOUBLE_EQ(applied[0], limits[0]);
    EXPECT_DOUBLE_EQ(applied[1], -limits[1]);
    const Vec2 inside = sim.step(Vec2(1.5, -2.5));
    EXPECT_DOUBLE_EQ(inside[0], 1.5);
    EXPECT_DOUBLE_EQ(inside[1], -2.5);
}

// verifies: RC-5
TEST(Simulator, NonFiniteCommandNeverReachesTheMotors) {
    Simulator sim(PlantParams{}, parseSubject("exo"), 0.001, 1);
    sim.reset(Vec2(0.3, 0.8), Vec2::Zero());
    const Vec2 applied = sim.step(Vec2(std::numeric_limits<double>::quiet_NaN(), 1.0));
    EXPECT_EQ(applied[0], 0.0);
    EXPECT_TRUE(sim.position().allFinite());
}

TEST(Simulator, SubstepsConvergeToTheSameTrajectory) {
    PlantParams coarse;
    coarse.substeps = 1;
    PlantParams fine;
    fine.substeps = 16;
    Simulator a(coarse, parseSubject("s1"), 0.001, 1);
    Simulator b(fine, parseSubject("s1"), 0.001, 1);
    a.reset(Vec2(1.0, 0.2), Vec2::Zero());
    b.reset(Vec2(1.0, 0.2), Vec2::Zero());
    for (int k = 0; k < 2000; ++k) {
        a.step(Vec2(2.0, 1.0));
        b.step(Vec2(2.0, 1.0));
    }
    EXPECT_LT((a.position() - b.position()).norm(), 1e-6);
}

TEST(Simulator, BrakeHoldsTheJoints) {
    Simulator sim(PlantParams{}, parseSubject("s2"), 0.001, 1);
    sim.reset(Vec2(0.6, 1.0), Vec2(0.5, 0.0));
    sim.setBrake(true);
    for (int k = 0; k < 100; ++k) sim.step(Vec2(5.0, 5.0));
    EXPECT_DOUBLE_EQ(sim.position()[0], 0.6);
    EXPECT_DOUBLE_EQ(sim.velocity().norm(), 0.0);
}

// A brake per joint: the braked joint stays put while the other moves under its torque.
TEST(Simulator, OneJointsBrakeHoldsOnlyThatJoint) {
    Simulator sim(PlantParams{}, parseSubject("exo"), 0.001, 1);
    sim.reset(Vec2(0.6, 1.0), Vec2::Zero());
    sim.setBrake(0, true);
    EXPECT_TRUE(sim.braked(0));
    EXPECT_FALSE(sim.braked(1));
    for (int k = 0; k < 200; ++k) sim.step(Vec2(5.0, 0.0));
    EXPECT_DOUBLE_EQ(sim.position()[0], 0.6);
    EXPECT_EQ(sim.velocity()[0], 0.0);
    EXPECT_LT(sim.position()[1], 0.95) << "the free elbow falls under gravity";
    sim.setBrake(0, false);
    sim.setBrake(1, true);
    const double elbow = sim.position()[1];
    for (int k = 0; k < 200; ++k) sim.step(Vec2(5.0, 0.0));
    EXPECT_GT(sim.position()[0], 0.6) << "the released shoulder follows its torque";
    EXPECT_DOUBLE_EQ(sim.position()[1], elbow);
}

// The mechanical stops are stiff springs just outside the range of motion: a joint driven
// into one stops a few hundredths of a radian inside it, and comes back out when let go.
TEST(Simulator, MechanicalStopsHoldAJointDrivenIntoThem) {
    const PlantParams plant;
    Simulator sim(plant, parseSubject("exo"), 0.001, 1);
    sim.reset(Vec2(2.5, 1.0), Vec2::Zero());
    for (int k = 0; k < 3000; ++k) sim.step(Vec2(30.0, -20.0));
    const double shoulder_in = sim.position()[0] - plant.stops[0].position_max;
    const double elbow_in = plant.stops[1].position_min - sim.position()[1];
    EXPECT_GT(shoulder_in, 0.0);
    EXPECT_LT(shoulder_in, 30.0 / 3000.0 * 1.5);  // about torque / stiffness
    EXPECT_GT(elbow_in, 0.0);
    EXPECT_LT(elbow_in, 20.0 / 3000.0 * 1.5);
    EXPECT_LT(sim.velocity().norm(), 1e-3) << "damped: at rest against the stops";
    for (int k = 0; k < 500; ++k) sim.step(Vec2::Zero());
    EXPECT_LT(sim.position()[0], plant.stops[0].position_max + 1e-4) << "pushed back out";
}

// Away from the stops the trajectory is bit for bit the one without stops.
TEST(Simulator, StopsChangeNothingInsideTheRangeOfMotion) {
    PlantParams none;
    none.stops[0].stiffness = none.stops[1].stiffness = 0.0;
    Simulator a(PlantParams{}, parseSubject("s1"), 0.001, 1);
    Simulator b(none, parseSubject("s1"), 0.001, 1);
    a.reset(Vec2(1.0, 0.2), Vec2::Zero());
    b.reset(Vec2(1.0, 0.2), Vec2::Zero());
    for (int k = 0; k < 2000; ++k) {
        a.step(Vec2(2.0, 1.0));
        b.step(Vec2(2.0, 1.0));
    }
    EXPECT_EQ(a.position(), b.position());
    EXPECT_EQ(a.velocity(), b.velocity());
}

TEST(SensorModel, QuantizesAndEstimatesVelocity) {
    const PlantParams plant;
    SensorModel sensor(plant, 0.001, 1);
    const double res = sensor.resolution(0);
    EXPECT_NEAR(res, 2.0 * M_PI / (2000.0 * 160.0), 1e-15);
    sensor.reset(Vec2::Zero(), Vec2::Zero());
    Measurement m;
    const Vec2 speed(0.3, -0.2);
    for (int k = 1; k <= 500; ++k) m = sensor.sample(speed * (k * 0.001));
    EXPECT_NEAR(std::remainder(m.q[0], res), 0.0, 1e-12);
    EXPECT_NEAR(m.dq[0], 0.3, 0.03);
    EXPECT_NEAR(m.dq[1], -0.2, 0.03);
}

TEST(SensorModel, VelocityNoiseHasTheRequestedSigma) {
    PlantParams plant;
    plant.sensor.velocity_noise_sigma = 0.05;
    SensorModel sensor(plant, 0.001, 42);
    sensor.reset(Vec2::Zero(), Vec2::Zero());
    double sum = 0.0, sum2 = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const double v = sensor.sample(Vec2::Zero()).dq[0];
        sum += v;
        sum2 += v * v;
    }
    const double mean = sum / n;
    EXPECT_NEAR(mean, 0.0, 0.003);
    EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.05, 0.002);
}

}  // namespace exo
