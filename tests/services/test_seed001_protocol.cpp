// All four seed-001 controllers track the seed-000 protocol on the exoskeleton for
// subject s2 with the gains in resources/config/*-exo.yaml.
#include <string>

#include <gtest/gtest.h>

#include "service_test_support.h"

namespace exo {
namespace {

class Seed001Protocol : public ::testing::TestWithParam<const char*> {};

TEST_P(Seed001Protocol, TracksSubjectTwoWithTheShippedGains) {
    const std::string kind = GetParam();
    services::RunRequest request;
    request.subject = "s2";
    request.config_path = std::string(EXOREHAB_RESOURCE_DIR) + "/config/" + kind + "-exo.yaml";
    request.approach = false;  // the step start the figures were measured from
    const services::ResolvedRun run = services::resolveRun(request);
    ASSERT_EQ(run.config.controller_kind, kind);
    auto controller = makeController(run.config, run.plant);
    const services::SessionReport r = test::simulate(run, *controller);
    EXPECT_EQ(r.loop.final_state, SessionState::Completed) << r.end_reason;
    const TrackingSummary& s = r.summary;
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LE(s.rms_error_after_settle[j], 0.02) << kind << " joint " << j + 1;
        EXPECT_LE(s.peak_abs_u[j], r.torque_limits[j] + 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(FourControllers, Seed001Protocol,
                         ::testing::Values("berghuis", "berghuis-known", "slotine-li", "pd"));

}  // namespace
}  // namespace exo
