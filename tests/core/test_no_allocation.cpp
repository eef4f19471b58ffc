// Proves that a control step and a simulator step never touch the heap: the global
// operator new is replaced by one that counts while counting is on.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "core/control/nn_itsm_controller.h"
#include "core/sim/simulator.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
    if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace exo {

TEST(NoAllocation, ControllerAndSimulatorStepsAllocateNothing) {
    NnItsmParams params;
    params.hidden = {16, 16, 16, 16};  // the largest nets allowed
    NnItsmController controller(params);
    Simulator sim(PlantParams{}, parseSubject("s2"), 0.001, 1);
    const Exercise exercise = paperProtocol();
    sim.reset(startPosition(exercise), Vec2::Zero());
    g_allocations = 0;
    g_counting = true;
    bool adapted = false;
    for (int k = 0; k < 2000; ++k) {
        const double t = k * 0.001;
        const Measurement m = sim.measure();
        const ControlOutput out = controller.step({t, m.q, m.dq, desiredAt(exercise, t)});
        adapted = adapted || out.s_norm >= params.delta;
        sim.step(out.u);
    }
    g_counting = false;
    EXPECT_TRUE(adapted) << "the RK4 adaptation path must have run";
    EXPECT_EQ(g_allocations.load(), 0);
}

TEST(NoAllocation, TheCounterSeesAnAllocation) {
    g_allocations = 0;
    g_counting = true;
    auto* p = new std::vector<double>(100);
    g_counting = false;
    delete p;
    EXPECT_GE(g_allocations.load(), 1);
}

}  // namespace exo
