// Inside the VM on vcan0: SocketCanBus::send() and receive() allocate nothing, on every
// path the kernel can take them down (data, error frames, deadline expiry, bus-off).
// The guest binary links tests/support/allocation_counter to count allocations.
#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

#include <ctime>

#include "hal/can/socket_can_bus.h"

namespace exo::hal {
namespace {

double monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// verifies: RC-15
TEST(GuestSocketCanRealtime, SendAndReceiveDoNotAllocate) {
    SocketCanBus a("vcan0");
    SocketCanBus b("vcan0");
    CanFrame frame;
    frame.id = 0x181;
    frame.dlc = 8;
    CanFrame error;
    error.error = true;
    error.dlc = 8;
    CanFrame got;
    test::countAllocations(true);
    const long before = test::allocationCount();
    for (int i = 0; i < 500; ++i) {
        ASSERT_EQ(a.send(frame), CanStatus::Ok);
        ASSERT_EQ(b.receive(got, monotonicNow() + 1.0), CanStatus::Ok);
    }
    EXPECT_EQ(b.receive(got, monotonicNow() + 0.002), CanStatus::WouldBlock);
    error.id = 0x004;  // controller problem
    ASSERT_EQ(a.send(error), CanStatus::Ok);
    EXPECT_EQ(b.receive(got, monotonicNow() + 1.0), CanStatus::Ok);
    error.id = 0x040;  // bus-off
    ASSERT_EQ(a.send(error), CanStatus::Ok);
    EXPECT_EQ(b.receive(got, monotonicNow() + 1.0), CanStatus::BusOff);
    EXPECT_EQ(b.send(frame), CanStatus::BusOff);
    EXPECT_EQ(test::allocationCount() - before, 0);
}

}  // namespace
}  // namespace exo::hal
