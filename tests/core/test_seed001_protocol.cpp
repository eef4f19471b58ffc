// All four seed-001 controllers track the seed-000 protocol on the exoskeleton for
// subject s2 with the gains in resources/config/*-exo.yaml.
#include <string>

#include <gtest/gtest.h>

#include "core/config/controller_factory.h"
#include "core/metrics/tracking_metrics.h"
#include "core/sim/closed_loop.h"

namespace exo {
namespace {

class Seed001Protocol : public ::testing::TestWithParam<const char*> {};

TEST_P(Seed001Protocol, TracksSubjectTwoWithTheShippedGains) {
    const std::string kind = GetParam();
    const RunConfig config =
        loadRunConfig(std::string(EXOREHAB_RESOURCE_DIR) + "/config/" + kind + "-exo.yaml");
    ASSERT_EQ(config.controller_kind, kind);
    PlantChoice plant;
    plant.params = config.plant;
    plant.subject = parseSubject("s2");
    auto controller = makeController(config, plant);
    Simulator sim(plant, 0.001, 1);
    TrackingMetrics metrics(0.001, 0.2, sim.torqueLimits());
    StepObserver* observers[] = {&metrics};
    runClosedLoop(sim, *controller, paperProtocol(), 40.0, observers);
    const TrackingSummary s = metrics.summary();
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_LE(s.rms_error_after_settle[j], 0.02) << kind << " joint " << j + 1;
        EXPECT_LE(s.peak_abs_u[j], sim.torqueLimits()[j] + 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(FourControllers, Seed001Protocol,
                         ::testing::Values("berghuis", "berghuis-known", "slotine-li", "pd"));

}  // namespace
}  // namespace exo
