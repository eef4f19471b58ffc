#pragma once
// The station checks (schema 13; 11 and 12 are another branch's, landing in parallel): each
// check before a session on this station (services/station/station_check.h), with its date,
// who was logged in, its headline figures and the whole result as JSON. The Device page shows
// the newest; nothing refuses a session on it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/connection.h"

namespace exo::db {

struct StationCheckRow {
    std::int64_t id = 0;
    std::string station;
    std::string checked_at;  // UTC, ISO 8601 (the check's own time)
    std::optional<std::int64_t> user_id;
    std::string backend;  // "" without a CAN part
    bool ok = false;      // nothing found
    double wakeup_p99_us = 0.0;
    double longest_gap_ms = 0.0;
    bool realtime = false;       // SCHED_FIFO in effect
    bool memory_locked = false;  // the loop's memory locked
    std::string result_json;
};

void addStationChecks(Connection& c);  // the migration to schema 13

class StationCheckRepository {
  public:
    explicit StationCheckRepository(Connection& c) : c_(c) {}

    std::int64_t insert(const StationCheckRow& row);
    std::optional<StationCheckRow> latest(const std::string& station);
    std::vector<StationCheckRow> list(const std::string& station, int limit = 50);

  private:
    Connection& c_;
};

}  // namespace exo::db
