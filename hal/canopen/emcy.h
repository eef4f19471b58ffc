#pragma once
// EMCY frames (CiA 301 7.2.7): error code (UINT16), error register (UINT8) and five
// manufacturer bytes; decoded to text without allocating.
#include <array>
#include <cstdint>
#include <optional>

#include "hal/can/can_frame.h"

namespace exo::hal::canopen {

struct EmcyMessage {
    int node = 0;
    std::uint16_t error_code = 0;
    std::uint8_t error_register = 0;
    std::array<std::uint8_t, 5> vendor{};

    // Error code 0x0000 reports that an error was reset: not a new fault.
    bool isErrorReset() const noexcept { return error_code == 0; }
};

// Nothing when the frame is not 8 bytes (a malformed EMCY).
std::optional<EmcyMessage> decodeEmcy(const CanFrame& frame) noexcept;
CanFrame encodeEmcy(int node, std::uint16_t error_code, std::uint8_t error_register) noexcept;

// Text of the common CiA 301 / CiA 402 error codes and the EPOS2-specific ones, by
// exact code first, then by error class (upper byte).
const char* emcyErrorText(std::uint16_t error_code) noexcept;

// Common codes.
inline constexpr std::uint16_t kEmcyGeneric = 0x1000;
inline constexpr std::uint16_t kEmcyOverCurrent = 0x2310;
inline constexpr std::uint16_t kEmcyFollowingError = 0x8611;
// CiA 301 "life guard error or heartbeat error"; the EPOS2 sends it when a heartbeat it
// consumes (0x1016) times out.
inline constexpr std::uint16_t kEmcyHeartbeatError = 0x8130;

}  // namespace exo::hal::canopen
