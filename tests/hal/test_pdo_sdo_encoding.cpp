// PDO and SDO frames against hand-computed bytes (CiA 301 layouts, little-endian).
#include <gtest/gtest.h>

#include "hal/canopen/cob_id.h"
#include "hal/canopen/sdo_client.h"
#include "hal/canopen/sdo_protocol.h"
#include "hal/epos2/epos2_objects.h"
#include "scripted_peer.h"

namespace exo::hal {
namespace {

using test::bytesOf;
using test::frameOf;
using Bytes = std::vector<std::uint8_t>;

TEST(PdoMapping, MappingWordsAreIndexSubindexBits) {
    EXPECT_EQ(epos2::kTpdo1Mapping.entry(0).mappingWord(), 0x60410010u);
    EXPECT_EQ(epos2::kTpdo1Mapping.entry(1).mappingWord(), 0x60640020u);
    EXPECT_EQ(epos2::kRpdo1Mapping.entry(1).mappingWord(), 0x20300010u);
    EXPECT_EQ(canopen::PdoEntry::fromMappingWord(0x606C0020u), (canopen::PdoEntry{0x606C, 0, 32}));
}

TEST(PdoMapping, Tpdo1StatuswordAndPositionRoundTrip) {
    const std::uint32_t values[] = {0x0637, canopen::asRaw(-123456, 32)};
    const CanFrame f = epos2::kTpdo1Mapping.encode(canopen::tpdoId(0, 1), values);
    EXPECT_EQ(f.id, 0x181u);
    EXPECT_EQ(bytesOf(f), (Bytes{0x37, 0x06, 0xC0, 0x1D, 0xFE, 0xFF}));
    std::uint32_t back[2];
    ASSERT_TRUE(epos2::kTpdo1Mapping.decode(f, back));
    EXPECT_EQ(back[0], 0x0637u);
    EXPECT_EQ(canopen::asSigned(back[1], 32), -123456);
}

TEST(PdoMapping, Tpdo2VelocityAndCurrentRoundTrip) {
    const CanFrame f = frameOf(0x282, {0x24, 0xFA, 0xFF, 0xFF, 0xC4, 0x09});
    std::uint32_t v[2];
    ASSERT_TRUE(epos2::kTpdo2Mapping.decode(f, v));
    EXPECT_EQ(canopen::asSigned(v[0], 32), -1500);
    EXPECT_EQ(canopen::asSigned(v[1], 16), 2500);
    EXPECT_EQ(bytesOf(epos2::kTpdo2Mapping.encode(0x282, v)), bytesOf(f));
}

TEST(PdoMapping, Rpdo1ControlwordAndNegativeCurrent) {
    const std::uint32_t values[] = {0x000F, canopen::asRaw(-1200, 16)};
    const CanFrame f = epos2::kRpdo1Mapping.encode(canopen::rpdoId(0, 2), values);
    EXPECT_EQ(f.id, 0x202u);
    EXPECT_EQ(bytesOf(f), (Bytes{0x0F, 0x00, 0x50, 0xFB}));
    std::uint32_t back[2];
    ASSERT_TRUE(epos2::kRpdo1Mapping.decode(f, back));
    EXPECT_EQ(canopen::asSigned(back[1], 16), -1200);
}

TEST(PdoMapping, RefusesAWrongLengthAndAnOversizedMapping) {
    std::uint32_t v[2] = {11, 22};
    EXPECT_FALSE(epos2::kTpdo1Mapping.decode(frameOf(0x181, {1, 2, 3, 4, 5}), v));
    EXPECT_EQ(v[0], 11u);
    canopen::PdoMapping m{{0x6064, 0, 32}, {0x606C, 0, 32}};
    EXPECT_FALSE(m.add({0x6041, 0, 16}));  // 80 bits
    EXPECT_FALSE(m.add({0x6041, 0, 12}));
    EXPECT_EQ(m.byteLength(), 8);
}

class SdoClientFrames : public ::testing::Test {
  protected:
    VirtualCanNetwork net;
    VirtualCanEndpoint& master = net.addEndpoint();
    test::ScriptedPeer peer{net};
    canopen::SdoClient sdo{master, 1, 0.05};
};

TEST_F(SdoClientFrames, ExpeditedDownloadsOfEachSize) {
    for (int i = 0; i < 3; ++i)
        peer.responses.push_back(frameOf(0x581, {0x60, 0, 0, 0, 0, 0, 0, 0}));
    sdo.writeI8(0x6060, 0, -3);
    sdo.writeU16(0x1017, 0, 10);
    sdo.writeU32(0x1400, 1, 0x80000201);
    ASSERT_EQ(peer.received.size(), 3u);
    EXPECT_EQ(peer.received[0].id, 0x601u);
    EXPECT_EQ(bytesOf(peer.received[0]), (Bytes{0x2F, 0x60, 0x60, 0x00, 0xFD, 0, 0, 0}));
    EXPECT_EQ(bytesOf(peer.received[1]), (Bytes{0x2B, 0x17, 0x10, 0x00, 0x0A, 0, 0, 0}));
    EXPECT_EQ(bytesOf(peer.received[2]), (Bytes{0x23, 0x00, 0x14, 0x01, 0x01, 0x02, 0x00, 0x80}));
}

TEST_F(SdoClientFrames, ExpeditedUpload) {
    peer.responses.push_back(frameOf(0x581, {0x4B, 0x41, 0x60, 0x00, 0x37, 0x06, 0, 0}));
    EXPECT_EQ(sdo.readUnsigned(0x6041, 0, 2), 0x0637u);
    EXPECT_EQ(bytesOf(peer.received[0]), (Bytes{0x40, 0x41, 0x60, 0x00, 0, 0, 0, 0}));
}

TEST_F(SdoClientFrames, SegmentedUploadAlternatesTheToggle) {
    peer.responses = {frameOf(0x581, {0x41, 0x08, 0x10, 0x00, 0x0B, 0, 0, 0}),
                      frameOf(0x581, {0x00, 'E', 'P', 'O', 'S', '2', ' ', '7'}),
                      frameOf(0x581, {0x17, '0', '/', '1', '0', 0, 0, 0})};
    EXPECT_EQ(sdo.readString(0x1008, 0), "EPOS2 70/10");
    ASSERT_EQ(peer.received.size(), 3u);
    EXPECT_EQ(bytesOf(peer.received[1]), (Bytes{0x60, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(bytesOf(peer.received[2]), (Bytes{0x70, 0, 0, 0, 0, 0, 0, 0}));
}

TEST_F(SdoClientFrames, SegmentedDownload) {
    peer.responses = {frameOf(0x581, {0x60, 0x00, 0x21, 0x00, 0, 0, 0, 0}),
                      frameOf(0x581, {0x20, 0, 0, 0, 0, 0, 0, 0}),
                      frameOf(0x581, {0x30, 0, 0, 0, 0, 0, 0, 0})};
    const Bytes data{'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H', 'I', 'J'};
    sdo.download(0x2100, 0, data);
    ASSERT_EQ(peer.received.size(), 3u);
    EXPECT_EQ(bytesOf(peer.received[0]), (Bytes{0x21, 0x00, 0x21, 0x00, 0x0A, 0, 0, 0}));
    EXPECT_EQ(bytesOf(peer.received[1]), (Bytes{0x00, 'A', 'B', 'C', 'D', 'E', 'F', 'G'}));
    EXPECT_EQ(bytesOf(peer.received[2]), (Bytes{0x19, 'H', 'I', 'J', 0, 0, 0, 0}));
}

TEST_F(SdoClientFrames, AbortIsDecodedToText) {
    peer.responses.push_back(frameOf(0x581, {0x80, 0x00, 0x70, 0x00, 0x00, 0x00, 0x02, 0x06}));
    try {
        sdo.readUnsigned(0x7000, 0, 4);
        FAIL() << "no SdoError";
    } catch (const canopen::SdoError& e) {
        EXPECT_EQ(e.abortCode(), 0x06020000u);
        EXPECT_NE(
            std::string(e.what()).find("0x06020000 object does not exist in the object dictionary"),
            std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("0x7000:00"), std::string::npos) << e.what();
    }
}

TEST_F(SdoClientFrames, NoAnswerTimesOutAndAbortsTheTransfer) {
    try {
        sdo.readUnsigned(0x6041, 0, 2);
        FAIL() << "no SdoError";
    } catch (const canopen::SdoError& e) {
        EXPECT_EQ(e.abortCode(), canopen::sdo::kAbortTimeout);
        EXPECT_NE(std::string(e.what()).find("no response within 50 ms"), std::string::npos);
    }
    net.pump();  // the peer takes the abort off the bus
    ASSERT_EQ(peer.received.size(), 2u);
    EXPECT_EQ(bytesOf(peer.received[1]), (Bytes{0x80, 0x41, 0x60, 0x00, 0x00, 0x00, 0x04, 0x05}));
}

TEST(SdoAbortText, CommonCodes) {
    EXPECT_STREQ(canopen::sdo::abortCodeText(0x06010002), "attempt to write a read-only object");
    EXPECT_STREQ(canopen::sdo::abortCodeText(0x06090030), "value range of parameter exceeded");
    EXPECT_STREQ(canopen::sdo::abortCodeText(0x12345678), "unknown abort code");
}

}  // namespace
}  // namespace exo::hal
