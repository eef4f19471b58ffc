#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/exercise/exercise.h"

namespace exo {
namespace {

std::string validationError(const Exercise& e) {
    try {
        validateExercise(e, PlantParams{}.limits);
    } catch (const std::invalid_argument& err) {
        return err.what();
    }
    return "";
}

void expectMentions(const std::string& text, std::initializer_list<const char*> parts) {
    for (const char* p : parts) EXPECT_NE(text.find(p), std::string::npos) << text << " / " << p;
}

}  // namespace

TEST(Exercise, PaperProtocolPreset) {
    const Exercise e = paperProtocol();
    constexpr double pi = std::numbers::pi;
    EXPECT_EQ(e.name, "paper");
    EXPECT_DOUBLE_EQ(e.joints[0].A, pi / 10);
    EXPECT_DOUBLE_EQ(e.joints[1].A, pi / 4);
    EXPECT_DOUBLE_EQ(e.joints[1].phi, -pi / 2);
    EXPECT_DOUBLE_EQ(e.joints[1].omega, 0.5);
    EXPECT_DOUBLE_EQ(startPosition(e)[1], pi / 4);
    EXPECT_EQ(validationError(e), "");
}

TEST(Exercise, DerivativesMatchFiniteDifferences) {
    const Exercise e = paperProtocol();
    const double t = 3.7, h = 1e-5;
    const DesiredState d = desiredAt(e, t);
    const Vec2 dq = (desiredAt(e, t + h).q - desiredAt(e, t - h).q) / (2 * h);
    const Vec2 ddq = (desiredAt(e, t + h).dq - desiredAt(e, t - h).dq) / (2 * h);
    EXPECT_LT((dq - d.dq).norm(), 1e-8);
    EXPECT_LT((ddq - d.ddq).norm(), 1e-8);
}

// verifies: RC-24
TEST(Exercise, OutOfRangeNamesJointLimitAndValue) {
    Exercise e = paperProtocol();
    e.joints[1].A = 2.3;  // elbow up to 2.614 rad, above 2.4
    expectMentions(validationError(e), {"joint 2 (elbow)", "2.6142", "maximum 2.4000"});
    e = paperProtocol();
    e.joints[0].A = -0.4;  // shoulder down to -0.714
    expectMentions(validationError(e), {"joint 1 (shoulder)", "-0.7142", "minimum -0.5000"});
}

// verifies: RC-24
TEST(Exercise, VelocityAndAccelerationLimits) {
    Exercise e = paperProtocol();
    e.joints[0].omega = 8.0;  // |B| omega = 2.51 rad/s > 2.0
    expectMentions(validationError(e), {"joint 1 (shoulder)", "velocity", "2.5133", "2.0000"});
    e = paperProtocol();
    e.joints[1].B = 0.1;
    e.joints[1].omega = 12.0;  // 1.2 rad/s is fine, 14.4 rad/s^2 is not
    expectMentions(validationError(e), {"joint 2 (elbow)", "acceleration", "14.4000", "10.0000"});
}

// verifies: RC-24
TEST(Exercise, BadDurationStartAndNumbers) {
    Exercise e = paperProtocol();
    e.duration = 0.0;
    expectMentions(validationError(e), {"duration"});
    e = paperProtocol();
    e.start_position = Vec2(0.0, -0.3);
    expectMentions(validationError(e), {"joint 2 (elbow)", "start position", "-0.3000"});
    e = paperProtocol();
    e.joints[0].omega = -1.0;
    expectMentions(validationError(e), {"omega", "positive"});
    e = paperProtocol();
    e.joints[0].B = std::nan("");
    expectMentions(validationError(e), {"finite"});
}

}  // namespace exo
