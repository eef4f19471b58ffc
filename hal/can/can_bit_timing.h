#pragma once
// How long a classic CAN frame occupies the wire (ISO 11898-1): its bits, bit stuffing
// included, and the 3-bit intermission after it, so that back-to-back frames are one
// frameBits() apart. Shared by the virtual bus (which delivers each frame that long after
// it won the bus) and the master's bus budget. Real-time safe: no allocation.
//
// Layout of a base frame (11-bit id): SOF, id, RTR, IDE, r0, DLC (4), data (8 * dlc; none
// for a remote frame), CRC (15): the stuffed part; then CRC delimiter, ACK slot, ACK
// delimiter, EOF (7) and intermission (3): 13 bits never stuffed. An extended frame
// (29-bit id) has SRR and IDE after the base id, then the 18-bit extension, RTR, r1, r0.
#include <cstdint>

#include "hal/can/can_frame.h"

namespace exo::hal {

inline constexpr double kDefaultCanBitrate = 1'000'000.0;  // bit/s

// CAN's CRC-15 (x^15 + x^14 + x^10 + x^8 + x^7 + x^4 + x^3 + 1, initial value 0) over
// `count` bits, most significant first, of `bits` (bit i at bits[i / 8] >> (7 - i % 8)).
std::uint16_t canCrc15(const std::uint8_t* bits, int count) noexcept;

// The frame's length on the wire in bits, with the stuff bits its actual content needs.
int frameBits(const CanFrame& frame) noexcept;
// The stuff bits alone (0 .. the worst case).
int stuffBits(const CanFrame& frame) noexcept;
// The longest a base (11-bit id) data frame with `dlc` bytes can be: 8 dlc + 47 bits
// plus the worst-case stuffing floor((34 + 8 dlc - 1) / 4) (Davis et al., 2007); 135
// bits for 8 bytes.
int worstCaseFrameBits(int dlc) noexcept;

// Seconds on a bus of `bitrate` bit/s.
inline double frameSeconds(const CanFrame& frame, double bitrate) noexcept {
    return frameBits(frame) / bitrate;
}

}  // namespace exo::hal
