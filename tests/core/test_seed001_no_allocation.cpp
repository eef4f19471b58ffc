// The seed-001 controllers' steps never touch the heap (tests/support/allocation_counter).

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "core/config/controller_factory.h"
#include "core/exercise/line_trajectory.h"
#include "core/sim/simulator.h"

namespace exo {

class Seed001NoAllocation : public ::testing::TestWithParam<const char*> {};

// verifies: RC-15
TEST_P(Seed001NoAllocation, ControllerAndPlantStepsAllocateNothing) {
    for (PlantKind kind : {PlantKind::Exo, PlantKind::PayloadArm}) {
        RunConfig config;
        config.controller_kind = GetParam();
        PlantChoice plant;
        plant.kind = kind;
        plant.subject = parseSubject("s2");
        plant.params.sensor.velocity_noise_sigma = 0.05;
        auto controller = makeController(config, plant);
        Simulator sim(plant, 0.001, 1);
        const Exercise exercise = paperProtocol();
        const ExerciseTrajectory on_exercise(exercise);
        const LineTrajectory line;
        const Trajectory& trajectory = kind == PlantKind::PayloadArm
                                           ? static_cast<const Trajectory&>(line)
                                           : static_cast<const Trajectory&>(on_exercise);
        sim.reset(trajectory.start(), Vec2::Zero());
        test::resetAllocationCount();
        test::countAllocations(true);
        for (int k = 0; k < 2000; ++k) {
            const double t = k * 0.001;
            const Measurement m = sim.measure();
            sim.step(controller->step({t, m.q, m.dq, trajectory.at(t)}).u);
        }
        test::countAllocations(false);
        EXPECT_EQ(test::allocationCount(), 0) << plantKindName(kind);
    }
}

INSTANTIATE_TEST_SUITE_P(FourControllers, Seed001NoAllocation,
                         ::testing::Values("berghuis", "berghuis-known", "slotine-li", "pd"));

TEST(Seed001NoAllocation, TheCounterSeesAnAllocation) {
    test::resetAllocationCount();
    test::countAllocations(true);
    auto* p = new std::vector<double>(100);
    test::countAllocations(false);
    delete p;
    EXPECT_GE(test::allocationCount(), 1);
}

}  // namespace exo
