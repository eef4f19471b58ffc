// Proves that a control step and a simulator step never touch the heap
// (tests/support/allocation_counter counts every operator new while counting is on).

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "core/control/nn_itsm_controller.h"
#include "core/sim/simulator.h"

namespace exo {

// verifies: RC-15
TEST(NoAllocation, ControllerAndSimulatorStepsAllocateNothing) {
    NnItsmParams params;
    params.hidden = {16, 16, 16, 16};  // the largest nets allowed
    NnItsmController controller(params);
    Simulator sim(PlantParams{}, parseSubject("s2"), 0.001, 1);
    const Exercise exercise = paperProtocol();
    sim.reset(startPosition(exercise), Vec2::Zero());
    test::resetAllocationCount();
    test::countAllocations(true);
    bool adapted = false;
    for (int k = 0; k < 2000; ++k) {
        const double t = k * 0.001;
        const Measurement m = sim.measure();
        const ControlOutput out = controller.step({t, m.q, m.dq, desiredAt(exercise, t)});
        adapted = adapted || out.s_norm >= params.delta;
        sim.step(out.u);
    }
    test::countAllocations(false);
    EXPECT_TRUE(adapted) << "the RK4 adaptation path must have run";
    EXPECT_EQ(test::allocationCount(), 0);
}

TEST(NoAllocation, TheCounterSeesAnAllocation) {
    test::resetAllocationCount();
    test::countAllocations(true);
    auto* p = new std::vector<double>(100);
    test::countAllocations(false);
    delete p;
    EXPECT_GE(test::allocationCount(), 1);
}

}  // namespace exo
