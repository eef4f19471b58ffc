// The timed virtual bus: a frame takes its bits on the wire, one frame at a time, the
// lowest identifier first when several wait; receive() waits on the ManualClock.
#include <gtest/gtest.h>

#include <vector>

#include "hal/can/can_bit_timing.h"
#include "hal/can/virtual_can_bus.h"
#include "scripted_peer.h"

namespace exo::hal {
namespace {

using test::frameOf;

constexpr double kBit = 1e-6;  // 1 Mbit/s

TEST(VirtualCanTiming, AFrameArrivesAfterItsBitsOnTheWire) {
    ManualClock clock(2.0);
    VirtualCanNetwork net(clock);
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    const CanFrame f = frameOf(0x181, {0x37, 0x06, 0, 0, 0, 0});
    ASSERT_EQ(a.send(f), CanStatus::Ok);
    CanFrame got;
    EXPECT_EQ(b.receive(got, 0.0), CanStatus::WouldBlock) << "on the wire still";
    EXPECT_EQ(clock.now(), 2.0) << "a poll takes no time";
    ASSERT_EQ(b.receive(got, 2.001), CanStatus::Ok);
    EXPECT_NEAR(got.timestamp, 2.0 + frameBits(f) * kBit, 1e-12);
    EXPECT_NEAR(clock.now(), got.timestamp, 1e-12) << "the wait ends with the frame";
    EXPECT_EQ(net.wireBits(), static_cast<std::uint64_t>(frameBits(f)));
}

TEST(VirtualCanTiming, FramesFollowEachOtherOneAtATime) {
    ManualClock clock;
    VirtualCanNetwork net(clock);
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    const CanFrame f1 = frameOf(0x181, {1, 2, 3, 4, 5, 6});
    const CanFrame f2 = frameOf(0x281, {1, 2, 3, 4, 5, 6, 7, 8});
    a.send(f1);
    a.send(f2);
    CanFrame got;
    ASSERT_EQ(b.receive(got, 1.0), CanStatus::Ok);
    EXPECT_NEAR(got.timestamp, frameBits(f1) * kBit, 1e-12);
    ASSERT_EQ(b.receive(got, 1.0), CanStatus::Ok);
    EXPECT_NEAR(got.timestamp, (frameBits(f1) + frameBits(f2)) * kBit, 1e-12);
    EXPECT_NEAR(net.wireBusySeconds(), (frameBits(f1) + frameBits(f2)) * kBit, 1e-12);
}

// Arbitration: whatever the order they were queued in, the lowest identifier of the
// frames waiting when the wire frees goes first; a frame queued while another is on the
// wire waits for it (no pre-emption), then competes with the others.
TEST(VirtualCanTiming, TheLowestIdentifierWinsArbitration) {
    ManualClock clock;
    VirtualCanNetwork net(clock);
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    auto& c = net.addEndpoint();
    auto& rx = net.addEndpoint();
    a.send(frameOf(0x300, {3}));
    b.send(frameOf(0x100, {1}));
    c.send(frameOf(0x200, {2}));
    CanFrame got;
    std::vector<std::uint32_t> order;
    ASSERT_EQ(rx.receive(got, 1.0), CanStatus::Ok);
    order.push_back(got.id);
    // 0x100 is done; 0x200 is on the wire now. 0x080 queued now waits for it, then beats
    // the 0x300 that has waited longer.
    a.send(frameOf(0x080, {}));
    while (rx.receive(got, 1.0) == CanStatus::Ok) order.push_back(got.id);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{0x100, 0x200, 0x080, 0x300}));
}

TEST(VirtualCanTiming, AWaitEndsAtItsDeadlineAndTheFrameComesLater) {
    ManualClock clock;
    VirtualCanNetwork net(clock, 125'000.0);  // 8 us a bit
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    const CanFrame f = frameOf(0x201, {1, 2, 3, 4, 5, 6, 7, 8});
    a.send(f);
    CanFrame got;
    const double arrival = frameBits(f) / 125'000.0;
    EXPECT_EQ(b.receive(got, arrival - 1e-6), CanStatus::WouldBlock);
    EXPECT_NEAR(clock.now(), arrival - 1e-6, 1e-12);
    ASSERT_EQ(b.receive(got, 1.0), CanStatus::Ok);
    EXPECT_NEAR(got.timestamp, arrival, 1e-12);
}

// A responder handles a frame at its arrival; its answer then takes its own wire time.
TEST(VirtualCanTiming, ARespondersAnswerTakesItsTurnOnTheWire) {
    ManualClock clock;
    VirtualCanNetwork net(clock);
    auto& master = net.addEndpoint();
    test::ScriptedPeer peer(net);
    const CanFrame answer = frameOf(0x581, {0x60, 0x40, 0x60, 0, 0, 0, 0, 0});
    peer.responses.push_back(answer);
    const CanFrame request = frameOf(0x601, {0x2B, 0x40, 0x60, 0, 0x0F, 0, 0, 0});
    master.send(request);
    CanFrame got;
    ASSERT_EQ(master.receive(got, 1.0), CanStatus::Ok);
    ASSERT_EQ(peer.received.size(), 1u);
    EXPECT_NEAR(peer.received[0].timestamp, frameBits(request) * kBit, 1e-12);
    EXPECT_NEAR(got.timestamp, (frameBits(request) + frameBits(answer)) * kBit, 1e-12);
}

// A clock moved ahead by hand (a stalled loop) is caught up at the next receive: the
// frames that went on the wire meanwhile carry their own times.
TEST(VirtualCanTiming, AStalledReceiverFindsTheFramesAtTheirTimes) {
    ManualClock clock;
    VirtualCanNetwork net(clock);
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    a.send(frameOf(0x181, {1}));
    clock.advance(0.1);
    CanFrame got;
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    EXPECT_LT(got.timestamp, 1e-4);
    EXPECT_EQ(clock.now(), 0.1);
}

TEST(VirtualCanTiming, BitrateZeroIsUntimed) {
    ManualClock clock(1.0);
    VirtualCanNetwork net(clock, 0.0);
    EXPECT_FALSE(net.timed());
    auto& a = net.addEndpoint();
    auto& b = net.addEndpoint();
    a.send(frameOf(0x181, {1}));
    CanFrame got;
    ASSERT_EQ(b.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(got.timestamp, 1.0);
}

}  // namespace
}  // namespace exo::hal
