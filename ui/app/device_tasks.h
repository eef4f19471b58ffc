#pragma once
// What the Device page runs off the GUI thread (in a BackgroundTask), Qt-free: the station
// check (services/station). It catches what it throws into its result, in English from the
// layers below. Nothing here drives the device: the station check only reads the interface
// and asks the drives who they are.
#include <optional>
#include <string>

#include "services/station/station_check.h"

namespace exo::ui {

struct StationCheckOutcome {
    std::optional<services::StationCheckResult> result;
    std::string error;
};

StationCheckOutcome checkStation(const services::StationCheckOptions& options);

}  // namespace exo::ui
