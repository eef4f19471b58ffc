// A frame's length on the wire: CAN's CRC-15, the actual bit stuffing, the worst case.
#include <gtest/gtest.h>

#include <random>

#include "hal/can/can_bit_timing.h"
#include "scripted_peer.h"

namespace exo::hal {
namespace {

using test::frameOf;

// The CRC-15/CAN check value (reveng's catalogue): "123456789" gives 0x059E.
TEST(CanBitTiming, Crc15HasTheCatalogueCheckValue) {
    const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(canCrc15(text, 72), 0x059E);
    EXPECT_EQ(canCrc15(text, 0), 0);
}

// Worked by hand (and cross-checked with a script): SYNC (id 0x080, no data) is SOF 0,
// id 00010000000, RTR 0, IDE 0, r0 0, DLC 0000 and its CRC: 34 stuffed-part bits with 4
// stuff bits, plus 13: 51 bits. Eight zero bytes on id 0: 127 bits, 16 of them stuffing.
TEST(CanBitTiming, CountsTheActualStuffBits) {
    EXPECT_EQ(frameBits(frameOf(0x080, {})), 51);
    EXPECT_EQ(stuffBits(frameOf(0x080, {})), 4);
    EXPECT_EQ(frameBits(frameOf(0x000, {0, 0, 0, 0, 0, 0, 0, 0})), 127);
    EXPECT_EQ(stuffBits(frameOf(0x000, {0, 0, 0, 0, 0, 0, 0, 0})), 16);
    EXPECT_EQ(frameBits(frameOf(0x181, {0x37, 0x06, 0, 0, 0, 0})), 104);
    EXPECT_NEAR(frameSeconds(frameOf(0x080, {}), 500'000.0), 102e-6, 1e-12);
}

TEST(CanBitTiming, WorstCaseIsTheBoundOfEveryFrame) {
    EXPECT_EQ(worstCaseFrameBits(0), 55);
    EXPECT_EQ(worstCaseFrameBits(2), 75);
    EXPECT_EQ(worstCaseFrameBits(6), 115);
    EXPECT_EQ(worstCaseFrameBits(8), 135);
    std::mt19937 rng(7);
    for (int k = 0; k < 20000; ++k) {
        CanFrame f;
        f.id = rng() & 0x7FF;
        f.dlc = static_cast<std::uint8_t>(rng() % 9);
        // Long runs of equal bits are where stuffing happens: bias the bytes to them.
        for (int i = 0; i < f.dlc; ++i) {
            const unsigned r = rng() % 4;
            f.data[i] = r == 0 ? 0x00 : r == 1 ? 0xFF : static_cast<std::uint8_t>(rng());
        }
        const int bits = frameBits(f);
        ASSERT_GE(bits, 47 + 8 * f.dlc);
        ASSERT_LE(bits, worstCaseFrameBits(f.dlc)) << "id " << f.id << " dlc " << int{f.dlc};
    }
}

TEST(CanBitTiming, RemoteAndExtendedFrames) {
    CanFrame rtr = frameOf(0x701, {});
    rtr.rtr = true;
    rtr.dlc = 1;  // a remote frame carries no data, whatever its DLC says
    EXPECT_GE(frameBits(rtr), 47);
    EXPECT_LE(frameBits(rtr), worstCaseFrameBits(0));
    CanFrame ext = frameOf(0x18DAF110, {1, 2, 3, 4, 5, 6, 7, 8});
    ext.extended = true;
    EXPECT_GE(frameBits(ext), 67 + 64);  // 20 bits more than a base frame, unstuffed
}

}  // namespace
}  // namespace exo::hal
