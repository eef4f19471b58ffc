#include "hal/cia402/cia402_driver.h"

namespace exo::hal::cia402 {

void Driver::setTarget(Target target, double now) noexcept {
    target_ = target;
    since_ = now;
    reached_ = have_state_ && isTarget(state_);
    timed_out_ = false;
}

bool Driver::isTarget(State s) const noexcept {
    switch (target_) {
        case Target::SwitchOnDisabled:
            return s == State::SwitchOnDisabled || s == State::Fault;
        case Target::ReadyToSwitchOn:
            return s == State::ReadyToSwitchOn;
        case Target::SwitchedOn:
            return s == State::SwitchedOn;
        case Target::OperationEnabled:
            return s == State::OperationEnabled;
        case Target::QuickStop:
            return s == State::QuickStopActive || s == State::SwitchOnDisabled || s == State::Fault;
    }
    return false;
}

std::uint16_t Driver::commandFor(State s) noexcept {
    const bool needs_power = target_ == Target::ReadyToSwitchOn || target_ == Target::SwitchedOn ||
                             target_ == Target::OperationEnabled;
    switch (s) {
        case State::NotReadyToSwitchOn:
        case State::FaultReactionActive:
            return kDisableVoltage;  // the drive moves on by itself
        case State::Fault:
            if (!needs_power) return kDisableVoltage;
            // Alternate so that bit 7 rises every other cycle until the fault clears.
            return last_command_ == kFaultReset ? kDisableVoltage : kFaultReset;
        case State::QuickStopActive:
            return target_ == Target::QuickStop ? kQuickStop : kDisableVoltage;
        default:
            break;
    }
    switch (target_) {
        case Target::SwitchOnDisabled:
            return kDisableVoltage;
        case Target::QuickStop:
            return s == State::OperationEnabled ? kQuickStop : kDisableVoltage;
        case Target::ReadyToSwitchOn:
            return kShutdown;
        case Target::SwitchedOn:
            return s == State::SwitchOnDisabled ? kShutdown : kSwitchOn;
        case Target::OperationEnabled:
            if (s == State::SwitchOnDisabled) return kShutdown;
            if (s == State::ReadyToSwitchOn) return kSwitchOn;
            return kEnableOperation;
    }
    return kDisableVoltage;
}

std::uint16_t Driver::update(std::uint16_t statusword, double now) noexcept {
    const State s = decodeStatusword(statusword);
    if (!have_state_ || s != state_) {
        since_ = now;
        have_state_ = true;
        state_ = s;
    }
    reached_ = isTarget(s);
    if (!reached_ && now - since_ > timeout_s_) {
        if (!timed_out_) stuck_in_ = s;
        timed_out_ = true;
    }
    last_command_ = commandFor(s);
    return last_command_;
}

}  // namespace exo::hal::cia402
