#include "ui/app/session/drive_state_text.h"

#include "hal/cia402/cia402_state.h"

namespace exo::ui {

QString DriveStateText::state(std::uint16_t statusword) {
    using hal::cia402::State;
    switch (hal::cia402::decodeStatusword(statusword)) {
        case State::NotReadyToSwitchOn:
            return tr("not ready");
        case State::SwitchOnDisabled:
            return tr("off");
        case State::ReadyToSwitchOn:
            return tr("ready (no torque)");
        case State::SwitchedOn:
            return tr("switched on (no torque)");
        case State::OperationEnabled:
            return tr("enabled");
        case State::QuickStopActive:
            return tr("quick stop");
        case State::FaultReactionActive:
            return tr("stopping on a fault");
        case State::Fault:
            return tr("FAULT");
    }
    return tr("not ready");
}

QString DriveStateText::drives(const std::array<std::uint16_t, kJoints>& sw) {
    return tr("shoulder: %1 · elbow: %2").arg(state(sw[0]), state(sw[1]));
}

}  // namespace exo::ui
