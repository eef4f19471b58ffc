#include "hal/can/can_bit_timing.h"

#include <array>

namespace exo::hal {
namespace {

// The frame's bits from SOF to the end of the data field (the CRC's input), MSB first.
class BitString {
  public:
    void push(std::uint32_t value, int width) noexcept {
        for (int i = width - 1; i >= 0; --i) {
            const bool bit = ((value >> i) & 1u) != 0;
            if (bit) bytes_[count_ / 8] |= static_cast<std::uint8_t>(0x80u >> (count_ % 8));
            ++count_;
        }
    }
    bool bit(int i) const noexcept { return (bytes_[i / 8] & (0x80u >> (i % 8))) != 0; }
    int count() const noexcept { return count_; }
    const std::uint8_t* data() const noexcept { return bytes_.data(); }

  private:
    std::array<std::uint8_t, 16> bytes_{};  // 39 + 64 + 15 bits at most
    int count_ = 0;
};

constexpr int kUnstuffedTail = 1 + 1 + 1 + 7 + 3;  // CRC delimiter, ACK, ACK delimiter, EOF, IFS

int dataBytes(const CanFrame& f) noexcept { return f.rtr ? 0 : (f.dlc > 8 ? 8 : f.dlc); }

BitString stuffedPart(const CanFrame& f) noexcept {
    BitString s;
    s.push(0, 1);  // SOF (dominant)
    if (f.extended) {
        s.push((f.id >> 18) & 0x7FF, 11);
        s.push(1, 1);  // SRR (recessive)
        s.push(1, 1);  // IDE: extended
        s.push(f.id & 0x3FFFF, 18);
        s.push(f.rtr ? 1 : 0, 1);
        s.push(0, 2);  // r1, r0
    } else {
        s.push(f.id & 0x7FF, 11);
        s.push(f.rtr ? 1 : 0, 1);
        s.push(0, 1);  // IDE: base
        s.push(0, 1);  // r0
    }
    s.push(f.dlc > 8 ? 8 : f.dlc, 4);
    for (int i = 0; i < dataBytes(f); ++i) s.push(f.data[i], 8);
    s.push(canCrc15(s.data(), s.count()), 15);
    return s;
}

}  // namespace

std::uint16_t canCrc15(const std::uint8_t* bits, int count) noexcept {
    std::uint16_t crc = 0;
    for (int i = 0; i < count; ++i) {
        const bool in = (bits[i / 8] & (0x80u >> (i % 8))) != 0;
        const bool next = in != (((crc >> 14) & 1u) != 0);
        crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFF);
        if (next) crc ^= 0x4599;
    }
    return crc;
}

// After five equal bits a transmitter inserts one of the other level; the stuff bit
// itself starts the next run.
int stuffBits(const CanFrame& frame) noexcept {
    const BitString s = stuffedPart(frame);
    int stuffed = 0;
    int run = 0;
    bool level = false;
    for (int i = 0; i < s.count(); ++i) {
        const bool b = s.bit(i);
        if (run > 0 && b == level) {
            ++run;
        } else {
            level = b;
            run = 1;
        }
        if (run == 5) {
            ++stuffed;
            level = !level;  // the stuff bit
            run = 1;
        }
    }
    return stuffed;
}

int frameBits(const CanFrame& frame) noexcept {
    const int header = frame.extended ? 1 + 11 + 1 + 1 + 18 + 1 + 2 + 4 : 1 + 11 + 1 + 1 + 1 + 4;
    return header + 8 * dataBytes(frame) + 15 + kUnstuffedTail + stuffBits(frame);
}

int worstCaseFrameBits(int dlc) noexcept {
    const int n = dlc < 0 ? 0 : (dlc > 8 ? 8 : dlc);
    return 8 * n + 47 + (34 + 8 * n - 1) / 4;
}

}  // namespace exo::hal
