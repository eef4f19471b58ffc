#pragma once
// A classic CAN 2.0 frame, independent of the transport (SocketCAN or the virtual bus).
#include <array>
#include <cstdint>

namespace exo::hal {

struct CanFrame {
    std::uint32_t id = 0;  // 11-bit standard identifier (29-bit when extended)
    std::uint8_t dlc = 0;  // 0..8 data bytes
    bool extended = false;
    bool rtr = false;
    bool error = false;  // an error frame (SocketCAN CAN_ERR_FLAG); id holds the class
    std::array<std::uint8_t, 8> data{};
    double timestamp = 0.0;  // s, receive time, set by the transport on its clock()
};

}  // namespace exo::hal
