#pragma once
// What the Device page runs off the GUI thread (in a BackgroundTask), Qt-free: the station
// check (services/station) and the device's homing (services/device). Each catches what it
// throws into its result, in English from the layers below. The station check only reads the
// interface and asks the drives who they are; the homing moves the device, with nobody in it.
#include <optional>
#include <string>

#include "core/runtime/command_mailbox.h"
#include "services/device/device_homing.h"
#include "services/station/station_check.h"

namespace exo::ui {

struct StationCheckOutcome {
    std::optional<services::StationCheckResult> result;
    std::string error;
};

StationCheckOutcome checkStation(const services::StationCheckOptions& options);

struct HomingOutcome {
    std::optional<services::CommissioningRecord> record;  // none: it could not start
    std::string error;
};

HomingOutcome homeDevice(const services::HomingRequest& request, CommandMailbox& commands);

}  // namespace exo::ui
