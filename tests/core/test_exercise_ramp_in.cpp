// The exercise ramp-in: q_d = A + r(t) B sin(omega t + phi), r the quintic smootherstep over
// ramp_in seconds. Continuity at both ends of the ramp, the envelope, the ends of r, and the
// bad input the YAML loader and the validation refuse.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/config/exercise_file.h"
#include "core/config/yaml_fields.h"
#include "core/exercise/exercise.h"
#include "core/exercise/smootherstep.h"
#include "core/exercise/trajectory.h"

namespace exo {
namespace {

constexpr double kRamp = 4.0;

Exercise rampedExercise() {
    Exercise e = paperProtocol();
    e.start_position.reset();
    e.joints[0].phi = 0.7;  // sin(phi) != 0 on both joints: the ramp has something to scale
    e.ramp_in = kRamp;
    return e;
}

// Central differences of one level of the desired state, from the side of t given by `side`
// (-1: only times before t, +1: only after), so a jump at t would show.
Vec2 oneSidedDerivative(const Exercise& e, double t, int side, int level) {
    const double h = 1e-5 * side;
    auto pick = [&](double tt) {
        const DesiredState d = desiredAt(e, tt);
        return level == 0 ? d.q : d.dq;
    };
    // Second-order one-sided difference: (-3 f0 + 4 f1 - f2) / (2h).
    return (-3.0 * pick(t) + 4.0 * pick(t + h) - pick(t + 2.0 * h)) / (2.0 * h);
}

std::string yamlError(const std::string& yaml) {
    try {
        parseExercise(YAML::Load(yaml), "ramp.yaml");
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

std::string validationError(const Exercise& e) {
    try {
        validateExercise(e, PlantParams{}.limits);
    } catch (const std::invalid_argument& err) {
        return err.what();
    }
    return "";
}

}  // namespace

TEST(SmootherStep, EndsAndDerivatives) {
    EXPECT_EQ(smootherStep(0.0).r, 0.0);
    EXPECT_EQ(smootherStep(1.0).r, 1.0);
    EXPECT_EQ(smootherStep(-0.5).r, 0.0);
    EXPECT_EQ(smootherStep(1.5).r, 1.0);
    EXPECT_DOUBLE_EQ(smootherStep(0.5).r, 0.5);
    // Zero slope and curvature at both ends, approached from inside.
    for (double x : {1e-9, 1.0 - 1e-9}) {
        EXPECT_NEAR(smootherStep(x).dr, 0.0, 1e-12) << x;
        EXPECT_NEAR(smootherStep(x).ddr, 0.0, 1e-6) << x;
    }
    // The analytic derivatives match finite differences inside, and the stated maxima hold.
    double max_slope = 0.0, max_curvature = 0.0;
    for (int i = 1; i < 1000; ++i) {
        const double x = i / 1000.0, h = 1e-6;
        const SmootherStep s = smootherStep(x);
        EXPECT_NEAR(s.dr, (smootherStep(x + h).r - smootherStep(x - h).r) / (2 * h), 1e-6) << x;
        EXPECT_NEAR(s.ddr, (smootherStep(x + h).dr - smootherStep(x - h).dr) / (2 * h), 1e-5) << x;
        max_slope = std::max(max_slope, std::fabs(s.dr));
        max_curvature = std::max(max_curvature, std::fabs(s.ddr));
    }
    EXPECT_LE(max_slope, kSmootherStepMaxSlope);
    EXPECT_GT(max_slope, kSmootherStepMaxSlope - 1e-3);
    EXPECT_LE(max_curvature, kSmootherStepMaxCurvature);
    EXPECT_GT(max_curvature, kSmootherStepMaxCurvature - 1e-3);
}

// verifies: RC-27
TEST(ExerciseRampIn, StartsAtRestOnTheCentre) {
    const Exercise e = rampedExercise();
    const DesiredState d = desiredAt(e, 0.0);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(d.q[j], e.joints[j].A) << j;
        EXPECT_EQ(d.dq[j], 0.0) << j;
        EXPECT_EQ(d.ddq[j], 0.0) << j;
    }
    // The start-posture check and the rest posture use this start.
    EXPECT_EQ(ExerciseTrajectory(e).start(), Vec2(e.joints[0].A, e.joints[1].A));
    // Without the ramp the same exercise starts on the sinusoid, away from A.
    Exercise plain = e;
    plain.ramp_in = 0.0;
    EXPECT_GT(std::fabs(startPosition(plain)[0] - e.joints[0].A), 0.1);
}

// verifies: RC-27
TEST(ExerciseRampIn, NoJumpAtEitherEndOfTheRamp) {
    const Exercise e = rampedExercise();
    Exercise plain = e;
    plain.ramp_in = 0.0;
    for (double t : {0.0, kRamp}) {
        // Derivatives from the left (the rest before the session, or the ramp) and from the
        // right agree with the analytic ones: no step in q_d, dq_d or ddq_d.
        const DesiredState d = desiredAt(e, t);
        for (int side : {-1, +1}) {
            EXPECT_LT((oneSidedDerivative(e, t, side, 0) - d.dq).norm(), 1e-6) << t << side;
            EXPECT_LT((oneSidedDerivative(e, t, side, 1) - d.ddq).norm(), 1e-5) << t << side;
        }
        const DesiredState before = desiredAt(e, t - 1e-9);
        EXPECT_LT((before.q - d.q).norm(), 1e-8) << t;
        EXPECT_LT((before.dq - d.dq).norm(), 1e-8) << t;
        EXPECT_LT((before.ddq - d.ddq).norm(), 1e-6) << t;
    }
    // At and after the end of the ramp it is the plain sinusoid, exactly.
    for (double t : {kRamp, kRamp + 0.001, 17.3}) {
        EXPECT_EQ(desiredAt(e, t).q, desiredAt(plain, t).q) << t;
        EXPECT_EQ(desiredAt(e, t).ddq, desiredAt(plain, t).ddq) << t;
    }
}

TEST(ExerciseRampIn, AnalyticDerivativesInsideTheRamp) {
    const Exercise e = rampedExercise();
    for (double t : {0.3, 1.0, 2.0, 3.1, 3.99}) {
        const double h = 1e-5;
        const DesiredState d = desiredAt(e, t);
        const Vec2 dq = (desiredAt(e, t + h).q - desiredAt(e, t - h).q) / (2 * h);
        const Vec2 ddq = (desiredAt(e, t + h).dq - desiredAt(e, t - h).dq) / (2 * h);
        EXPECT_LT((dq - d.dq).norm(), 1e-8) << t;
        EXPECT_LT((ddq - d.ddq).norm(), 1e-7) << t;
    }
}

// verifies: RC-27
TEST(ExerciseRampIn, AmplitudeStaysInsideTheEnvelope) {
    const Exercise e = rampedExercise();
    bool grew = false;
    for (int i = 0; i <= 2000; ++i) {  // 20 s: the shoulder passes a full peak after the ramp
        const double t = i * 0.01;
        const double r = smootherStep(t / kRamp).r;
        const DesiredState d = desiredAt(e, t);
        for (int j = 0; j < kJoints; ++j) {
            const auto& s = e.joints[j];
            EXPECT_LE(std::fabs(d.q[j] - s.A), r * std::fabs(s.B) + 1e-15) << t << " " << j;
            // Exactly the scaled sinusoid.
            EXPECT_NEAR(d.q[j], s.A + r * s.B * std::sin(s.omega * t + s.phi), 1e-15);
        }
        if (t > kRamp && std::fabs(d.q[0] - e.joints[0].A) > 0.9 * std::fabs(e.joints[0].B))
            grew = true;
    }
    EXPECT_TRUE(grew) << "after the ramp the full amplitude is reached";
}

TEST(ExerciseRampIn, ZeroRampInIsTodaysSinusoid) {
    const Exercise e = paperProtocol();
    ASSERT_EQ(e.ramp_in, 0.0);
    for (double t : {0.0, 0.5, 12.25}) {
        const DesiredState d = desiredAt(e, t);
        const auto& s = e.joints[1];
        EXPECT_EQ(d.q[1], s.A + s.B * std::sin(s.omega * t + s.phi));
        EXPECT_EQ(d.dq[1], s.B * s.omega * std::cos(s.omega * t + s.phi));
    }
}

TEST(ExerciseRampIn, ValidationNamesTheKey) {
    Exercise e = rampedExercise();
    EXPECT_EQ(validationError(e), "");
    e.ramp_in = -1.0;
    EXPECT_NE(validationError(e).find("ramp_in"), std::string::npos) << validationError(e);
    e.ramp_in = e.duration + 1.0;
    const std::string longer = validationError(e);
    EXPECT_NE(longer.find("ramp_in"), std::string::npos) << longer;
    EXPECT_NE(longer.find("shorter than the duration"), std::string::npos) << longer;
    e.ramp_in = e.duration;
    EXPECT_NE(validationError(e).find("ramp_in"), std::string::npos);
    // A ramp so short that the growth itself is too fast for the device.
    e = rampedExercise();
    e.joints[0].B = 0.3;
    e.ramp_in = 0.05;
    const std::string fast = validationError(e);
    EXPECT_NE(fast.find("make ramp_in longer"), std::string::npos) << fast;
}

TEST(ExerciseRampIn, YamlReadsRampIn) {
    const Exercise e = parseExercise(YAML::Load(R"(
exercise:
  name: gentle
  duration: 30
  ramp_in: 5
  shoulder: {A: 0.4, B: 0.2, omega: 0.3}
  elbow: {A: 0.9, B: 0.3, omega: 0.3}
)"),
                                     "ramp.yaml");
    EXPECT_DOUBLE_EQ(e.ramp_in, 5.0);
}

// verifies: RC-39
TEST(ExerciseRampIn, YamlRefusesANegativeOrTooLongRampIn) {
    const std::string joints =
        "shoulder: {A: 0.4, B: 0.2, omega: 0.3}, elbow: {A: 0.9, B: 0.3, omega: 0.3}}";
    const std::string negative =
        yamlError("exercise: {name: x, duration: 30, ramp_in: -2, " + joints);
    EXPECT_NE(negative.find("'exercise.ramp_in'"), std::string::npos) << negative;
    EXPECT_NE(negative.find("ramp.yaml:1"), std::string::npos) << negative;
    const std::string longer =
        yamlError("exercise: {name: x, duration: 30, ramp_in: 45, " + joints);
    EXPECT_NE(longer.find("'exercise.ramp_in' (45 s) must be shorter than 'exercise.duration'"),
              std::string::npos)
        << longer;
    EXPECT_NE(
        yamlError("exercise: {name: x, duration: 30, ramp_in: soon, " + joints).find("ramp_in"),
        std::string::npos);
}

}  // namespace exo
