// The passive stretch assessment's trajectory (issue 21): inside the range, below the limits,
// smooth, with segments that say what moves when.
#include <cmath>

#include <gtest/gtest.h>

#include "core/exercise/assessment_protocol.h"

namespace exo {
namespace {

std::array<JointLimits, kJoints> deviceRange() { return PlantParams{}.limits; }

TEST(AssessmentProtocol, StaysInsideTheRangeAndBelowTheLimits) {
    const auto range = deviceRange();
    const Vec2 safety(2.5, 2.5);
    const AssessmentProtocol p(AssessmentOptions{}, range, safety);
    const double dt = 0.001;
    DesiredState last = p.at(0.0);
    EXPECT_EQ(last.q, p.start());
    for (double t = dt; t <= p.duration() + 1.0; t += dt) {
        const DesiredState d = p.at(t);
        for (int j = 0; j < kJoints; ++j) {
            ASSERT_GE(d.q[j], range[j].position_min + 0.1 - 1e-12) << "t " << t;
            ASSERT_LE(d.q[j], range[j].position_max - 0.1 + 1e-12) << "t " << t;
            ASSERT_LE(std::fabs(d.dq[j]), p.options().fast_velocity + 1e-12) << "t " << t;
            ASSERT_LE(std::fabs(d.ddq[j]), 0.8 * range[j].acceleration_max + 1e-9) << "t " << t;
            // Continuous: no step in q or dq from one period to the next.
            ASSERT_LT(std::fabs(d.q[j] - last.q[j]), p.options().fast_velocity * dt + 1e-9);
            ASSERT_LT(std::fabs(d.dq[j] - last.dq[j]), range[j].acceleration_max * dt) << "t " << t;
        }
        last = d;
    }
    EXPECT_EQ(last.dq, Vec2::Zero());  // it ends at rest
}

TEST(AssessmentProtocol, SegmentsTileTheDurationOneJointAtATime) {
    const AssessmentOptions o;
    const AssessmentProtocol p(o, deviceRange(), Vec2(2.5, 2.5));
    const auto& segments = p.segments();
    ASSERT_FALSE(segments.empty());
    EXPECT_EQ(segments.front().start, 0.0);
    EXPECT_NEAR(segments.back().end, p.duration(), 1e-9);
    int stretches[kJoints][2] = {};
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const AssessmentSegment& s = segments[i];
        if (i > 0) {
            EXPECT_NEAR(s.start, segments[i - 1].end, 1e-9);
        }
        if (s.band == AssessmentBand::Slow || s.band == AssessmentBand::Fast) {
            ++stretches[s.joint][s.band == AssessmentBand::Fast];
            const double mid = 0.5 * (s.start + s.end);
            const DesiredState d = p.at(mid);
            EXPECT_NEAR(d.dq[s.joint], s.velocity, 1e-9);  // constant velocity mid-stretch
            EXPECT_EQ(d.dq[1 - s.joint], 0.0);             // the other joint held
            EXPECT_NEAR(std::fabs(s.velocity),
                        s.band == AssessmentBand::Fast ? o.fast_velocity : o.slow_velocity, 1e-12);
        }
    }
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(stretches[j][0], 2 * o.repeats);  // there and back, each repeat
        EXPECT_EQ(stretches[j][1], 2 * o.repeats);
    }
    // Held mid-range while the other joint moves.
    EXPECT_NEAR(p.heldAt(1), 0.5 * (deviceRange()[1].position_min + deviceRange()[1].position_max),
                1e-12);
}

TEST(AssessmentProtocol, FastVelocityIsClampedBelowTheVelocityLimit) {
    AssessmentOptions o;
    o.fast_velocity = 3.0;
    const AssessmentProtocol p(o, deviceRange(), Vec2(1.0, 2.5));
    EXPECT_DOUBLE_EQ(p.options().fast_velocity, 0.9 * 1.0);
    for (const auto& s : p.segments()) EXPECT_LE(std::fabs(s.velocity), 0.9);
}

TEST(AssessmentProtocol, RefusesOptionsAndRangesThatCannotWork) {
    const auto range = deviceRange();
    const Vec2 safety(2.5, 2.5);
    const auto refuses = [&](AssessmentOptions o, const char* needle,
                             std::array<JointLimits, kJoints> r) {
        try {
            AssessmentProtocol(o, r, safety);
            ADD_FAILURE() << needle << ": accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    AssessmentOptions o;
    o.slow_velocity = 0.0;
    refuses(o, "slow_velocity must be a positive number", range);
    o = {};
    o.fast_velocity = 0.1;
    refuses(o, "fast_velocity (0.1 rad/s) must be above slow_velocity", range);
    o = {};
    o.repeats = 0;
    refuses(o, "repeats must be between 1 and 20", range);
    o = {};
    o.hold_s = -1.0;
    refuses(o, "hold_s must be between 0 and 60 s", range);
    auto narrow = range;
    narrow[1].position_min = 1.0;
    narrow[1].position_max = 1.4;
    refuses({}, "the elbow's range [1, 1.4] rad less the assessment margin", narrow);
    o = {};
    o.slow_velocity = 2.4;
    o.fast_velocity = 2.45;
    refuses(o, "is not below its fast velocity once clamped", range);
}

}  // namespace
}  // namespace exo
