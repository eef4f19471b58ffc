#pragma once
// The device's side of the CiA 402 state machine (used by the drive emulator): the
// state after a controlword, a fault, or the end of the fault reaction.
#include <cstdint>

#include "hal/cia402/cia402_state.h"

namespace exo::hal::cia402 {

class Device {
  public:
    // Power-up: "Not ready to switch on" passes on to "Switch on disabled" by itself.
    void powerUp() noexcept {
        state_ = State::SwitchOnDisabled;
        last_controlword_ = 0;
    }
    void onControlword(std::uint16_t controlword) noexcept;
    // An internal fault: fault reaction, then Fault (the emulator reacts in one step).
    void raiseFault() noexcept { state_ = State::Fault; }
    // The device's own quick stop (a communication error's first reaction): only from
    // "Operation enabled"; zero torque, still powered.
    void quickStop() noexcept {
        if (state_ == State::OperationEnabled) state_ = State::QuickStopActive;
    }

    State state() const noexcept { return state_; }
    std::uint16_t statusword() const noexcept { return statuswordBits(state_); }
    bool torqueEnabled() const noexcept { return state_ == State::OperationEnabled; }

  private:
    State state_ = State::NotReadyToSwitchOn;
    std::uint16_t last_controlword_ = 0;
};

}  // namespace exo::hal::cia402
