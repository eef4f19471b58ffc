// The simulated subject's joint impedance in the plant (issue 21).
#include <cmath>

#include <gtest/gtest.h>

#include "core/model/arm_dynamics.h"
#include "core/model/subject_impedance.h"
#include "core/sim/simulator.h"

namespace exo {
namespace {

SubjectSpec withImpedance() {
    SubjectSpec s = parseSubject("80:1.75");
    s.impedance[0] = {3.0, 0.4, 0.2, 1.5, 0.6};
    s.impedance[1] = {6.0, 0.6, 1.2, 2.0, 0.8};
    return s;
}

TEST(SubjectImpedance, TorqueIsSpringDamperAndReflexAboveItsThreshold) {
    const JointImpedanceSpec z{6.0, 0.6, 1.2, 2.0, 0.8};
    EXPECT_DOUBLE_EQ(impedanceTorque(z, 1.2, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(impedanceTorque(z, 1.7, 0.0), 3.0);
    EXPECT_DOUBLE_EQ(impedanceTorque(z, 1.2, 0.5), 0.3);        // below the threshold
    EXPECT_DOUBLE_EQ(impedanceTorque(z, 1.2, 0.8), 0.6 * 0.8);  // at it: continuous
    EXPECT_DOUBLE_EQ(impedanceTorque(z, 1.2, 1.3), 0.6 * 1.3 + 2.0 * 0.5);
    EXPECT_DOUBLE_EQ(impedanceTorque(z, 1.2, -1.3), -(0.6 * 1.3 + 2.0 * 0.5));
}

TEST(SubjectImpedance, PlantAddsItToTheRelaxedJoint) {
    const PlantParams plant;
    const SubjectSpec s = withImpedance();
    const ArmDynamics base(plant, s.body);
    const ArmDynamics with(plant, s);
    const Vec2 q(0.7, 1.9), dq(-1.1, 1.4);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_NEAR(with.potentialTorque(q)[j] - base.potentialTorque(q)[j],
                    s.impedance[j].stiffness * (q[j] - s.impedance[j].rest_angle), 1e-12);
        EXPECT_NEAR(with.dissipation(dq)[j] - base.dissipation(dq)[j],
                    impedanceTorque(s.impedance[j], s.impedance[j].rest_angle, dq[j]), 1e-12);
    }
    // The spring's energy is in the potential: P = dV/dq still holds.
    const double h = 1e-6;
    for (int j = 0; j < kJoints; ++j) {
        Vec2 dqj = Vec2::Zero();
        dqj[j] = h;
        const double numeric =
            (with.potentialEnergy(q + dqj) - with.potentialEnergy(q - dqj)) / (2 * h);
        EXPECT_NEAR(numeric, with.potentialTorque(q)[j], 1e-6);
    }
}

TEST(SubjectImpedance, ZeroImpedanceLeavesTodaysSubjectBitForBit) {
    Simulator a(PlantParams{}, parseSubject("s2"), 0.001, 7);
    SubjectSpec zero = parseSubject("s2");
    zero.impedance[1].rest_angle = 0.9;  // a rest angle alone adds no torque
    Simulator b(PlantParams{}, zero, 0.001, 7);
    a.reset(Vec2(0.2, 0.8), Vec2::Zero());
    b.reset(Vec2(0.2, 0.8), Vec2::Zero());
    for (int k = 0; k < 2000; ++k) {
        const Vec2 u(std::sin(0.003 * k) * 8.0, std::cos(0.002 * k) * 4.0);
        a.step(u);
        b.step(u);
    }
    EXPECT_EQ(a.position(), b.position());
    EXPECT_EQ(a.velocity(), b.velocity());
}

TEST(SubjectImpedance, TruthCombinesTheRelaxedJointAndTheSubjects) {
    const PlantParams plant;
    const SubjectSpec s = withImpedance();
    const JointImpedanceTruth e = impedanceTruth(plant, s, 1);
    EXPECT_DOUBLE_EQ(e.stiffness, plant.passive[1].stiffness + 6.0);
    EXPECT_DOUBLE_EQ(e.damping, plant.passive[1].damping + 0.6);
    EXPECT_NEAR(
        e.rest_angle,
        (plant.passive[1].stiffness * plant.passive[1].rest_angle + 6.0 * 1.2) / e.stiffness,
        1e-15);
    EXPECT_DOUBLE_EQ(e.reflex_gain, 2.0);
    EXPECT_DOUBLE_EQ(e.reflex_threshold, 0.8);
    EXPECT_DOUBLE_EQ(impedanceTruth(plant, parseSubject("exo"), 0).stiffness, 0.0);
}

TEST(SubjectImpedance, ReflexKinkKeepsTheIntegratorSmooth) {
    // A free arm coasting down through the threshold speed, its potential torque held off:
    // the kinetic energy only falls (dE/dt = -dq . D(dq)), with no chatter at the kink.
    SubjectSpec s = parseSubject("s1");
    s.impedance[1] = {0.0, 0.0, 0.0, 20.0, 0.5};  // the largest reflex gain a file allows
    PlantParams plant;
    plant.friction = {};
    Simulator sim(plant, s, 0.001, 1);
    sim.reset(Vec2(0.0, 1.2), Vec2(0.0, 3.0));
    double last = sim.dynamics().kineticEnergy(sim.position(), sim.velocity());
    for (int k = 0; k < 400; ++k) {
        sim.step(sim.dynamics().potentialTorque(sim.position()));
        const double energy = sim.dynamics().kineticEnergy(sim.position(), sim.velocity());
        ASSERT_TRUE(std::isfinite(energy));
        EXPECT_LE(energy, last * (1.0 + 1e-4)) << "step " << k;
        last = energy;
    }
    EXPECT_LT(std::fabs(sim.velocity()[1]), 0.5);  // the reflex took it below its threshold
}

TEST(ExoAlone, IsTheDeviceAtTheSubjectsUpperArmLength) {
    const PlantParams plant;
    const SubjectSpec s = parseSubject("s2");
    const ArmDynamics exo = ArmDynamics::exoAlone(plant, s);
    const LumpedArm device = lumpArm(plant, std::nullopt);
    EXPECT_FALSE(exo.hasSubject());
    EXPECT_DOUBLE_EQ(exo.lumped().l1, lumpArm(plant, s.body).l1);
    EXPECT_DOUBLE_EQ(exo.lumped().m2, device.m2);
    EXPECT_DOUBLE_EQ(exo.lumped().m1c1, device.m1c1);
    // No passive joint: only gravity and friction.
    EXPECT_DOUBLE_EQ(exo.potentialTorque(Vec2::Zero())[1], 0.0);
}

}  // namespace
}  // namespace exo
