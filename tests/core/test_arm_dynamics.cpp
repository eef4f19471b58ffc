#include <random>

#include <Eigen/LU>

#include <gtest/gtest.h>

#include "core/model/arm_dynamics.h"
#include "core/sim/simulator.h"

namespace exo {
namespace {

PlantParams frictionless() {
    PlantParams p;
    for (auto& f : p.friction) {
        f.viscous = 0.0;
        f.coulomb = 0.0;
    }
    for (auto& j : p.passive) j.damping = 0.0;
    // The mechanical stops damp what runs into them (the free swing reaches the elbow's).
    for (auto& s : p.stops) s.stiffness = s.damping = 0.0;
    return p;
}

}  // namespace

TEST(ArmDynamics, InertiaIsSymmetricPositiveDefinite) {
    const ArmDynamics arm(PlantParams{}, Anthropometry{95.0, 1.88});
    for (double q2 : {-1.0, 0.0, 0.8, 2.0}) {
        const Mat2 m = arm.inertia(Vec2(0.3, q2));
        EXPECT_DOUBLE_EQ(m(0, 1), m(1, 0));
        EXPECT_GT(m(0, 0), 0.0);
        EXPECT_GT(m.determinant(), 0.0);
    }
}

TEST(ArmDynamics, MdotMinusTwoCIsSkewSymmetric) {
    const ArmDynamics arm(PlantParams{}, Anthropometry{72.0, 1.69});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int trial = 0; trial < 50; ++trial) {
        const Vec2 q(u(rng), u(rng));
        const Vec2 dq(u(rng), u(rng));
        // dM/dt = sum_i dM/dq_i dq_i, by central differences.
        const double h = 1e-6;
        const Mat2 mdot = (arm.inertia(q + h * dq) - arm.inertia(q - h * dq)) / (2.0 * h);
        const Mat2 n = mdot - 2.0 * arm.coriolis(q, dq);
        EXPECT_NEAR((n + n.transpose()).norm(), 0.0, 1e-7) << "trial " << trial;
        const Vec2 x(u(rng), u(rng));
        EXPECT_NEAR(x.dot(n * x), 0.0, 1e-7);
    }
}

TEST(ArmDynamics, PotentialTorqueIsTheGradientOfPotentialEnergy) {
    const ArmDynamics arm(PlantParams{}, Anthropometry{95.0, 1.88});
    const Vec2 q(0.4, 1.1);
    const double h = 1e-6;
    for (int j = 0; j < kJoints; ++j) {
        Vec2 dq = Vec2::Zero();
        dq[j] = h;
        const double numeric =
            (arm.potentialEnergy(q + dq) - arm.potentialEnergy(q - dq)) / (2 * h);
        EXPECT_NEAR(arm.potentialTorque(q)[j], numeric, 1e-6);
    }
}

TEST(ArmDynamics, EnergyIsConservedWithoutFrictionOrTorque) {
    const PlantParams plant = frictionless();
    for (const char* who : {"exo", "s2"}) {
        Simulator sim(plant, parseSubject(who), 0.001, 1);
        sim.reset(Vec2(0.9, 0.5), Vec2(0.0, 1.0));
        const auto energy = [&] {
            return sim.dynamics().kineticEnergy(sim.position(), sim.velocity()) +
                   sim.dynamics().potentialEnergy(sim.position());
        };
        const double e0 = energy();
        double worst = 0.0;
        for (int k = 0; k < 5000; ++k) {
            sim.step(Vec2::Zero());
            worst = std::max(worst, std::fabs(energy() - e0));
        }
        EXPECT_LT(worst / e0, 1e-6) << who;
        EXPECT_GT(sim.velocity().norm() + std::fabs(sim.position()[0] - 0.9), 0.01) << "moved";
    }
}

TEST(ArmDynamics, FrictionOnlyDissipates) {
    const ArmDynamics arm(PlantParams{}, Anthropometry{72.0, 1.69});
    for (double v : {-1.0, -0.01, 0.02, 0.5}) {
        const Vec2 dq(v, -v);
        EXPECT_GT(dq.dot(arm.dissipation(dq)), 0.0);
    }
}

}  // namespace exo
