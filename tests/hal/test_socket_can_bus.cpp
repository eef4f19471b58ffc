// SocketCanBus on the build machine: frame conversion and error-frame decoding everywhere,
// the clear errors where the kernel lacks CAN support, and live checks only where a CAN
// interface exists (EXOREHAB_CAN_TEST_IFACE, default vcan0). The real behaviour on the
// kernel's CAN stack is tested in the VM (tests/vm).
#include "hal/can/socket_can_bus.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <string>

namespace exo::hal {
namespace {

bool kernelHasSocketCan() {
    const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd >= 0) {
        close(fd);
        return true;
    }
    return !(errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT);
}

std::string liveInterface() {
    const char* name = std::getenv("EXOREHAB_CAN_TEST_IFACE");
    return name != nullptr ? name : "vcan0";
}

bool liveInterfaceUsable() {
    return kernelHasSocketCan() && if_nametoindex(liveInterface().c_str()) != 0;
}

double monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string constructionError(const std::string& name) {
    try {
        SocketCanBus bus(name);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(SocketCanFrame, StandardFrameRoundTrip) {
    CanFrame frame;
    frame.id = 0x181;
    frame.dlc = 8;
    frame.data = {1, 2, 3, 4, 5, 6, 7, 8};
    can_frame raw{};
    toSocketCanFrame(frame, raw);
    EXPECT_EQ(raw.can_id, 0x181u);
    EXPECT_EQ(raw.len, 8);
    EXPECT_EQ(raw.data[7], 8);
    const CanFrame back = fromSocketCanFrame(raw);
    EXPECT_EQ(back.id, 0x181u);
    EXPECT_FALSE(back.extended || back.rtr || back.error);
    EXPECT_EQ(back.data, frame.data);
}

TEST(SocketCanFrame, ExtendedRtrAndErrorFlagsMapToKernelBits) {
    CanFrame extended;
    extended.id = 0x1234567;
    extended.extended = true;
    extended.rtr = true;
    extended.dlc = 12;  // out of range: clamped to 8
    can_frame raw{};
    toSocketCanFrame(extended, raw);
    EXPECT_EQ(raw.can_id, CAN_EFF_FLAG | CAN_RTR_FLAG | 0x1234567u);
    EXPECT_EQ(raw.len, 8);
    const CanFrame back = fromSocketCanFrame(raw);
    EXPECT_TRUE(back.extended);
    EXPECT_TRUE(back.rtr);
    EXPECT_EQ(back.id, 0x1234567u);

    can_frame error_raw{};
    error_raw.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
    error_raw.len = CAN_ERR_DLC;
    const CanFrame error = fromSocketCanFrame(error_raw);
    EXPECT_TRUE(error.error);
    EXPECT_FALSE(error.extended);
    EXPECT_EQ(error.id, static_cast<std::uint32_t>(CAN_ERR_BUSOFF));
    can_frame again{};
    toSocketCanFrame(error, again);
    EXPECT_EQ(again.can_id, error_raw.can_id);
}

// verifies: RC-19
TEST(SocketCanErrorFrame, DecodesBusOffPassiveAndCounters) {
    CanFrame frame;
    frame.error = true;
    frame.id = CAN_ERR_BUSOFF;
    EXPECT_TRUE(decodeCanErrorFrame(frame).bus_off);
    EXPECT_FALSE(decodeCanErrorFrame(frame).error_passive);

    frame.id = CAN_ERR_CRTL | CAN_ERR_CNT;
    frame.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
    frame.data[6] = 130;
    frame.data[7] = 7;
    const CanErrorInfo passive = decodeCanErrorFrame(frame);
    EXPECT_TRUE(passive.controller_problem);
    EXPECT_TRUE(passive.error_passive);
    EXPECT_FALSE(passive.error_warning);
    EXPECT_FALSE(passive.bus_off);
    EXPECT_EQ(passive.tx_error_count, 130);
    EXPECT_EQ(passive.rx_error_count, 7);

    frame.id = CAN_ERR_ACK | CAN_ERR_PROT | CAN_ERR_RESTARTED;
    const CanErrorInfo mixed = decodeCanErrorFrame(frame);
    EXPECT_TRUE(mixed.no_ack && mixed.protocol_violation && mixed.restarted);
    EXPECT_FALSE(mixed.controller_problem);
    EXPECT_FALSE(mixed.error_passive);  // data[1] only counts with CAN_ERR_CRTL

    CanFrame data_frame;  // not an error frame: nothing decoded
    data_frame.id = CAN_ERR_BUSOFF;
    EXPECT_FALSE(decodeCanErrorFrame(data_frame).bus_off);
}

TEST(SocketCanBusErrors, InvalidInterfaceNameIsRefused) {
    EXPECT_NE(constructionError("").find("invalid CAN interface name"), std::string::npos);
    EXPECT_NE(constructionError("a-name-longer-than-ifnamsiz").find("invalid CAN interface name"),
              std::string::npos);
}

TEST(SocketCanBusErrors, NoKernelSupportNamesTheModulesQuickly) {
    if (kernelHasSocketCan()) {
        GTEST_SKIP()
            << "this kernel has SocketCAN support: the no-support error cannot happen here";
    }
    const auto start = std::chrono::steady_clock::now();
    const std::string message = constructionError("can0");
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NE(message.find("this kernel has no SocketCAN support"), std::string::npos) << message;
    EXPECT_NE(message.find("can-raw"), std::string::npos) << message;
    EXPECT_NE(message.find("--backend can-emulated"), std::string::npos) << message;
    EXPECT_NE(message.find("'can0'"), std::string::npos) << message;
    EXPECT_LT(elapsed, 1.0);
}

TEST(SocketCanBusErrors, MissingInterfaceIsNamed) {
    if (!kernelHasSocketCan()) {
        GTEST_SKIP() << "needs SocketCAN in the kernel (none here); tests/vm runs this in a VM";
    }
    const std::string message = constructionError("exo-missing0");
    EXPECT_NE(message.find("no CAN interface 'exo-missing0'"), std::string::npos) << message;
}

TEST(SocketCanBusErrors, NonCanInterfaceIsRefused) {
    if (!kernelHasSocketCan()) {
        GTEST_SKIP() << "needs SocketCAN in the kernel (none here); tests/vm runs this in a VM";
    }
    const std::string message = constructionError("lo");
    EXPECT_NE(message.find("'lo' is not a CAN interface"), std::string::npos) << message;
}

TEST(SocketCanBusLive, FramesPassBetweenTwoSocketsWithTimestamps) {
    if (!liveInterfaceUsable()) {
        GTEST_SKIP() << "needs a live CAN interface '" << liveInterface()
                     << "' (set EXOREHAB_CAN_TEST_IFACE); tests/vm runs this on vcan0 in a VM";
    }
    SocketCanBus sender(liveInterface());
    SocketCanBus receiver(liveInterface());
    CanFrame frame;
    frame.id = 0x201;
    frame.dlc = 2;
    frame.data[0] = 0xAB;
    const double before = monotonicNow();
    ASSERT_EQ(sender.send(frame), CanStatus::Ok);
    CanFrame got;
    ASSERT_EQ(receiver.receive(got, monotonicNow() + 1.0), CanStatus::Ok);
    EXPECT_EQ(got.id, 0x201u);
    EXPECT_EQ(got.data[0], 0xAB);
    EXPECT_GE(got.timestamp, before - 1e-3);
    EXPECT_LE(got.timestamp, monotonicNow());
    EXPECT_EQ(receiver.receive(got, monotonicNow() + 0.01), CanStatus::WouldBlock);
}

TEST(SocketCanBusLive, FiltersKeepOnlyMatchingIdentifiers) {
    if (!liveInterfaceUsable()) {
        GTEST_SKIP() << "needs a live CAN interface '" << liveInterface()
                     << "' (set EXOREHAB_CAN_TEST_IFACE); tests/vm runs this on vcan0 in a VM";
    }
    SocketCanBus sender(liveInterface());
    SocketCanBus receiver(liveInterface());
    const CanFilter only_0x18x{0x180, 0x7F0};
    receiver.setFilters(&only_0x18x, 1);
    CanFrame frame;
    frame.dlc = 1;
    frame.id = 0x201;
    ASSERT_EQ(sender.send(frame), CanStatus::Ok);
    frame.id = 0x182;
    ASSERT_EQ(sender.send(frame), CanStatus::Ok);
    CanFrame got;
    ASSERT_EQ(receiver.receive(got, monotonicNow() + 1.0), CanStatus::Ok);
    EXPECT_EQ(got.id, 0x182u);
    EXPECT_EQ(receiver.receive(got, monotonicNow() + 0.01), CanStatus::WouldBlock);
}

}  // namespace
}  // namespace exo::hal
