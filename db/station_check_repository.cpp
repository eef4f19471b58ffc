#include "db/station_check_repository.h"

#include "db/statement.h"

namespace exo::db {

void addStationChecks(Connection& c) {
    c.exec(R"sql(
CREATE TABLE station_check (
  id             INTEGER PRIMARY KEY,
  station        TEXT NOT NULL,
  checked_at     TEXT NOT NULL,
  user_id        INTEGER REFERENCES account(id),
  backend        TEXT NOT NULL,
  ok             INTEGER NOT NULL CHECK (ok IN (0, 1)),
  wakeup_p99_us  REAL NOT NULL,
  longest_gap_ms REAL NOT NULL,
  realtime       INTEGER NOT NULL CHECK (realtime IN (0, 1)),
  memory_locked  INTEGER NOT NULL CHECK (memory_locked IN (0, 1)),
  result         TEXT NOT NULL  -- JSON: services/station/station_check.h
);
CREATE INDEX station_check_by_station ON station_check(station, id);
)sql");
}

namespace {

constexpr const char* kColumns =
    "id, station, checked_at, user_id, backend, ok, wakeup_p99_us, longest_gap_ms, realtime, "
    "memory_locked, result";

StationCheckRow rowOf(const Statement& s) {
    StationCheckRow r;
    r.id = s.getInt(0);
    r.station = s.getText(1);
    r.checked_at = s.getText(2);
    r.user_id = s.getOptionalInt(3);
    r.backend = s.getText(4);
    r.ok = s.getInt(5) != 0;
    r.wakeup_p99_us = s.getDouble(6);
    r.longest_gap_ms = s.getDouble(7);
    r.realtime = s.getInt(8) != 0;
    r.memory_locked = s.getInt(9) != 0;
    r.result_json = s.getText(10);
    return r;
}

}  // namespace

std::int64_t StationCheckRepository::insert(const StationCheckRow& r) {
    c_.prepare(
          "INSERT INTO station_check (station, checked_at, user_id, backend, ok, wakeup_p99_us, "
          "longest_gap_ms, realtime, memory_locked, result) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, "
          "?)")
        .bind(1, r.station)
        .bind(2, r.checked_at)
        .bind(3, r.user_id)
        .bind(4, r.backend)
        .bind(5, r.ok ? 1 : 0)
        .bind(6, r.wakeup_p99_us)
        .bind(7, r.longest_gap_ms)
        .bind(8, r.realtime ? 1 : 0)
        .bind(9, r.memory_locked ? 1 : 0)
        .bind(10, r.result_json)
        .run();
    return c_.lastInsertId();
}

std::optional<StationCheckRow> StationCheckRepository::latest(const std::string& station) {
    Statement s = c_.prepare(std::string("SELECT ") + kColumns +
                             " FROM station_check WHERE station = ? ORDER BY id DESC LIMIT 1");
    s.bind(1, station);
    if (!s.step()) return std::nullopt;
    return rowOf(s);
}

std::vector<StationCheckRow> StationCheckRepository::list(const std::string& station, int limit) {
    Statement s = c_.prepare(std::string("SELECT ") + kColumns +
                             " FROM station_check WHERE station = ? ORDER BY id DESC LIMIT ?");
    s.bind(1, station).bind(2, limit);
    std::vector<StationCheckRow> out;
    while (s.step()) out.push_back(rowOf(s));
    return out;
}

}  // namespace exo::db
