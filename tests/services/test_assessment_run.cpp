// An assessment as a run (issue 21): what resolving it gives, and what it refuses.
#include <gtest/gtest.h>

#include "core/config/controller_factory.h"
#include "core/config/yaml_fields.h"
#include "services/session/run_request.h"
#include "services/session/session_service.h"

namespace exo {
namespace {

services::RunRequest assessmentRequest() {
    services::RunRequest r;
    r.subject = "s1";
    r.assessment = AssessmentOptions{};
    return r;
}

TEST(AssessmentRun, ResolvesToTheProtocolWithItsController) {
    const services::ResolvedRun run = services::resolveRun(assessmentRequest());
    EXPECT_TRUE(run.isAssessment());
    EXPECT_STREQ(run.kind(), "assessment");
    EXPECT_EQ(run.config.controller_kind, "assessment-pd");
    const AssessmentProtocol protocol = services::assessmentProtocol(run);
    EXPECT_EQ(run.exercise.name, "assessment");
    EXPECT_DOUBLE_EQ(run.duration, protocol.duration());
    EXPECT_EQ(startPosition(run.exercise), protocol.start());
    EXPECT_EQ(makeController(run.config, run.plant)->kind(), "assessment-pd");
    const std::string snapshot = services::configSnapshot(run, {});
    EXPECT_NE(snapshot.find("assessment: {slow_velocity: "), std::string::npos) << snapshot;
    // An ordinary run is an exercise.
    services::RunRequest plain;
    EXPECT_STREQ(services::resolveRun(plain).kind(), "exercise");
    EXPECT_THROW(services::assessmentProtocol(services::resolveRun(plain)), std::logic_error);
}

TEST(AssessmentRun, NarrowedRangeNarrowsTheStretches) {
    services::RunRequest r = assessmentRequest();
    r.range_of_motion[1] = services::JointRange{0.5, 1.8};
    const AssessmentProtocol p = services::assessmentProtocol(services::resolveRun(r));
    EXPECT_DOUBLE_EQ(p.lowEnd(1), 0.6);
    EXPECT_DOUBLE_EQ(p.highEnd(1), 1.7);
}

TEST(AssessmentRun, RefusesAnotherControllerOrPlant) {
    services::RunRequest r = assessmentRequest();
    r.controller = "nn-itsm";
    try {
        services::resolveRun(r);
        FAIL() << "nn-itsm accepted for an assessment";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("fixed-gain controller assessment-pd"),
                  std::string::npos)
            << e.what();
    }
    r = assessmentRequest();
    r.plant = "payload-arm";
    EXPECT_THROW(services::resolveRun(r), std::invalid_argument);
}

TEST(AssessmentRun, ControllerGainsAreCheckedConfigKeys) {
    RunConfig config;
    applyRunConfig(YAML::Load("controller:\n  assessment-pd: {kp: [900, 1200], kd: [60, 70]}\n"),
                   "gains.yaml", config);
    EXPECT_EQ(config.assessment_pd.kp, Vec2(900.0, 1200.0));
    try {
        applyRunConfig(YAML::Load("controller:\n  assessment-pd: {kp: [900, -1]}\n"), "bad.yaml",
                       config);
        FAIL() << "a negative gain accepted";
    } catch (const ConfigError& e) {
        EXPECT_NE(
            std::string(e.what()).find("controller.assessment-pd.kp[1] must be in (0, 40000]"),
            std::string::npos)
            << e.what();
    }
    EXPECT_THROW(applyRunConfig(YAML::Load("controller:\n  assessment-pd: {kq: [1, 1]}\n"),
                                "typo.yaml", config),
                 ConfigError);
}

}  // namespace
}  // namespace exo
