// The passive stretch assessment (issue 21) in the real-time step: its controller and its
// trajectory never touch the heap (tests/support/allocation_counter).
#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "core/config/controller_factory.h"
#include "core/exercise/assessment_protocol.h"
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
    const AssessmentProtocol protocol(AssessmentOptions{}, plant.params.limits, Vec2(2.5, 2.5));
    Simulator sim(plant, 0.001, 1);
    sim.reset(protocol.start(), Vec2::Zero());
    // Through the first stretches, transits and holds of both joints' bands.
    const int steps = static_cast<int>(protocol.duration() / 0.001);
    test::resetAllocationCount();
    test::countAllocations(true);
    for (int k = 0; k < steps; ++k) {
        const double t = k * 0.001;
        const Measurement m = sim.measure();
        sim.step(controller->step({t, m.q, m.dq, protocol.at(t)}).u);
    }
    test::countAllocations(false);
    EXPECT_EQ(test::allocationCount(), 0);
    EXPECT_GT(steps, 10000) << "the whole protocol, not a few cycles";
}

}  // namespace exo
