// The assessment stops at the patient's end-feel (issue 30): simulated subjects 2, 5 and 10
// times as stiff as the test suite's spastic subject (its file's stiffness; the relaxed joint
// stays), and a 15 times stiffer elbow at rest at the rest posture, complete; the fit finds K and B
// within 10 % of the truth over the range covered and the range reached at the end-feel torque
// within 2 degrees of where the truth's spring reaches it; too stiff a joint gets its reason with
// the range reached and the torque there, never a failed session. The fast stretches never go past
// where the slow ones stopped.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "services/impedance/not_fitted_text.h"
#include "tests/services/assessment_test_support.h"

namespace exo {
namespace {

constexpr double kDeg = 0.017453292519943295;

SubjectSpec stiffer(double factor) {
    SubjectSpec s = test::issueSubject();
    s.label = fmt::format("{}x-stiff", factor);
    for (auto& joint : s.impedance) joint.stiffness *= factor;
    return s;
}

// Where the truth's spring reaches the end-feel torque, inside the stretched range.
std::pair<double, double> truthRange(const test::AssessmentRun& a, int j) {
    const JointImpedanceTruth t = a.truth(j);
    const double torque = a.run.assessment->end_feel_torque[j];
    const AssessmentProtocol p = services::assessmentProtocol(a.run);
    return {std::max(p.lowEnd(j), t.rest_angle - torque / t.stiffness),
            std::min(p.highEnd(j), t.rest_angle + torque / t.stiffness)};
}

// The figures for the record (the issue asks for them): per joint the truth, the estimate
// with its 95 % interval, and the range reached at the end-feel torque against the truth's.
void printFigures(const test::AssessmentRun& a) {
    for (int j = 0; j < kJoints; ++j) {
        const services::JointImpedance& f = a.estimate.joints[j];
        const JointImpedanceTruth t = a.truth(j);
        const auto [low, high] = truthRange(a, j);
        std::string line = fmt::format("[figures] {} {}: truth K {:.2f} B {:.3f}; ",
                                       a.run.subject.label, kJointNames[j], t.stiffness, t.damping);
        if (f.fitted) {
            line += fmt::format("K {:.2f} [{:.2f}, {:.2f}] B {:.3f} [{:.3f}, {:.3f}]; ",
                                f.stiffness.value, f.stiffness.ci_low, f.stiffness.ci_high,
                                f.damping.value, f.damping.ci_low, f.damping.ci_high);
        } else {
            line += "not fitted: " + services::notFittedText(f.why_not) + "; ";
        }
        if (f.range) {
            line += fmt::format("ROM at {:.1f} N m {:.1f} to {:.1f} deg (truth {:.1f} to {:.1f})",
                                a.run.assessment->end_feel_torque[j], f.range->low.angle / kDeg,
                                f.range->high.angle / kDeg, low / kDeg, high / kDeg);
        }
        std::printf("%s\n", line.c_str());
    }
}

void expectCompletedWithoutTrip(const test::AssessmentRun& a) {
    printFigures(a);
    EXPECT_EQ(a.report.status, db::SessionStatus::Completed) << a.report.end_reason;
    for (const auto& e : a.report.events)
        EXPECT_NE(e["code"], "torque_saturation") << a.run.subject.label;
}

void expectFastWithinSlow(const test::AssessmentRun& a) {
    const auto& segments = a.report.segments;
    for (int j = 0; j < kJoints; ++j) {
        double slow_low = 1e9, slow_high = -1e9;
        for (const AssessmentSegment& s : segments) {
            if (s.joint != j || (s.band != AssessmentBand::Slow && s.band != AssessmentBand::Fast))
                continue;
            double lo = 1e9, hi = -1e9;
            for (const TelemetrySample& x : a.samples) {
                if (x.exercise_time < s.start || x.exercise_time > s.end) continue;
                lo = std::min(lo, x.q_des[j]);
                hi = std::max(hi, x.q_des[j]);
            }
            if (s.band == AssessmentBand::Slow) {
                if (s.velocity > 0.0) slow_high = hi;
                if (s.velocity < 0.0) slow_low = lo;
            } else {
                EXPECT_LE(hi, slow_high + 1e-9) << kJointNames[j] << " fast at " << s.start;
                EXPECT_GE(lo, slow_low - 1e-9) << kJointNames[j] << " fast at " << s.start;
            }
        }
    }
}

TEST(EndFeelAssessment, TwiceAndFiveTimesTheSpasticSubjectFitKAndBAndTheRangeAtTheTorque) {
    for (const double factor : {2.0, 5.0}) {
        const test::AssessmentRun a = test::runAssessment(stiffer(factor), 1, 0.01);
        expectCompletedWithoutTrip(a);
        expectFastWithinSlow(a);
        for (int j = 0; j < kJoints; ++j) {
            const services::JointImpedance& f = a.estimate.joints[j];
            const JointImpedanceTruth t = a.truth(j);
            const std::string what = fmt::format("{}x {}", factor, kJointNames[j]);
            ASSERT_TRUE(f.fitted) << what << ": " << services::notFittedText(f.why_not);
            EXPECT_NEAR(f.stiffness.value, t.stiffness, 0.10 * t.stiffness) << what;
            EXPECT_NEAR(f.damping.value, t.damping, 0.10 * t.damping) << what;
            ASSERT_TRUE(f.range.has_value()) << what;
            const auto [low, high] = truthRange(a, j);
            EXPECT_NEAR(f.range->low.angle, low, 2.0 * kDeg) << what;
            EXPECT_NEAR(f.range->high.angle, high, 2.0 * kDeg) << what;
            // Each end says why it stopped there: the end-feel, or the edge of the range.
            const AssessmentProtocol p = services::assessmentProtocol(a.run);
            EXPECT_EQ(f.range->high.ended_by == StretchEnd::Plan, high >= p.highEnd(j)) << what;
            EXPECT_EQ(f.range->low.ended_by == StretchEnd::Plan, low <= p.lowEnd(j)) << what;
        }
    }
}

// Per joint: fitted (K within 10 %) where the range reached allows, else too stiff, with the
// range reached and the resistance there; the session itself completes either way.
void expectFitOrReason(const test::AssessmentRun& a, int& fitted, int& too_stiff) {
    expectCompletedWithoutTrip(a);
    for (int j = 0; j < kJoints; ++j) {
        const services::JointImpedance& f = a.estimate.joints[j];
        ASSERT_TRUE(f.range.has_value()) << kJointNames[j];
        if (f.fitted) {
            ++fitted;
            const JointImpedanceTruth t = a.truth(j);
            EXPECT_NEAR(f.stiffness.value, t.stiffness, 0.10 * t.stiffness) << kJointNames[j];
            continue;
        }
        ++too_stiff;
        EXPECT_EQ(f.why_not.code, db::NotFittedCode::TooStiff)
            << kJointNames[j] << ": " << services::notFittedText(f.why_not);
        EXPECT_NEAR(f.why_not.measured, f.range->range(), 1e-12);
        EXPECT_LT(f.why_not.measured, f.why_not.needed);
        EXPECT_GT(f.why_not.torque, 0.5 * a.run.assessment->end_feel_torque[j]);
        const std::string text = services::notFittedText(f.why_not);
        EXPECT_EQ(text.rfind("too stiff to stretch far enough", 0), 0u) << text;
    }
}

// At 10 times both joints still move far enough for a fit from the rest posture; an elbow 15
// times as stiff whose own rest angle is the rest posture's (45 degrees) reaches its end-feel
// torque within less than a fit needs (+-8 N m of its 98.7 N m/rad spring: 9.3 degrees).
TEST(EndFeelAssessment, TenTimesGivesAFitWhereTheRangeAllowsAndTheReasonWhereItDoesNot) {
    int fitted = 0, too_stiff = 0;
    expectFitOrReason(test::runAssessment(stiffer(10.0), 1, 0.01), fitted, too_stiff);
    EXPECT_EQ(fitted, 2);
    SubjectSpec at_rest = stiffer(15.0);
    const double relaxed = PlantParams{}.passive[1].stiffness;  // its rest angle is 0
    const double file = at_rest.impedance[1].stiffness;
    at_rest.impedance[1].rest_angle = kAssessmentRestElbow * (relaxed + file) / file;
    fitted = too_stiff = 0;
    expectFitOrReason(test::runAssessment(at_rest, 1, 0.01), fitted, too_stiff);
    EXPECT_EQ(fitted, 1);
    EXPECT_EQ(too_stiff, 1);
}

}  // namespace
}  // namespace exo
