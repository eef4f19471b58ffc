// Every session starts where the arm is: through the service, as `simulate` and the GUI run
// it, the approach replaces seed 000's 18-degree step.
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "service_test_support.h"
#include "services/session/session_backend.h"

namespace exo {
namespace {

constexpr double kDegree = M_PI / 180.0;

double peakErrorOverTheWholeSession(const test::CollectingListener& l, int joint) {
    double peak = 0.0;
    for (const TelemetrySample& s : l.samples) {
        peak = std::max(peak, std::fabs(s.q_des[joint] - s.q[joint]));
    }
    return peak;
}

TEST(SessionApproach, IsOnByDefault) {
    services::RunRequest request;
    request.duration = 1.0;
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    const services::SessionReport r = test::simulate(run, *controller);
    EXPECT_GT(r.loop.approach_time, 1.0);
    const nlohmann::json j = r.toJson(run, {}, *controller);
    EXPECT_TRUE(j["approach"]["used"].get<bool>());
}

double peakSpeed(const test::CollectingListener& l, int joint) {
    double peak = 0.0;
    for (const TelemetrySample& s : l.samples) peak = std::max(peak, std::fabs(s.dq[joint]));
    return peak;
}

struct ApproachRun {
    services::SessionReport report;
    test::CollectingListener listener;
};

ApproachRun runFromRest(const char* subject, const std::vector<std::uint8_t>& weights = {}) {
    const services::ResolvedRun run = test::resolve(subject, 40.0, true);
    auto controller = makeController(run.config, run.plant);
    if (!weights.empty()) controller->loadLearnedState(weights);
    ApproachRun out;
    out.report = test::simulate(run, *controller, {}, &out.listener);
    EXPECT_EQ(out.report.loop.final_state, SessionState::Completed) << out.report.end_reason;
    return out;
}

// From rest at (0, 45 deg), the paper's exercise asked (18, 27 deg) at once: 18 degrees of
// error on both joints and 2.5 rad/s on the elbow. With the approach, the exoskeleton alone and
// every warm start stay within 5 degrees over the whole session.
// verifies: RC-25
TEST(SessionApproach, FromRestTheExoAndAWarmStartStayWithinFiveDegrees) {
    const ApproachRun exo = runFromRest("exo");
    EXPECT_EQ(exo.listener.samples.front().state, SessionState::Approaching);
    EXPECT_EQ(exo.report.summary.steps, 40000);  // the exercise's figures: 40 s of it
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LT(peakErrorOverTheWholeSession(exo.listener, j), 5.0 * kDegree) << "joint " << j;
    }
    const services::ResolvedRun first = test::resolve("s2", 40.0, true);
    auto learner = makeController(first.config, first.plant);
    test::simulate(first, *learner);
    const ApproachRun warm = runFromRest("s2", learner->saveLearnedState());
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LT(peakErrorOverTheWholeSession(warm.listener, j), 5.0 * kDegree) << "joint " << j;
    }
}

// A cold NN-ITSM (all weights zero, adaptation frozen while ||s|| < delta) gives no torque
// at first: a subject's forearm sags under gravity for about half a second before the
// controller holds it. Nothing was asked of it: it is slower and smaller than the step start's.
TEST(SessionApproach, AColdStartWithASubjectSagsButIsNeverAskedToStep) {
    const ApproachRun cold = runFromRest("s2");
    EXPECT_LT(peakErrorOverTheWholeSession(cold.listener, 0), 5.0 * kDegree);
    // 15.7 degrees measured here against the step start's 18; the sag's speed, 2.3 rad/s,
    // is the controller's, not the trajectory's (see the note).
    EXPECT_LT(peakErrorOverTheWholeSession(cold.listener, 1), 17.0 * kDegree);
    EXPECT_LT(peakSpeed(cold.listener, 1), 2.5);  // below the velocity limit: it completes
}

TEST(SessionApproach, TheStepStartStaysForThePaper) {
    const services::ResolvedRun run = test::resolve("s2", 3.0, false);
    auto controller = makeController(run.config, run.plant);
    test::CollectingListener listener;
    const services::SessionReport r = test::simulate(run, *controller, {}, &listener);
    EXPECT_EQ(r.loop.approach_time, 0.0);
    EXPECT_EQ(listener.samples.front().t, 0.0);
    // Seed 000's transient: the 18-degree error at the start.
    EXPECT_GT(peakErrorOverTheWholeSession(listener, 0), 17.0 * kDegree);
}

// 120 kg, 1.96 m with velocity noise: the step start took the elbow to 143 deg/s within
// 85 ms and the supervisor stopped it. Started where the arm is, it tracks.
TEST(SessionApproach, AHeavyTallSubjectCompletes) {
    services::RunRequest request;
    request.subject = "120:1.96";
    request.velocity_noise = 0.01;
    request.seed = 5;
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    const services::SessionReport r = test::simulate(run, *controller);
    ASSERT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LT(r.summary.rms_error_after_settle[j], 0.01) << "joint " << j + 1;
    }
}

// verifies: RC-13
TEST(SessionTiming, TheControlGapMustBeBelowTheDrivesHeartbeatTimeout) {
    SafetyLimits safety;
    hal::DriveConfig drives;  // 10 ms master heartbeat, 50 ms timeout
    safety.max_control_gap = 0.039;
    EXPECT_NO_THROW(services::requireGapBelowDriveTimeout(safety, "can-emulated", drives));
    safety.max_control_gap = 0.040;
    try {
        services::requireGapBelowDriveTimeout(safety, "can:can0", drives);
        FAIL() << "40 ms is not below 50 - 10 ms";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("safety.max_control_gap"), std::string::npos) << m;
        EXPECT_NE(m.find("master_heartbeat_timeout_ms"), std::string::npos) << m;
        EXPECT_NE(m.find("master_heartbeat_ms"), std::string::npos) << m;
    }
    EXPECT_NO_THROW(services::requireGapBelowDriveTimeout(safety, "sim", drives));
}

}  // namespace
}  // namespace exo
