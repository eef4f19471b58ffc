#include "db/migration_records.h"

#include <fmt/format.h>

#include "db/db_error.h"

namespace exo::db {

void addStoppedStatusAndEventClock(Connection& c) {
    // As in version 5: loosening the status CHECK in place changes nothing stored, where a
    // rebuild of the table would cascade-delete every session's log.
    const std::int64_t schema_version = c.queryInt("PRAGMA schema_version");
    c.exec("PRAGMA writable_schema = ON");
    c.exec(R"sql(
UPDATE sqlite_schema
   SET sql = replace(sql, '''interrupted'', ''ended_early'')',
                          '''interrupted'', ''ended_early'', ''stopped'')')
 WHERE type = 'table' AND name = 'session'
)sql");
    c.exec(fmt::format("PRAGMA schema_version = {}", schema_version + 1));
    c.exec("PRAGMA writable_schema = OFF");
    const std::int64_t edited = c.queryInt(
        "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = 'session' AND "
        "sql LIKE '%''stopped''%'");
    if (edited != 1) throw DbError("the session table's status check was not found to extend");
    c.exec(R"sql(
-- s of the exercise's own clock: reached when the session ended, and planned. NULL before 11.
ALTER TABLE session ADD COLUMN exercise_delivered_s REAL;
ALTER TABLE session ADD COLUMN exercise_planned_s REAL;
-- The event's exercise clock; NULL before version 11 (such an event is told by its t).
ALTER TABLE session_event ADD COLUMN tau REAL;
ALTER TABLE session_event ADD COLUMN phase INTEGER;        -- exo::ClockPhase
ALTER TABLE session_event ADD COLUMN phase_elapsed REAL;   -- s since the phase began
)sql");
}

}  // namespace exo::db
