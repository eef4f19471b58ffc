#include <gtest/gtest.h>

#include <cmath>

#include "services/report/impedance_trend.h"
#include "services/report/minimal_detectable_change.h"

namespace exo::report {
namespace {

TEST(MinimalDetectableChange, OneDayOfRepeatsGivesTheirSampleDeviation) {
    // 3.0, 3.2, 3.4: mean 3.2, squares 0.08, two degrees of freedom: SD 0.2.
    const auto m = minimalDetectableChange({{3.0, 3.2, 3.4}});
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->sem, 0.2, 1e-12);
    EXPECT_NEAR(m->mdc95, 1.96 * std::sqrt(2.0) * 0.2, 1e-12);
    EXPECT_EQ(m->days, 1);
    EXPECT_EQ(m->measurements, 3);
}

TEST(MinimalDetectableChange, DaysArePooledAndSingleMeasurementsLeftOut) {
    // Day 1: 1, 3 (squares 2, 1 df); day 2: 10, 10, 13 (squares 6, 2 df); day 3: one value.
    const auto m = minimalDetectableChange({{1.0, 3.0}, {10.0, 10.0, 13.0}, {99.0}});
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->sem, std::sqrt(8.0 / 3.0), 1e-12);
    EXPECT_EQ(m->days, 2);
    EXPECT_EQ(m->measurements, 5);
    EXPECT_FALSE(minimalDetectableChange({{1.0}, {2.0}}).has_value());
    EXPECT_FALSE(minimalDetectableChange({}).has_value());
}

db::ImpedanceHistoryEntry entry(std::int64_t id, const std::string& at, bool assessment, double k,
                                bool elbow_fitted = true) {
    db::ImpedanceHistoryEntry e;
    e.session_id = id;
    e.started_at = at;
    e.kind = assessment ? db::SessionKind::Assessment : db::SessionKind::Exercise;
    e.impedance.session_id = id;
    e.impedance.from_assessment = assessment;
    for (auto& j : e.impedance.joints) {
        j.fitted = true;
        j.stiffness = {k, k - 0.3, k + 0.3};
        j.damping = {k / 10, k / 10 - 0.01, k / 10 + 0.01};
        j.reflex_gain = {2 * k, 2 * k - 1, 2 * k + 1};
    }
    if (!elbow_fitted) {
        e.impedance.joints[1] = {};
        e.impedance.joints[1].reason = {db::NotFittedCode::TooShort, 1, 4.0, 10.0};
        e.impedance.joints[1].why_not = "too short";
    }
    return e;
}

TEST(ImpedanceTrend, TheMdcComesFromTheSameDaysAssessmentsOnly) {
    const auto trend = impedanceTrend({
        entry(1, "2026-12-01T09:00:00.000Z", true, 3.0),
        entry(2, "2026-12-01T09:20:00.000Z", true, 3.2),
        entry(3, "2026-12-01T09:40:00.000Z", true, 3.4),
        entry(4, "2026-12-01T11:00:00.000Z", false, 9.0),  // ordinary: not in the MDC
        entry(5, "2026-12-09T09:00:00.000Z", true, 4.0, false),
    });
    ASSERT_EQ(trend.sessions.size(), 5u);
    EXPECT_EQ(trend.assessments, 4);
    EXPECT_EQ(trend.sessions[4].day, "2026-12-09");
    const QuantityTrend& k = trend.joints[0].of(ImpedanceQuantity::Stiffness);
    ASSERT_EQ(k.points.size(), 5u);
    EXPECT_EQ(k.points[3].session, 3);
    EXPECT_FALSE(k.points[3].from_assessment);
    EXPECT_EQ(k.points[1].figure.ci_high, 3.5);
    ASSERT_TRUE(k.mdc.has_value());
    EXPECT_NEAR(k.mdc->sem, 0.2, 1e-12);
    EXPECT_EQ(k.mdc->measurements, 3);
    ASSERT_TRUE(k.baseline.has_value());
    EXPECT_NEAR(*k.baseline, 3.2, 1e-12);
    const QuantityTrend& r = trend.joints[0].of(ImpedanceQuantity::ReflexGain);
    EXPECT_NEAR(r.mdc->sem, 0.4, 1e-12);
    // The elbow's last fit failed: it is counted with its reason, not plotted.
    const JointTrend& elbow = trend.joints[1];
    EXPECT_EQ(elbow.of(ImpedanceQuantity::Damping).points.size(), 4u);
    EXPECT_EQ(elbow.not_fitted, 1);
    ASSERT_TRUE(elbow.last_not_fitted.has_value());
    EXPECT_EQ(elbow.last_not_fitted->reason.code, db::NotFittedCode::TooShort);
    EXPECT_EQ(elbow.last_not_fitted->reason.measured, 4.0);
    EXPECT_EQ(elbow.last_not_fitted->why_not, "too short");
}

// verifies: RC-42
TEST(ImpedanceTrend, NoMdcBeforeADayWithTwoAssessments) {
    const auto trend = impedanceTrend({
        entry(1, "2026-12-01T09:00:00.000Z", true, 3.0),
        entry(2, "2026-12-02T09:00:00.000Z", true, 3.2),
        entry(3, "2026-12-02T10:00:00.000Z", false, 3.3),
    });
    const QuantityTrend& k = trend.joints[1].of(ImpedanceQuantity::Stiffness);
    EXPECT_FALSE(k.mdc.has_value());
    ASSERT_TRUE(k.baseline.has_value());  // the first assessment day's value
    EXPECT_EQ(*k.baseline, 3.0);
    EXPECT_TRUE(impedanceTrend({}).empty());
}

}  // namespace
}  // namespace exo::report
