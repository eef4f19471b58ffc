#include "hal/cia402/cia402_state.h"

namespace exo::hal::cia402 {

const char* stateName(State s) noexcept {
    switch (s) {
        case State::NotReadyToSwitchOn:
            return "Not ready to switch on";
        case State::SwitchOnDisabled:
            return "Switch on disabled";
        case State::ReadyToSwitchOn:
            return "Ready to switch on";
        case State::SwitchedOn:
            return "Switched on";
        case State::OperationEnabled:
            return "Operation enabled";
        case State::QuickStopActive:
            return "Quick stop active";
        case State::FaultReactionActive:
            return "Fault reaction active";
        case State::Fault:
            return "Fault";
    }
    return "unknown";
}

}  // namespace exo::hal::cia402
