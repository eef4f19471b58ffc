#include "hal/cia402/cia402_device.h"

namespace exo::hal::cia402 {

void Device::onControlword(std::uint16_t cw) noexcept {
    const bool reset_edge = (cw & 0x80) != 0 && (last_controlword_ & 0x80) == 0;
    last_controlword_ = cw;
    if (state_ == State::Fault) {
        if (reset_edge) state_ = State::SwitchOnDisabled;
        return;
    }
    if (state_ == State::FaultReactionActive || state_ == State::NotReadyToSwitchOn) return;
    const bool enable_voltage = (cw & 0x02) != 0;
    const bool quick_stop_off = (cw & 0x04) != 0;  // bit 2 = 0 requests quick stop
    const bool switch_on = (cw & 0x01) != 0;
    const bool enable_operation = (cw & 0x08) != 0;
    if (!enable_voltage) {  // disable voltage: from any powered state
        state_ = State::SwitchOnDisabled;
        return;
    }
    if (!quick_stop_off) {  // quick stop
        state_ =
            state_ == State::OperationEnabled ? State::QuickStopActive : State::SwitchOnDisabled;
        return;
    }
    switch (state_) {
        case State::SwitchOnDisabled:
            if (!switch_on) state_ = State::ReadyToSwitchOn;  // shutdown
            break;
        case State::ReadyToSwitchOn:
            if (switch_on) state_ = enable_operation ? State::OperationEnabled : State::SwitchedOn;
            break;
        case State::SwitchedOn:
            if (!switch_on)
                state_ = State::ReadyToSwitchOn;
            else if (enable_operation)
                state_ = State::OperationEnabled;
            break;
        case State::OperationEnabled:
            if (!switch_on)
                state_ = State::ReadyToSwitchOn;
            else if (!enable_operation)
                state_ = State::SwitchedOn;
            break;
        case State::QuickStopActive:
            break;  // only "disable voltage" leaves quick stop (handled above)
        default:
            break;
    }
}

}  // namespace exo::hal::cia402
