#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "hal/can/candump_log.h"
#include "hal/can/virtual_can_bus.h"
#include "scripted_peer.h"

namespace exo::hal {
namespace {

TEST(CandumpLog, FormatsStandardExtendedAndRemoteFrames) {
    LoggedCanFrame f{test::frameOf(0x181, {0x37, 0x06, 0xC0, 0x1D, 0xFE, 0xFF}), 1700000000.25};
    EXPECT_EQ(formatCandumpLine(f, "can0"), "(1700000000.250000) can0 181#3706C01DFEFF");
    f.frame = test::frameOf(0x080, {});
    EXPECT_EQ(formatCandumpLine(f, "can0"), "(1700000000.250000) can0 080#");
    f.frame = test::frameOf(0x1ABCDE, {0x01});
    f.frame.extended = true;
    EXPECT_EQ(formatCandumpLine(f, "vcan1"), "(1700000000.250000) vcan1 001ABCDE#01");
    f.frame = test::frameOf(0x701, {});
    f.frame.rtr = true;
    EXPECT_EQ(formatCandumpLine(f, "can0"), "(1700000000.250000) can0 701#R");
}

TEST(CandumpLog, RecordsWhatWasSentAndReceivedInOrder) {
    VirtualCanNetwork net;
    VirtualCanEndpoint& master = net.addEndpoint();
    test::ScriptedPeer peer(net);
    peer.responses.push_back(test::frameOf(0x581, {0x60, 0x17, 0x10, 0, 0, 0, 0, 0}));
    RecordingCanBus recorder(master, 16);
    const std::string path = ::testing::TempDir() + "candump_test.log";
    CandumpWriter writer(path, "can0", recorder.ring());
    recorder.send(test::frameOf(0x601, {0x2B, 0x17, 0x10, 0x00, 0x0A, 0, 0, 0}));
    CanFrame got;
    ASSERT_EQ(recorder.receive(got, 0.0), CanStatus::Ok);
    EXPECT_EQ(recorder.receive(got, 0.0), CanStatus::WouldBlock);  // not logged
    writer.close();
    std::ifstream in(path);
    std::string first, second, extra;
    std::getline(in, first);
    std::getline(in, second);
    EXPECT_FALSE(std::getline(in, extra));
    const std::regex line(R"(\(\d+\.\d{6}\) can0 [0-9A-F]{3}#([0-9A-F]{2})*)");
    EXPECT_TRUE(std::regex_match(first, line)) << first;
    EXPECT_NE(first.find(" can0 601#2B1710000A000000"), std::string::npos) << first;
    EXPECT_NE(second.find(" can0 581#6017100000000000"), std::string::npos) << second;
}

TEST(CandumpLog, AFullRingDropsAndTheWriterSaysSo) {
    VirtualCanNetwork net;
    VirtualCanEndpoint& a = net.addEndpoint();
    net.addEndpoint();
    RecordingCanBus recorder(a, 2);
    const std::string path = ::testing::TempDir() + "candump_full.log";
    CandumpWriter writer(path, "can0", recorder.ring());
    for (int i = 0; i < 5; ++i) recorder.send(test::frameOf(0x080, {}));
    EXPECT_EQ(recorder.ring().dropped(), 3u);
    EXPECT_THROW(writer.close(), std::runtime_error);
    EXPECT_EQ(writer.written(), 2u);
}

}  // namespace
}  // namespace exo::hal
