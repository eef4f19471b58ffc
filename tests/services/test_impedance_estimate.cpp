// The patient's joint impedance from an assessment (issue 21), checked against the simulated
// truth. The 20-seed coverage of the intervals is exorehab_assess_study's (tests/bench): here a
// few seeds of a shortened protocol, so that the test stays short on a loaded machine.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "services/impedance/not_fitted_text.h"
#include "tests/services/assessment_test_support.h"

namespace exo {
namespace {

// Two repeats, short holds: about 60 s of session (the stretches stop at the end-feel).
AssessmentOptions shortProtocol() {
    AssessmentOptions o;
    o.repeats = 2;
    o.hold_s = 0.5;
    return o;
}

void expectNearTruth(const test::AssessmentRun& a, int j) {
    const services::JointImpedance& f = a.estimate.joints[j];
    const JointImpedanceTruth t = a.truth(j);
    ASSERT_TRUE(f.fitted) << services::notFittedText(f.why_not);
    EXPECT_NEAR(f.stiffness.value, t.stiffness, 0.10 * t.stiffness) << kJointNames[j];
    EXPECT_NEAR(f.damping.value, t.damping, 0.10 * t.damping) << kJointNames[j];
    EXPECT_LT(f.stiffness.ci_low, f.stiffness.ci_high);
    EXPECT_GT(f.r2, 0.9) << kJointNames[j];
    EXPECT_FALSE(f.single_speed_band);
    if (t.reflex_gain > 0.0) {
        EXPECT_NEAR(f.reflex_gain.value, t.reflex_gain, 0.20 * t.reflex_gain) << kJointNames[j];
        EXPECT_NEAR(f.reflex_threshold.value, t.reflex_threshold, 0.1) << kJointNames[j];
    }
}

TEST(ImpedanceEstimate, FindsTheSimulatedSubjectsFiguresWithVelocityNoise) {
    for (const std::uint64_t seed : {1u, 2u}) {
        const test::AssessmentRun a =
            test::runAssessment(test::issueSubject(), seed, 0.01, "sim", shortProtocol());
        ASSERT_FALSE(a.report.aborted()) << a.report.end_reason;
        EXPECT_TRUE(a.estimate.from_assessment);
        for (int j = 0; j < kJoints; ++j) expectNearTruth(a, j);
        // The elbow's reflex is significant, and its catch angle lies in the stretched range.
        const auto& elbow = a.estimate.joints[1];
        EXPECT_GT(elbow.reflex_gain.ci_low, 0.0);
        ASSERT_TRUE(elbow.catch_angle.has_value());
        const AssessmentProtocol p = services::assessmentProtocol(a.run);
        EXPECT_GT(*elbow.catch_angle, p.lowEnd(1));
        EXPECT_LT(*elbow.catch_angle, p.highEnd(1));
    }
}

TEST(ImpedanceEstimate, ZeroReflexGetsAnIntervalContainingZero) {
    const test::AssessmentRun a =
        test::runAssessment(parseSubject("s2"), 3, 0.01, "sim", shortProtocol());
    for (int j = 0; j < kJoints; ++j) {
        const auto& f = a.estimate.joints[j];
        ASSERT_TRUE(f.fitted) << services::notFittedText(f.why_not);
        EXPECT_LE(f.reflex_gain.ci_low, 0.0) << kJointNames[j];
        EXPECT_GE(f.reflex_gain.ci_high, 0.0) << kJointNames[j];
        EXPECT_FALSE(f.catch_angle.has_value());
        // No reflex, no threshold: said so, its interval the range searched.
        EXPECT_FALSE(f.threshold_identified) << kJointNames[j];
        EXPECT_LT(f.reflex_threshold.ci_low, f.reflex_threshold.ci_high) << kJointNames[j];
        expectNearTruth(a, j);
    }
}

TEST(ImpedanceEstimate, RecordedMotionStaysInsideTheRangeAndBelowTheVelocityLimit) {
    const test::AssessmentRun a =
        test::runAssessment(test::issueSubject(), 4, 0.01, "sim", shortProtocol());
    const auto& range = a.run.range_of_motion;
    const double velocity_limit = a.run.config_file.session.safety.velocity_limit.minCoeff();
    std::size_t running = 0;
    for (const TelemetrySample& s : a.samples) {
        for (int j = 0; j < kJoints; ++j) {
            ASSERT_GE(s.q[j], range[j].position_min) << "t " << s.t;
            ASSERT_LE(s.q[j], range[j].position_max) << "t " << s.t;
            ASSERT_LT(std::fabs(s.dq[j]), velocity_limit) << "t " << s.t;
        }
        running += s.state == SessionState::Running;
    }
    // The whole protocol ran (as it planned itself from where the stretches stopped).
    EXPECT_GT(static_cast<double>(running), 0.95 * a.report.planned / a.run.config.period);
    EXPECT_EQ(a.report.status, db::SessionStatus::Completed);
}

TEST(ImpedanceEstimate, SameOnTheCanEmulatorFromTheMeasuredCurrent) {
    const test::AssessmentRun a =
        test::runAssessment(test::issueSubject(), 5, 0.01, "can-emulated", shortProtocol());
    ASSERT_FALSE(a.report.aborted()) << a.report.end_reason;
    for (int j = 0; j < kJoints; ++j) expectNearTruth(a, j);
}

// An ordinary session of `duration` s of the paper's exercise (both joints, one speed band).
test::AssessmentRun ordinarySession(double duration, double amplitude_scale = 1.0) {
    services::RunRequest request;
    request.subject = "s1";
    request.duration = duration;
    test::AssessmentRun a{services::resolveRun(request), {}, {}, {}, {}};
    for (auto& joint : a.run.exercise.joints) joint.B *= amplitude_scale;
    a.run.config.controller_kind = "pd";
    auto controller = makeController(a.run.config, a.run.plant);
    services::SessionOptions options;
    options.command = "test";
    services::SessionControl control;
    services::LogCollector log;
    a.report = services::runSession(a.run, *controller, options, control, &log);
    a.estimate = services::estimateRun(a.run, log.log());
    return a;
}

TEST(ImpedanceEstimate, OrdinarySessionIsFittedWithOneSpeedBandSaid) {
    const test::AssessmentRun a = ordinarySession(40.0);
    EXPECT_FALSE(a.estimate.from_assessment);
    for (int j = 0; j < kJoints; ++j) {
        const auto& f = a.estimate.joints[j];
        ASSERT_TRUE(f.fitted) << services::notFittedText(f.why_not);
        EXPECT_TRUE(f.single_speed_band);
        const JointImpedanceTruth t = a.truth(j);
        EXPECT_LE(f.stiffness.ci_low, t.stiffness * 1.1) << kJointNames[j];
        EXPECT_GE(f.stiffness.ci_high, t.stiffness * 0.9) << kJointNames[j];
    }
}

// verifies: RC-42
TEST(ImpedanceEstimate, TooShortOrTooSlowSaysSoWithItsFiguresInsteadOfANumber) {
    const test::AssessmentRun short_run = ordinarySession(5.0);
    const services::EstimateOptions defaults;
    for (int j = 0; j < kJoints; ++j) {
        const auto& f = short_run.estimate.joints[j];
        EXPECT_FALSE(f.fitted);
        EXPECT_EQ(f.why_not.code, db::NotFittedCode::TooShort) << kJointNames[j];
        EXPECT_EQ(f.why_not.joint, j);
        // 5 s of exercise: some but less than 5 s of it faster than the minimum speed.
        EXPECT_GT(f.why_not.measured, 0.0) << kJointNames[j];
        EXPECT_LE(f.why_not.measured, 5.0) << kJointNames[j];
        EXPECT_EQ(f.why_not.needed, defaults.min_motion_s);
        const std::string text = services::notFittedText(f.why_not);
        EXPECT_EQ(text.rfind("too short", 0), 0u) << text;
        EXPECT_NE(text.find(kJointNames[j]), std::string::npos) << text;
        EXPECT_NE(text.find(fmt::format("{:.1f} s", f.why_not.measured)), std::string::npos)
            << text;
    }
    const test::AssessmentRun slow_run = ordinarySession(20.0, 0.05);  // 0.016 rad of motion
    for (int j = 0; j < kJoints; ++j) {
        const auto& f = slow_run.estimate.joints[j];
        EXPECT_FALSE(f.fitted);
        EXPECT_EQ(f.why_not.code, db::NotFittedCode::TooSlow) << kJointNames[j];
        EXPECT_GT(f.why_not.measured, 0.0);
        EXPECT_LE(f.why_not.measured, defaults.min_speed);
        EXPECT_EQ(f.why_not.needed, defaults.min_speed);
        EXPECT_EQ(services::notFittedText(f.why_not).rfind("too slow", 0), 0u);
    }
    const nlohmann::json json = services::impedanceJson(slow_run.estimate);
    const auto& elbow = slow_run.estimate.joints[1].why_not;
    EXPECT_FALSE(json["elbow"]["fitted"].get<bool>());
    EXPECT_EQ(json["elbow"]["why_not"], services::notFittedText(elbow));
    EXPECT_EQ(json["elbow"]["why_not_code"], "too_slow");
    EXPECT_EQ(json["elbow"]["why_not_measured"].get<double>(), elbow.measured);
    EXPECT_EQ(json["elbow"]["why_not_needed"].get<double>(), elbow.needed);
}

TEST(ImpedanceEstimate, EachReasonHasItsEnglishWordsAndKey) {
    using db::NotFittedCode;
    EXPECT_EQ(services::notFittedText({NotFittedCode::TooSlow, 1, 0.031, 0.05}),
              "too slow: the elbow never moved faster than 0.031 rad/s (a fit needs more than "
              "0.05 rad/s)");
    EXPECT_EQ(services::notFittedText({NotFittedCode::TooShort, 0, 4.04, 10}),
              "too short: the shoulder moved for 4.0 s (a fit needs at least 10 s of motion)");
    EXPECT_EQ(services::notFittedText({NotFittedCode::TooSmallRange, 1, 0.1234, 0.2}),
              "too small a range: the elbow moved through 0.123 rad (a fit needs at least 0.2 "
              "rad)");
    EXPECT_EQ(services::notFittedText({NotFittedCode::NoSamples, 0}),
              "no samples of the shoulder while the session ran");
    EXPECT_EQ(services::notFittedText({NotFittedCode::NoResult, 0}), "the fit gave no result");
    EXPECT_EQ(services::notFittedText({NotFittedCode::None, 0}), "");
    EXPECT_EQ(db::toKey(NotFittedCode::TooSmallRange), "too_small_range");
    // A joint left unfitted without a reason is "no result", in the JSON as in the database.
    services::ImpedanceEstimate e;
    e.joints[0].fitted = true;
    const nlohmann::json j = services::impedanceJson(e);
    EXPECT_EQ(j["elbow"]["why_not_code"], "no_result");
    EXPECT_TRUE(j["elbow"]["why_not_measured"].is_null());
    EXPECT_TRUE(j["shoulder"]["why_not_code"].is_null());
    EXPECT_EQ(j["shoulder"]["why_not"], "");
}

TEST(ImpedanceEstimate, JsonHasTheIssuesKeysInSiUnits) {
    services::ImpedanceEstimate e;
    e.joints[1].fitted = true;
    e.joints[1].stiffness = {14.7, 14.1, 15.3};
    e.joints[1].catch_angle = 1.1;
    const nlohmann::json j = services::impedanceJson(e);
    for (const char* joint : {"shoulder", "elbow"}) {
        for (const char* key :
             {"stiffness", "damping", "rest_angle", "reflex_gain", "reflex_threshold"}) {
            ASSERT_TRUE(j[joint].contains(key)) << joint << "." << key;
            EXPECT_TRUE(j[joint][key].contains("value"));
            EXPECT_TRUE(j[joint][key].contains("ci_low"));
            EXPECT_TRUE(j[joint][key].contains("ci_high"));
        }
        EXPECT_TRUE(j[joint].contains("r2"));
    }
    EXPECT_EQ(j["elbow"]["stiffness"]["ci_high"], 15.3);
    EXPECT_EQ(j["elbow"]["catch_angle"], 1.1);
    EXPECT_TRUE(j["shoulder"]["catch_angle"].is_null());
    EXPECT_EQ(j["elbow"]["reflex_threshold"]["identified"], false);
}

TEST(ImpedanceEstimate, RefusesBadOptions) {
    services::EstimateOptions o;
    o.decimation = 0;
    EXPECT_THROW(o.validate(), std::invalid_argument);
    o = {};
    o.filter_half_window = 1;
    EXPECT_THROW(o.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace exo
