// The passive stretch assessment's trajectory (issue 21): inside the range, below the limits,
// smooth, with segments that say what moves when; each joint stretched from the rest posture,
// the other held there; and (issue 30) each stretch ended at the patient's end-feel, what
// follows planned again from there, the fast stretches never past the slow ones' ends.
#include <cmath>

#include <gtest/gtest.h>

#include "core/exercise/assessment_protocol.h"
#include "core/exercise/end_feel_watch.h"
#include "core/model/arm_dynamics.h"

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
    // Held at the rest posture while the other joint moves: where the arm starts and ends.
    EXPECT_EQ(p.heldAt(0), kAssessmentRestShoulder);
    EXPECT_EQ(p.heldAt(1), kAssessmentRestElbow);
    EXPECT_EQ(p.start(), Vec2(kAssessmentRestShoulder, kAssessmentRestElbow));
    EXPECT_EQ(p.at(0.0).q, p.start());
}

// A stand-in for the patient: the tissue's resistance is a spring of `stiffness` about
// `rest`, and the arm follows the desired state exactly.
struct Patient {
    Vec2 stiffness, rest;
    Vec2 resistance(const Vec2& q) const { return stiffness.cwiseProduct(q - rest); }
};

// Runs the protocol against the stand-in as a session would (its clock at 1 ms steps, the
// reading first), with the watch on the rigid arm of the bare exoskeleton; returns the
// desired positions.
std::vector<Vec2> run(AssessmentProtocol& p, const Patient& patient) {
    const PlantParams plant;
    const ArmDynamics rigid = EndFeelWatch::rigidArm(plant, parseSubject("exo"));
    EndFeelLimits limits;
    limits.end_feel_torque = p.options().end_feel_torque;
    EndFeelWatch watch(rigid, limits, 0.001);
    p.watchEndFeel(&watch);
    std::vector<Vec2> q;
    DesiredState d = p.at(0.0);
    for (int k = 1; !p.finished() && k < 1'000'000; ++k) {
        // What the drives would measure: the rigid arm's torque plus the tissue's.
        const Vec2 torque = EndFeelWatch::resistance(rigid, d.q, d.dq, d.ddq, Vec2::Zero()) * -1.0 +
                            patient.resistance(d.q);
        p.observe(d.q, d.dq, torque);
        d = p.at(k * 0.001);
        q.push_back(d.q);
    }
    return q;
}

TEST(AssessmentProtocol, AStretchEndsAtTheEndFeelAndTheRestIsPlannedFromThere) {
    AssessmentOptions o;
    o.repeats = 1;
    AssessmentProtocol p(o, deviceRange(), Vec2(2.5, 2.5));
    const double planned = p.duration();
    // Springs of 20 N m/rad about 0.3 and 1.0 rad: the end-feel torques (10, 8 N m) are reached
    // 0.5 and 0.4 rad either side, inside the device's range.
    const Patient patient{Vec2(20.0, 20.0), Vec2(0.3, 1.0)};
    const std::vector<Vec2> q = run(p, patient);
    ASSERT_TRUE(p.finished());
    EXPECT_LT(p.duration(), planned);  // shorter than the plan to the range's edges
    for (int j = 0; j < kJoints; ++j) {
        double lo = 1e9, hi = -1e9;
        for (const Vec2& x : q) {
            lo = std::min(lo, x[j]);
            hi = std::max(hi, x[j]);
        }
        const double reach = o.end_feel_torque[j] / patient.stiffness[j];
        // Past the end-feel by the slow stretch's deceleration (0.5 degrees) and the watch's
        // 20 ms filter (0.2 degrees) at most.
        EXPECT_GT(hi, patient.rest[j] + reach - 1e-3) << kJointNames[j];
        EXPECT_LT(hi, patient.rest[j] + reach + 0.015) << kJointNames[j];
        EXPECT_LT(lo, patient.rest[j] - reach + 1e-3) << kJointNames[j];
        EXPECT_GT(lo, patient.rest[j] - reach - 0.015) << kJointNames[j];
    }
    int ended = 0;
    for (const AssessmentSegment& s : p.segments()) {
        if (s.band == AssessmentBand::Slow) ended += s.ended_by == StretchEnd::EndFeel;
    }
    EXPECT_EQ(ended, 2 * kJoints);  // every slow stretch, both ways, both joints
}

TEST(AssessmentProtocol, TheFastStretchNeverGoesPastWhereTheSlowOneStopped) {
    AssessmentOptions o;
    o.repeats = 2;
    AssessmentProtocol p(o, deviceRange(), Vec2(2.5, 2.5));
    const Patient patient{Vec2(15.0, 25.0), Vec2(0.5, 0.9)};
    const std::vector<Vec2> q = run(p, patient);
    for (int j = 0; j < kJoints; ++j) {
        double slow_lo = 1e9, slow_hi = -1e9;
        for (const AssessmentSegment& s : p.segments()) {
            if (s.joint != j || (s.band != AssessmentBand::Slow && s.band != AssessmentBand::Fast))
                continue;
            double lo = 1e9, hi = -1e9;
            for (std::size_t k = static_cast<std::size_t>(s.start * 1000.0);
                 k < q.size() && k <= static_cast<std::size_t>(s.end * 1000.0); ++k) {
                lo = std::min(lo, q[k][j]);
                hi = std::max(hi, q[k][j]);
            }
            if (s.band == AssessmentBand::Slow) {
                if (s.velocity > 0.0) slow_hi = hi;
                if (s.velocity < 0.0) slow_lo = lo;
                continue;
            }
            EXPECT_LE(hi, slow_hi + 1e-9) << kJointNames[j] << " at " << s.start;
            EXPECT_GE(lo, slow_lo - 1e-9) << kJointNames[j] << " at " << s.start;
        }
    }
}

// Its plan's storage is reserved when it is made (and when it is copied): replanning on the
// real-time thread never allocates; a copy keeps the plan as it stands.
TEST(AssessmentProtocol, ACopyKeepsItsPlan) {
    const AssessmentProtocol p(AssessmentOptions{}, deviceRange(), Vec2(2.5, 2.5));
    const AssessmentProtocol copy(p);
    EXPECT_EQ(copy.duration(), p.duration());
    ASSERT_EQ(copy.segments().size(), p.segments().size());
    EXPECT_EQ(copy.at(12.3).q, p.at(12.3).q);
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
