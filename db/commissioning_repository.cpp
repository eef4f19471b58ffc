#include "db/commissioning_repository.h"

#include "db/statement.h"

namespace exo::db {

void addCommissioning(Connection& c) {
    c.exec(R"sql(
CREATE TABLE commissioning (
  id                   INTEGER PRIMARY KEY,
  station              TEXT NOT NULL,
  backend              TEXT NOT NULL,
  created_at           TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  user_id              INTEGER NOT NULL REFERENCES account(id),
  ok                   INTEGER NOT NULL CHECK (ok IN (0, 1)),
  outcome              TEXT NOT NULL,
  no_patient_confirmed TEXT NOT NULL CHECK (no_patient_confirmed <> ''),
  shoulder_serial      INTEGER NOT NULL,
  elbow_serial         INTEGER NOT NULL,
  record               TEXT NOT NULL  -- JSON: services/device/commissioning.h
);
CREATE INDEX commissioning_by_station ON commissioning(station, backend, id);
)sql");
}

namespace {

constexpr const char* kColumns =
    "id, station, backend, created_at, user_id, ok, outcome, no_patient_confirmed, "
    "shoulder_serial, elbow_serial, record";

CommissioningRow rowOf(const Statement& s) {
    CommissioningRow r;
    r.id = s.getInt(0);
    r.station = s.getText(1);
    r.backend = s.getText(2);
    r.created_at = s.getText(3);
    r.user_id = s.getInt(4);
    r.ok = s.getInt(5) != 0;
    r.outcome = s.getText(6);
    r.no_patient_confirmed = s.getText(7);
    r.shoulder_serial = static_cast<std::uint32_t>(s.getInt(8));
    r.elbow_serial = static_cast<std::uint32_t>(s.getInt(9));
    r.record_json = s.getText(10);
    return r;
}

}  // namespace

std::int64_t CommissioningRepository::insert(const CommissioningRow& r) {
    c_.prepare(
          "INSERT INTO commissioning (station, backend, user_id, ok, outcome, "
          "no_patient_confirmed, shoulder_serial, elbow_serial, record) VALUES (?, ?, ?, ?, ?, ?, "
          "?, ?, ?)")
        .bind(1, r.station)
        .bind(2, r.backend)
        .bind(3, r.user_id)
        .bind(4, r.ok ? 1 : 0)
        .bind(5, r.outcome)
        .bind(6, r.no_patient_confirmed)
        .bind(7, static_cast<std::int64_t>(r.shoulder_serial))
        .bind(8, static_cast<std::int64_t>(r.elbow_serial))
        .bind(9, r.record_json)
        .run();
    return c_.lastInsertId();
}

std::optional<CommissioningRow> CommissioningRepository::latestGood(const std::string& station,
                                                                    const std::string& backend) {
    Statement s = c_.prepare(std::string("SELECT ") + kColumns +
                             " FROM commissioning WHERE station = ? AND backend = ? AND ok = 1 "
                             "ORDER BY id DESC LIMIT 1");
    s.bind(1, station).bind(2, backend);
    if (!s.step()) return std::nullopt;
    return rowOf(s);
}

std::vector<CommissioningRow> CommissioningRepository::list(const std::string& station) {
    Statement s = c_.prepare(std::string("SELECT ") + kColumns +
                             " FROM commissioning WHERE station = ? ORDER BY id DESC");
    s.bind(1, station);
    std::vector<CommissioningRow> rows;
    while (s.step()) rows.push_back(rowOf(s));
    return rows;
}

}  // namespace exo::db
