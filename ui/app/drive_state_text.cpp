#include "ui/app/drive_state_text.h"

#include <QCoreApplication>

#include "hal/cia402/cia402_state.h"

namespace exo::ui {

QString driveStateText(std::uint16_t statusword) {
    using hal::cia402::State;
    const auto tr = [](const char* text) {
        return QCoreApplication::translate("exo::ui::DriveState", text);
    };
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

QString drivesText(const std::array<std::uint16_t, kJoints>& sw) {
    return QCoreApplication::translate("exo::ui::DriveState", "shoulder: %1 · elbow: %2")
        .arg(driveStateText(sw[0]), driveStateText(sw[1]));
}

}  // namespace exo::ui
