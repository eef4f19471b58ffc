#include <gtest/gtest.h>

#include "hal/can/virtual_can_bus.h"

namespace exo::hal {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t first = 0) {
    CanFrame f;
    f.id = id;
    f.dlc = 1;
    f.data[0] = first;
    return f;
}

TEST(VirtualCanBus, DeliversEveryFrameToTheOtherEndpointsOnly) {
    VirtualCanNetwork net;
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    auto& c = net.addEndpoint();
    ASSERT_EQ(a.send(frame(0x181, 7)), CanStatus::Ok);
    CanFrame got;
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(got.id, 0x181u);
    EXPECT_EQ(got.data[0], 7);
    ASSERT_EQ(c.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(a.receive(got, 0.0), CanStatus::WouldBlock);
    EXPECT_EQ(a.counters().sent, 1u);
    EXPECT_EQ(b.counters().received, 1u);
}

TEST(VirtualCanBus, FiltersDropWhatTheyDoNotAccept) {
    VirtualCanNetwork net;
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    const CanFilter only_node_1{0x001, 0x07F};
    b.setFilters(&only_node_1, 1);
    a.send(frame(0x182));
    a.send(frame(0x181));
    CanFrame got;
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(got.id, 0x181u);
    EXPECT_EQ(b.receive(got, 0.0), CanStatus::WouldBlock);
    EXPECT_EQ(b.counters().dropped, 1u);
}

TEST(VirtualCanBus, BusOffFailsSendAndReceiveUntilCleared) {
    VirtualCanNetwork net;
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    net.setBusOff(true);
    CanFrame got;
    EXPECT_EQ(a.send(frame(0x80)), CanStatus::BusOff);
    EXPECT_EQ(b.receive(got, 0.0), CanStatus::BusOff);
    net.setBusOff(false);
    EXPECT_EQ(a.send(frame(0x80)), CanStatus::Ok);
    EXPECT_EQ(b.receive(got, 0.0), CanStatus::Ok);
}

TEST(VirtualCanBus, DropsTheNextMatchingFrames) {
    VirtualCanNetwork net;
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    net.dropFrames(0x180, 0x780, 2);  // any TPDO1
    a.send(frame(0x181, 1));
    a.send(frame(0x701, 2));
    a.send(frame(0x182, 3));
    a.send(frame(0x181, 4));
    CanFrame got;
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(got.data[0], 2);
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(got.data[0], 4);
    EXPECT_EQ(b.receive(got, 0.0), CanStatus::WouldBlock);
}

TEST(VirtualCanBus, DelaysAFrameBehindLaterTraffic) {
    VirtualCanNetwork net;
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    net.delayFrames(0x181, 0x7FF, 1, 2);
    a.send(frame(0x181, 1));
    a.send(frame(0x080, 2));
    a.send(frame(0x080, 3));
    a.send(frame(0x080, 4));
    std::vector<int> order;
    CanFrame got;
    while (b.receive(got, 0.0) == CanStatus::Ok) order.push_back(got.data[0]);
    EXPECT_EQ(order, (std::vector<int>{2, 3, 1, 4}));
}

// Responders see frames in the global order they were sent, across endpoints.
TEST(VirtualCanBus, PumpServesRespondersInGlobalOrder) {
    struct Recorder : CanResponder {
        VirtualCanEndpoint* bus = nullptr;
        std::vector<int>* log = nullptr;
        int tag = 0;
        bool serviceOneFrame() noexcept override {
            CanFrame f;
            if (bus->receive(f, 0.0) != CanStatus::Ok) return false;
            log->push_back(tag * 100 + f.data[0]);
            return true;
        }
    };
    VirtualCanNetwork net;
    auto& master = net.addEndpoint();
    std::vector<int> log;
    Recorder r1, r2;
    r1.bus = &net.addEndpoint();
    r2.bus = &net.addEndpoint();
    r1.log = r2.log = &log;
    r1.tag = 1;
    r2.tag = 2;
    net.attachResponder(*r1.bus, r1);
    net.attachResponder(*r2.bus, r2);
    master.send(frame(0x201, 1));
    master.send(frame(0x202, 2));
    CanFrame got;
    EXPECT_EQ(master.receive(got, 0.0), CanStatus::WouldBlock);  // pumps; nobody answers
    EXPECT_EQ(log, (std::vector<int>{101, 201, 102, 202}));
}

}  // namespace
}  // namespace exo::hal
