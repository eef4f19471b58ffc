// Runs inside the VM on vcan0 of a stock Debian kernel: the SocketCAN behaviour the
// virtual bus cannot show. Filters, error frames, a full transmit queue (ENOBUFS), a
// slow reader's queue overflowing, the interface taken down mid-session, the clear errors.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <thread>

#include "hal/can/socket_can_bus.h"
#include "tests/vm/vcan_control.h"

namespace exo::hal {
namespace {

const std::string kInterface = "vcan0";

double monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

CanFrame dataFrame(std::uint32_t id, std::uint8_t first_byte = 0) {
    CanFrame frame;
    frame.id = id;
    frame.dlc = 1;
    frame.data[0] = first_byte;
    return frame;
}

CanFrame errorFrame(std::uint32_t error_class, std::uint8_t controller = 0,
                    std::uint8_t tx_errors = 0) {
    CanFrame frame;
    frame.error = true;
    frame.id = error_class;
    frame.dlc = CAN_ERR_DLC;
    frame.data[1] = controller;
    frame.data[6] = tx_errors;
    return frame;
}

std::string constructionError(const std::string& name) {
    try {
        SocketCanBus bus(name);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

// Reads everything queued (up to `limit`), returns how many data frames came.
int drain(SocketCanBus& bus, double wait_s = 0.05, int limit = 100000) {
    int frames = 0;
    CanFrame frame;
    while (frames < limit && bus.receive(frame, monotonicNow() + wait_s) == CanStatus::Ok) {
        if (!frame.error) ++frames;
    }
    return frames;
}

TEST(GuestSocketCan, FramesTimestampsAndTheDeadline) {
    SocketCanBus a(kInterface);
    SocketCanBus b(kInterface);
    constexpr int kFrames = 200;
    const double start = monotonicNow();
    for (int i = 0; i < kFrames; ++i) {
        ASSERT_EQ(a.send(dataFrame(0x181, static_cast<std::uint8_t>(i))), CanStatus::Ok);
    }
    double previous = 0.0;
    for (int i = 0; i < kFrames; ++i) {
        CanFrame frame;
        ASSERT_EQ(b.receive(frame, monotonicNow() + 1.0), CanStatus::Ok) << "frame " << i;
        EXPECT_EQ(frame.data[0], static_cast<std::uint8_t>(i));  // in order
        EXPECT_GE(frame.timestamp, previous);
        EXPECT_GE(frame.timestamp, start - 2e-3);
        EXPECT_LE(frame.timestamp, monotonicNow() + 2e-3);
        previous = frame.timestamp;
    }
    CanFrame frame;
    const double before = monotonicNow();
    EXPECT_EQ(b.receive(frame, before + 0.05), CanStatus::WouldBlock);
    const double waited = monotonicNow() - before;
    EXPECT_GE(waited, 0.05 - 1e-3);
    EXPECT_LT(waited, 0.5);
    EXPECT_EQ(a.counters().sent, static_cast<std::uint64_t>(kFrames));
    EXPECT_EQ(b.counters().received, static_cast<std::uint64_t>(kFrames));
    std::printf(
        "[vcan] %d frames a->b in order, kernel timestamps monotonic; empty receive waited "
        "%.1f ms for a 50 ms deadline\n",
        kFrames, waited * 1e3);
}

TEST(GuestSocketCan, KernelFiltersKeepOnlyMatchingIdentifiers) {
    SocketCanBus sender(kInterface);
    SocketCanBus filtered(kInterface);
    SocketCanBus everything(kInterface);
    const CanFilter filters[] = {{0x180, 0x780}, {0x701, 0x7FF}};  // TPDO1 of any node, heartbeat 1
    filtered.setFilters(filters, 2);
    const std::uint32_t ids[] = {0x181, 0x182, 0x281, 0x701, 0x702, 0x080, 0x1FF, 0x000};
    for (std::uint32_t id : ids) ASSERT_EQ(sender.send(dataFrame(id)), CanStatus::Ok);
    CanFrame extended = dataFrame(0x181);
    extended.extended = true;  // identifier bits match 0x180/0x780 too: accepted
    ASSERT_EQ(sender.send(extended), CanStatus::Ok);

    std::uint32_t got[16];
    int count = 0;
    CanFrame frame;
    while (count < 16 && filtered.receive(frame, monotonicNow() + 0.1) == CanStatus::Ok) {
        got[count++] = frame.id | (frame.extended ? 0x80000000u : 0u);
    }
    ASSERT_EQ(count, 5);
    EXPECT_EQ(got[0], 0x181u);
    EXPECT_EQ(got[1], 0x182u);
    EXPECT_EQ(got[2], 0x701u);
    EXPECT_EQ(got[3], 0x1FFu);
    EXPECT_EQ(got[4], 0x80000181u);
    EXPECT_EQ(drain(everything), 9);
    std::printf(
        "[vcan] kernel filters: 5 of 9 frames passed {0x180/0x780, 0x701/0x7FF}; an "
        "unfiltered socket got all 9\n");
}

TEST(GuestSocketCan, ErrorFramesAreDecodedAndBusOffReported) {
    SocketCanBus injector(kInterface);
    SocketCanBus bus(kInterface);
    // A raw socket without CAN_RAW_ERR_FILTER: the kernel gives it no error frames.
    const int plain = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
    ASSERT_GE(plain, 0);
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = static_cast<int>(if_nametoindex(kInterface.c_str()));
    ASSERT_EQ(bind(plain, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);

    ASSERT_EQ(injector.send(errorFrame(CAN_ERR_CRTL | CAN_ERR_CNT, CAN_ERR_CRTL_TX_PASSIVE, 130)),
              CanStatus::Ok);
    CanFrame frame;
    ASSERT_EQ(bus.receive(frame, monotonicNow() + 1.0), CanStatus::Ok);
    ASSERT_TRUE(frame.error);
    const CanErrorInfo passive = decodeCanErrorFrame(frame);
    EXPECT_TRUE(passive.error_passive);
    EXPECT_EQ(passive.tx_error_count, 130);
    EXPECT_FALSE(bus.busOff());

    ASSERT_EQ(injector.send(errorFrame(CAN_ERR_BUSOFF)), CanStatus::Ok);
    const double sent_at = monotonicNow();
    EXPECT_EQ(bus.receive(frame, monotonicNow() + 1.0), CanStatus::BusOff);
    const double reaction = monotonicNow() - sent_at;
    EXPECT_TRUE(frame.error);
    EXPECT_TRUE(bus.busOff());
    EXPECT_EQ(bus.send(dataFrame(0x201)), CanStatus::BusOff);  // bus-off: no transmission

    ASSERT_EQ(injector.send(errorFrame(CAN_ERR_RESTARTED)), CanStatus::Ok);
    EXPECT_EQ(bus.receive(frame, monotonicNow() + 1.0), CanStatus::Ok);
    EXPECT_FALSE(bus.busOff());
    EXPECT_EQ(bus.send(dataFrame(0x201)), CanStatus::Ok);
    EXPECT_EQ(bus.counters().error_frames, 3u);
    EXPECT_EQ(bus.errorCounters().bus_off, 1u);
    EXPECT_EQ(bus.errorCounters().error_passive, 1u);
    EXPECT_EQ(bus.errorCounters().restarted, 1u);

    can_frame raw{};
    int plain_frames = 0;
    int plain_error_frames = 0;
    while (recv(plain, &raw, sizeof raw, MSG_DONTWAIT) == static_cast<ssize_t>(sizeof raw)) {
        ++plain_frames;
        if ((raw.can_id & CAN_ERR_FLAG) != 0) ++plain_error_frames;
    }
    close(plain);
    EXPECT_EQ(plain_frames, 1);  // the 0x201 data frame only
    EXPECT_EQ(plain_error_frames, 0);
    std::printf(
        "[vcan] error frames: error-passive (tx errors 130), bus-off (seen after %.2f ms, "
        "send refused), restarted; a socket without CAN_RAW_ERR_FILTER saw none\n",
        reaction * 1e3);
}

TEST(GuestSocketCan, FullTransmitQueueGivesEnobufsWithoutBlocking) {
    SocketCanBus sender(kInterface);
    SocketCanBus receiver(kInterface);
    // vcan never stops its queue; a plug qdisc holds frames as a controller with full
    // mailboxes does: 8 frames of 16 bytes fit, the 9th is refused with ENOBUFS.
    vmtest::addPlugQdisc(kInterface, 8 * sizeof(can_frame));
    int accepted = 0;
    int refused = 0;
    double slowest = 0.0;
    for (int i = 0; i < 50; ++i) {
        const double before = monotonicNow();
        const CanStatus status = sender.send(dataFrame(0x300, static_cast<std::uint8_t>(i)));
        slowest = std::max(slowest, monotonicNow() - before);
        if (status == CanStatus::Ok) ++accepted;
        if (status == CanStatus::WouldBlock) ++refused;
    }
    vmtest::deleteRootQdisc(kInterface);
    EXPECT_EQ(accepted, 8);
    EXPECT_EQ(refused, 42);
    EXPECT_EQ(sender.counters().send_would_block, 42u);
    EXPECT_LT(slowest, 0.05);
    EXPECT_EQ(sender.send(dataFrame(0x301)), CanStatus::Ok);  // default queue back
    const int received = drain(receiver);
    std::printf(
        "[vcan] full queue: %d frames queued, %d refused with ENOBUFS -> WouldBlock, "
        "slowest send %.3f ms (never blocked); receiver got %d (local echo of the queued "
        "frames + 1)\n",
        accepted, refused, slowest * 1e3, received);
}

TEST(GuestSocketCan, SlowReaderLosesFramesAtItsOwnQueue) {
    SocketCanBus sender(kInterface);
    SocketCanBus slow(kInterface);
    constexpr int kFrames = 20000;
    int would_block = 0;
    for (int i = 0; i < kFrames; ++i) {
        if (sender.send(dataFrame(0x181)) != CanStatus::Ok) ++would_block;
    }
    const int queued = drain(slow, 0.05);
    // The kernel stamps its drop count (SO_RXQ_OVFL) on the frames queued after the drops:
    // the loss shows with the next frame that arrives.
    const std::uint64_t dropped_before_next = slow.counters().dropped;
    ASSERT_EQ(sender.send(dataFrame(0x182)), CanStatus::Ok);
    EXPECT_EQ(drain(slow, 0.5), 1);
    const std::uint64_t dropped = slow.counters().dropped;
    EXPECT_EQ(dropped_before_next, 0u);
    EXPECT_GT(dropped, 0u);
    EXPECT_EQ(static_cast<std::uint64_t>(queued) + dropped,
              static_cast<std::uint64_t>(kFrames - would_block));
    EXPECT_EQ(would_block, 0);  // vcan: the sender never notices
    std::printf(
        "[vcan] %d frames to a reader that did not read: %d fit its socket queue, the "
        "kernel dropped %llu there (SO_RXQ_OVFL, reported only with the next frame); "
        "sender refused %d\n",
        kFrames, queued, static_cast<unsigned long long>(dropped), would_block);
}

// verifies: RC-19
TEST(GuestSocketCan, InterfaceTakenDownMidSession) {
    SocketCanBus a(kInterface);
    SocketCanBus b(kInterface);
    ASSERT_EQ(a.send(dataFrame(0x181)), CanStatus::Ok);
    CanFrame frame;
    ASSERT_EQ(b.receive(frame, monotonicNow() + 1.0), CanStatus::Ok);

    double down_at = 0.0;
    std::thread admin([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        down_at = monotonicNow();
        vmtest::setLinkUp(kInterface, false);
    });
    const CanStatus waiting = b.receive(frame, monotonicNow() + 2.0);  // wakes on ENETDOWN
    const double woke_at = monotonicNow();
    admin.join();
    EXPECT_EQ(waiting, CanStatus::BusOff);
    EXPECT_TRUE(b.interfaceDown());
    EXPECT_LT(woke_at - down_at, 0.5);
    EXPECT_EQ(a.send(dataFrame(0x181)), CanStatus::BusOff);  // ENETDOWN on send
    EXPECT_EQ(b.receive(frame, monotonicNow() + 0.01), CanStatus::BusOff);
    EXPECT_NE(constructionError(kInterface).find("is down"), std::string::npos);

    vmtest::setLinkUp(kInterface, true);
    EXPECT_EQ(a.send(dataFrame(0x182)), CanStatus::Ok);
    ASSERT_EQ(b.receive(frame, monotonicNow() + 1.0), CanStatus::Ok);
    EXPECT_EQ(frame.id, 0x182u);
    EXPECT_EQ(a.errorCounters().interface_down, 1u);
    EXPECT_EQ(b.errorCounters().interface_down, 1u);
    std::printf(
        "[vcan] interface down mid-session: a receive waiting on a 2 s deadline returned "
        "BusOff %.2f ms after the link went down; send -> BusOff (ENETDOWN); after link "
        "up both sockets work again\n",
        (woke_at - down_at) * 1e3);
}

TEST(GuestSocketCan, ClearErrorsForMissingAndNonCanInterfaces) {
    EXPECT_NE(constructionError("vcan9").find("no CAN interface 'vcan9'"), std::string::npos);
    EXPECT_NE(constructionError("lo").find("'lo' is not a CAN interface"), std::string::npos);
}

}  // namespace
}  // namespace exo::hal
