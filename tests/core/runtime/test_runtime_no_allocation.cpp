// The session loop body allocates nothing (tests/support/allocation_counter).

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include "runtime_test_support.h"

namespace exo {

// verifies: RC-15
TEST(RuntimeNoAllocation, SessionCyclesAllocateNothing) {
    InjectionPlan plan;
    plan.items[0] = {6.0, Injection::Kind::NonFiniteTorque, -1};  // the abort path too
    plan.count = 1;
    test::SessionRig rig(test::defaultSessionParams(), 8.0, plan);
    rig.loop.prepare();
    test::resetAllocationCount();
    test::countAllocations(true);
    long cycles = 0;
    while (rig.loop.cycle()) {
        ++cycles;
        if (cycles == 2000) rig.commands.post(SessionCommand::Pause);  // posting does not allocate
        if (cycles == 4500) rig.commands.post(SessionCommand::Resume);
    }
    test::countAllocations(false);
    EXPECT_GT(cycles, 5000);
    EXPECT_EQ(rig.loop.result().final_state, SessionState::Aborted);
    EXPECT_EQ(test::allocationCount(), 0);
}

}  // namespace exo
