#pragma once
// A station check kept in the database (db/station_check_repository.h), and read back for the
// Device page: the date, the headline figures and the findings as data.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/connection.h"
#include "db/station_check_repository.h"
#include "services/station/station_check.h"

namespace exo::services {

std::int64_t storeStationCheck(db::Connection& c, const StationCheckResult& result,
                               std::optional<std::int64_t> user_id);

// What the Device page shows of a stored check.
struct StoredStationCheck {
    db::StationCheckRow row;
    std::vector<Finding> findings;
    int priority = 0;  // SCHED_FIFO priority the check's loop got (0: none)
    std::string scheduling_advice;
};
std::optional<StoredStationCheck> latestStationCheck(db::Connection& c, const std::string& station);

}  // namespace exo::services
