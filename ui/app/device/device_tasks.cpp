#include "ui/app/device/device_tasks.h"

#include <exception>

namespace exo::ui {

StationCheckOutcome checkStation(const services::StationCheckOptions& options) {
    StationCheckOutcome out;
    try {
        out.result = services::runStationCheck(options);
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    return out;
}

HomingOutcome homeDevice(const services::HomingRequest& request, CommandMailbox& commands) {
    HomingOutcome out;
    try {
        out.record = services::homeDevice(request, commands);
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    return out;
}

}  // namespace exo::ui
