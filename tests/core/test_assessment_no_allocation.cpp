// The passive stretch assessment (issue 21) in the real-time step: its controller, its
// trajectory, its end-feel watch and the replanning when a stretch ends early never touch the
// heap (tests/support/allocation_counter).
#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "core/config/controller_factory.h"
#include "core/exercise/assessment_protocol.h"
#include "core/exercise/end_feel_watch.h"
#include "core/sim/simulator.h"

namespace exo {

// verifies: RC-15
TEST(AssessmentNoAllocation, ControllerTrajectoryAndPlantStepsAllocateNothing) {
    RunConfig config;
    config.controller_kind = "assessment-pd";
    PlantChoice plant;
    plant.subject = parseSubject("s2");
    plant.params.sensor.velocity_noise_sigma = 0.05;
    auto controller = makeController(config, plant);
    AssessmentProtocol protocol(AssessmentOptions{}, plant.params.limits, Vec2(2.5, 2.5));
    EndFeelLimits limits;
    limits.drive_limit = plant.params.torqueLimits();
    EndFeelWatch watch(EndFeelWatch::rigidArm(plant.params, plant.subject), limits, 0.001);
    protocol.watchEndFeel(&watch);
    const double planned = protocol.duration();
    Simulator sim(plant, 0.001, 1);
    sim.reset(protocol.start(), Vec2::Zero());
    // Through every stretch, hold and transit of both joints, each ended at the end-feel.
    Vec2 applied = Vec2::Zero();
    int steps = 0;
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; !protocol.finished() && k < 1'000'000; ++k, ++steps) {
        const double t = k * 0.001;
        const Measurement m = sim.measure();
        protocol.observe(m.q, m.dq, applied);
        applied = controller->step({t, m.q, m.dq, protocol.at(t)}).u;
        sim.step(applied);
    }
    test::countAllocations(false);
    EXPECT_EQ(test::allocationCount(), 0);
    EXPECT_TRUE(protocol.finished());
    EXPECT_LT(protocol.duration(), planned) << "no stretch ended early: nothing was replanned";
    EXPECT_GT(steps, 10000) << "the whole protocol, not a few cycles";
}

}  // namespace exo
