#pragma once
// CiA 402 drive states as decoded from the statusword (0x6041), and the controlword
// (0x6040) commands that move between them.
#include <cstdint>

namespace exo::hal::cia402 {

enum class State : std::uint8_t {
    NotReadyToSwitchOn,
    SwitchOnDisabled,
    ReadyToSwitchOn,
    SwitchedOn,
    OperationEnabled,
    QuickStopActive,
    FaultReactionActive,
    Fault,
};

// Controlword commands (bits 0-3 and 7).
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;  // also "disable operation"
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kFaultReset = 0x0080;  // acts on the rising edge of bit 7

// Statusword bits.
inline constexpr std::uint16_t kStatusReadyToSwitchOn = 0x0001;
inline constexpr std::uint16_t kStatusSwitchedOn = 0x0002;
inline constexpr std::uint16_t kStatusOperationEnabled = 0x0004;
inline constexpr std::uint16_t kStatusFault = 0x0008;
inline constexpr std::uint16_t kStatusVoltageEnabled = 0x0010;
inline constexpr std::uint16_t kStatusQuickStop = 0x0020;  // 0 = quick stop active
inline constexpr std::uint16_t kStatusSwitchOnDisabled = 0x0040;

constexpr State decodeStatusword(std::uint16_t sw) {
    if ((sw & 0x4F) == 0x00) return State::NotReadyToSwitchOn;
    if ((sw & 0x4F) == 0x40) return State::SwitchOnDisabled;
    if ((sw & 0x6F) == 0x21) return State::ReadyToSwitchOn;
    if ((sw & 0x6F) == 0x23) return State::SwitchedOn;
    if ((sw & 0x6F) == 0x27) return State::OperationEnabled;
    if ((sw & 0x6F) == 0x07) return State::QuickStopActive;
    if ((sw & 0x4F) == 0x0F) return State::FaultReactionActive;
    if ((sw & 0x4F) == 0x08) return State::Fault;
    return State::NotReadyToSwitchOn;  // a pattern the standard does not define
}

// The state bits a device reports in each state (voltage-enabled bit set when powered).
constexpr std::uint16_t statuswordBits(State s) {
    switch (s) {
        case State::NotReadyToSwitchOn:
            return 0x0000;
        case State::SwitchOnDisabled:
            return 0x0040;
        case State::ReadyToSwitchOn:
            return 0x0021;
        case State::SwitchedOn:
            return 0x0033;
        case State::OperationEnabled:
            return 0x0037;
        case State::QuickStopActive:
            return 0x0017;
        case State::FaultReactionActive:
            return 0x001F;
        case State::Fault:
            return 0x0008;
    }
    return 0;
}

constexpr bool isFault(State s) { return s == State::Fault || s == State::FaultReactionActive; }

const char* stateName(State s) noexcept;

}  // namespace exo::hal::cia402
