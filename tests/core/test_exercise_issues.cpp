// core's exercise validation as data: each fault names its field, joint, rule, value and
// limit; a ramp-in too short for a sinusoid that is itself within the limits names the
// shortest ramp-in that would do, and that one is accepted.
#include <gtest/gtest.h>

#include "core/exercise/exercise.h"

namespace exo {
namespace {

std::array<JointLimits, kJoints> limits() { return PlantParams{}.limits; }

Exercise still() {
    Exercise e = paperProtocol();
    e.start_position.reset();
    return e;
}

// The paper's shoulder motion changed below; the elbow held still at its centre.
Exercise shoulderOnly() {
    Exercise e = still();
    e.joints[1].B = 0.0;
    return e;
}

TEST(ExerciseIssues, AValidExerciseHasNone) {
    EXPECT_TRUE(exerciseIssues(still(), limits()).empty());
}

// verifies: RC-24 RC-43
TEST(ExerciseIssues, EveryFaultIsNamedNotOnlyTheFirst) {
    Exercise e = still();
    e.joints[0].B = 3.0;       // far beyond the shoulder's range, and too fast
    e.joints[1].omega = -1.0;  // a negative frequency
    const ValidationIssues issues = exerciseIssues(e, limits());
    ASSERT_GE(issues.size(), 3u);
    EXPECT_EQ(issues[0].field, exercise_field::kPosition);
    EXPECT_EQ(issues[0].joint, 0);
    EXPECT_EQ(issues[0].rule, ValidationRule::BelowMinimum);
    EXPECT_DOUBLE_EQ(issues[0].limit, limits()[0].position_min);
    EXPECT_DOUBLE_EQ(issues[0].value, e.joints[0].A - 3.0);
    bool omega = false;
    for (const auto& i : issues) {
        omega = omega || (i.field == exercise_field::kOmega && i.joint == 1 &&
                          i.rule == ValidationRule::BelowMinimum && i.value == -1.0);
    }
    EXPECT_TRUE(omega);
    // The thrown error: the first issue's English text, and all the issues.
    try {
        validateExercise(e, limits());
        FAIL() << "accepted";
    } catch (const InvalidInput& err) {
        EXPECT_EQ(std::string(err.what()), issues[0].message);
        EXPECT_EQ(err.issues().size(), issues.size());
    }
}

// verifies: RC-24 RC-27
TEST(ExerciseIssues, ARampInTooShortNamesTheShortestThatWould) {
    Exercise e = shoulderOnly();
    e.joints[0].B = 0.5;
    e.joints[0].omega = 1.0;  // 0.5 rad/s at full amplitude: within the limit
    e.duration = 60.0;
    e.ramp_in = 0.2;
    const ValidationIssues issues = exerciseIssues(e, limits());
    ASSERT_EQ(issues.size(), 1u);
    const ValidationIssue& i = issues[0];
    EXPECT_EQ(i.field, exercise_field::kRampIn);
    EXPECT_EQ(i.rule, ValidationRule::RampInTooShort);
    EXPECT_EQ(i.joint, 0);
    EXPECT_DOUBLE_EQ(i.value, 0.2);
    EXPECT_GT(i.limit, 0.2);
    EXPECT_NE(i.message.find("make ramp_in longer"), std::string::npos) << i.message;
    e.ramp_in = i.limit * 1.0001;
    EXPECT_TRUE(exerciseIssues(e, limits()).empty());
    e.ramp_in = i.limit * 0.99;
    EXPECT_FALSE(exerciseIssues(e, limits()).empty());
}

TEST(ExerciseIssues, ASinusoidTooFastIsNotBlamedOnTheRampIn) {
    Exercise e = shoulderOnly();
    e.joints[0].B = 0.5;
    e.joints[0].omega = 5.0;  // 2.5 rad/s: above the limit even at full amplitude
    e.duration = 60.0;
    e.ramp_in = 0.2;
    for (const auto& i : exerciseIssues(e, limits())) {
        EXPECT_NE(i.rule, ValidationRule::RampInTooShort) << i.message;
    }
}

}  // namespace
}  // namespace exo
