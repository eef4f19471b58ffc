// The emulated EPOS2 measures its motor, not the joint: an incremental encoder that reads
// 0 at power-on wherever the arm is, counts, speed and current with the motor's wiring
// polarity, and a current setpoint that is the motor's.
#include <gtest/gtest.h>

#include "emulator_fixture.h"

namespace exo::hal {
namespace {

using test::kElbow;
using test::kShoulder;

EmulatedDevice poweredOnAt(double shoulder, double elbow) {
    EmulatedDevice d;
    d.power_on_posture = Vec2(shoulder, elbow);
    return d;
}

class Encoder : public test::EmulatorFixture {
  protected:
    Encoder() : EmulatorFixture(poweredOnAt(0.3, 1.2)) {}
};

TEST_F(Encoder, ReadsZeroAtPowerOnWhereverTheArmIs) {
    EXPECT_NEAR(q(0), 0.3, 1e-12);
    EXPECT_EQ(master.position(kShoulder), 0);
    EXPECT_EQ(master.position(kElbow), 0);
    master.cycles(5);  // braked: nothing moves
    EXPECT_EQ(master.position(kShoulder), 0);
    EXPECT_EQ(master.position(kElbow), 0);
}

// The shoulder's motor is wired +1, the elbow's -1: a negative motor current lifts the
// elbow, and its count runs down as it rises.
TEST_F(Encoder, CountsSpeedAndCurrentAreTheMotors) {
    master.currentMode(kShoulder, 2000);
    master.currentMode(kElbow, -1000);
    const Vec2 q0(q(0), q(1));
    master.cycles(150);
    EXPECT_GT(q(0), q0[0] + 0.01) << "the shoulder rose";
    EXPECT_GT(q(1), q0[1] + 0.01) << "a negative motor current raised the elbow";
    for (int j = 0; j < kJoints; ++j) {
        const int node = j + 1;
        const double counts = countsPerJointRad(j) * (q(j) - q0[j]);
        EXPECT_NEAR(master.position(node), counts, 1.0) << "joint " << j;
        const double rpm = countsPerJointRad(j) / 2000.0 * 60.0 * plant().measured().dq[j];
        EXPECT_NEAR(static_cast<std::int32_t>(master.read(node, epos2::kVelocityActual, 0, 4)), rpm,
                    1.0)
            << "joint " << j;
    }
    EXPECT_LT(master.position(kElbow), -100);
    EXPECT_EQ(static_cast<std::int16_t>(master.read(kShoulder, epos2::kCurrentActual, 0, 2)), 2000);
    EXPECT_EQ(static_cast<std::int16_t>(master.read(kElbow, epos2::kCurrentActual, 0, 2)), -1000);
    EXPECT_NEAR(plant().jointTorque(1), 1.0 * PlantParams{}.actuators[1].torquePerAmp(), 1e-12);
}

// The counts are the motor's quadrature edges: one count is 1 / 2000 of a motor turn.
TEST_F(Encoder, QuantisesToTheMotorsCounts) {
    master.currentMode(kShoulder, 2500);
    for (int k = 0; k < 200; ++k) {
        master.cycle();
        const double exact = countsPerJointRad(0) * (q(0) - 0.3);
        ASSERT_LE(std::abs(master.position(kShoulder) - exact), 1.0) << "cycle " << k;
    }
}

}  // namespace
}  // namespace exo::hal
