#include "db/migrations.h"

#include <fmt/format.h>

#include "db/commissioning_repository.h"
#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/impedance_reason_schema.h"
#include "db/impedance_schema.h"
#include "db/migration_accounts.h"
#include "db/migration_change_notices.h"
#include "db/migration_end_feel.h"
#include "db/migration_records.h"
#include "db/migration_stations.h"
#include "db/pg_schema.h"
#include "db/statement.h"
#include "db/station_check_repository.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

// Version 1: who is treated and what they do.
void createSubjectsAndExercises(Connection& c) {
    c.exec(R"sql(
CREATE TABLE subject (
  id            INTEGER PRIMARY KEY,
  code          TEXT NOT NULL UNIQUE,  -- pseudonymous: never a name
  sex           TEXT NOT NULL CHECK (sex IN ('F', 'M')),
  birth_year    INTEGER NOT NULL,
  body_mass_kg  REAL NOT NULL,
  height_m      REAL NOT NULL,
  dominant_side TEXT CHECK (dominant_side IN ('left', 'right')),
  -- range of motion the therapist allows, rad; NULL: the device's own limits
  rom_shoulder_min REAL, rom_shoulder_max REAL,
  rom_elbow_min    REAL, rom_elbow_max    REAL,
  notes         TEXT NOT NULL DEFAULT '',
  archived      INTEGER NOT NULL DEFAULT 0 CHECK (archived IN (0, 1)),
  created_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  updated_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE exercise (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  duration_s  REAL NOT NULL CHECK (duration_s > 0),
  ramp_in_s   REAL NOT NULL DEFAULT 0 CHECK (ramp_in_s >= 0),
  start_q1    REAL, start_q2 REAL,  -- rad; NULL: the trajectory's value at t = 0
  is_preset   INTEGER NOT NULL DEFAULT 0 CHECK (is_preset IN (0, 1)),
  notes       TEXT NOT NULL DEFAULT '',
  created_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
-- q_d = A + B sin(omega t + phi), per joint (0 shoulder, 1 elbow)
CREATE TABLE exercise_joint (
  exercise_id INTEGER NOT NULL REFERENCES exercise(id) ON DELETE CASCADE,
  joint       INTEGER NOT NULL CHECK (joint IN (0, 1)),
  a_rad       REAL NOT NULL,
  b_rad       REAL NOT NULL,
  omega_rad_s REAL NOT NULL,
  phi_rad     REAL NOT NULL,
  PRIMARY KEY (exercise_id, joint)
);
)sql");
    ExerciseRecord paper;
    paper.exercise = paperProtocol();
    paper.exercise.name = "paper";
    paper.notes = "Seed 000, section 5.2 (Jebri et al. 2020)";
    paper.is_preset = true;
    insertExerciseRow(c, paper);
}

// Version 2: what happened in each session, at the full rate.
void createSessionsAndLog(Connection& c) {
    c.exec(R"sql(
CREATE TABLE session (
  id                INTEGER PRIMARY KEY,
  subject_id        INTEGER NOT NULL REFERENCES subject(id),
  exercise_id       INTEGER REFERENCES exercise(id) ON DELETE SET NULL,
  exercise_name     TEXT NOT NULL,
  exercise_snapshot TEXT NOT NULL,  -- YAML, the exercise file format
  controller_kind   TEXT NOT NULL,
  config_snapshot   TEXT NOT NULL,  -- YAML: controller, plant and drive parameters
  backend           TEXT NOT NULL,
  realtime          INTEGER NOT NULL CHECK (realtime IN (0, 1)),
  started_at        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  ended_at          TEXT,
  status            TEXT NOT NULL
                    CHECK (status IN ('running', 'completed', 'aborted', 'interrupted')),
  end_reason        TEXT,
  timing_json       TEXT,  -- periods, overruns, wall time
  metrics_json      TEXT,  -- tracking figures (summary JSON of simulate)
  -- who records it: a `running` session whose process is gone was interrupted
  owner_pid         INTEGER,
  owner_boot_id     TEXT
);
CREATE INDEX session_by_status ON session(status);
CREATE INDEX session_by_subject ON session(subject_id);
-- The 1 kHz log, about one second per row; data layout in db/telemetry_chunk_codec.h.
CREATE TABLE telemetry_chunk (
  id             INTEGER PRIMARY KEY,
  session_id     INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
  seq            INTEGER NOT NULL,  -- 0, 1, 2... in time order
  first_cycle    INTEGER NOT NULL,
  sample_count   INTEGER NOT NULL CHECK (sample_count > 0),
  t_first        REAL NOT NULL,
  t_last         REAL NOT NULL,
  layout_version INTEGER NOT NULL,
  data           BLOB NOT NULL,
  UNIQUE (session_id, seq)
);
CREATE TABLE session_event (
  id         INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
  t          REAL NOT NULL,
  code       INTEGER NOT NULL,  -- exo::EventCode
  code_name  TEXT NOT NULL,
  joint      INTEGER,           -- NULL when not joint-specific
  value1     REAL NOT NULL,
  value2     REAL NOT NULL,
  message    TEXT NOT NULL
);
CREATE INDEX session_event_by_session ON session_event(session_id, t);
)sql");
}

// Version 3: what each subject's controller learned, and which set a session started from.
void createLearnedWeights(Connection& c) {
    c.exec(R"sql(
CREATE TABLE learned_weights (
  id              INTEGER PRIMARY KEY,
  subject_id      INTEGER NOT NULL REFERENCES subject(id),
  controller_kind TEXT NOT NULL,
  version         INTEGER NOT NULL CHECK (version >= 1),  -- per subject and kind
  session_id      INTEGER REFERENCES session(id),         -- the session that produced it
  blob            BLOB NOT NULL,  -- core/control/learned_state_blob.h
  created_at      TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  UNIQUE (subject_id, controller_kind, version)
);
ALTER TABLE session ADD COLUMN initial_weights_id INTEGER REFERENCES learned_weights(id);
)sql");
}

// Version 4: the therapist's note on a session, written after it (existing rows get '').
void addSessionNote(Connection& c) {
    c.exec("ALTER TABLE session ADD COLUMN note TEXT NOT NULL DEFAULT ''");
}

// Version 5: a session that a timing fault ended early (the smooth stop, back at rest) is
// neither completed nor aborted. SQLite cannot alter a CHECK constraint; loosening one
// changes nothing stored, so the table's SQL is edited in place, as SQLite documents for
// such changes (ALTER TABLE, "other kinds of table schema changes"): a rebuild would
// cascade-delete every session's log through the foreign keys.
void addEndedEarlyStatus(Connection& c) {
    const std::int64_t schema_version = c.queryInt("PRAGMA schema_version");
    c.exec("PRAGMA writable_schema = ON");
    c.exec(R"sql(
UPDATE sqlite_schema
   SET sql = replace(sql, '''aborted'', ''interrupted'')',
                          '''aborted'', ''interrupted'', ''ended_early'')')
 WHERE type = 'table' AND name = 'session'
)sql");
    c.exec(fmt::format("PRAGMA schema_version = {}", schema_version + 1));
    c.exec("PRAGMA writable_schema = OFF");
    const std::int64_t edited = c.queryInt(
        "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = 'session' AND "
        "sql LIKE '%''ended_early''%'");
    if (edited != 1) throw DbError("the session table's status check was not found to extend");
}

// Version 6: how a session ended as a code with its parameters (db::EndCause), worded by
// the GUI and the reports in the user's language. Older rows keep only their English text.
void addEndCause(Connection& c) {
    c.exec(R"sql(
ALTER TABLE session ADD COLUMN end_code INTEGER;    -- db::EndCode; NULL before version 6
ALTER TABLE session ADD COLUMN end_event INTEGER;   -- exo::EventCode of the ending event
ALTER TABLE session ADD COLUMN end_t REAL;          -- s, the event's time
ALTER TABLE session ADD COLUMN end_joint INTEGER;   -- NULL when not joint-specific
ALTER TABLE session ADD COLUMN end_value1 REAL;
ALTER TABLE session ADD COLUMN end_value2 REAL;
)sql");
}

const Migration kMigrations[] = {
    {1, "subjects and exercises (with the 'paper' preset)", createSubjectsAndExercises},
    {2, "sessions, their 1 kHz log and events", createSessionsAndLog},
    {3, "learned weights per subject and controller", createLearnedWeights},
    {4, "a note on each session", addSessionNote},
    {5, "the session status 'ended_early'", addEndedEarlyStatus},
    {6, "a session's end as a code with its parameters", addEndCause},
    {7, "accounts, who ran each session, the audit trail", addAccountsAndAudit},
    {8, "the session's kind and the joint impedance fitted from its log",
     addSessionKindAndImpedance},  // db/impedance_schema.cpp
    {9, "why a joint was not fitted, as a code with its figures",
     addNotFittedReasonCode},  // db/impedance_reason_schema.cpp
    {10, "the stations' device commissioning records",
     addCommissioning},  // db/commissioning_repository.cpp
    {11, "the status 'stopped', the exercise time delivered and planned, each event's clock",
     addStoppedStatusAndEventClock},  // db/migration_records.cpp
    {12, "the assessment's segments as run and each joint's range at its end-feel torque",
     addEndFeelRangeAndSegments},  // db/migration_end_feel.cpp
    {13, "the stations' checks before their sessions",
     addStationChecks},  // db/station_check_repository.cpp
    {14, "the station of each session and audit row, the audit row's clock and hash format",
     addStations, addStationsPostgres},  // db/migration_stations.cpp
    {15, "the server's change notices to the stations (nothing on SQLite)", addChangeNotices,
     addChangeNoticesPostgres},  // db/migration_change_notices.cpp
};

}  // namespace

std::span<const Migration> migrations() { return kMigrations; }

int latestSchemaVersion() { return kMigrations[std::size(kMigrations) - 1].version; }

int schemaVersion(Connection& connection) {
    if (!connection.isServer()) return static_cast<int>(connection.queryInt("PRAGMA user_version"));
    if (connection.queryInt("SELECT count(*) FROM pg_tables WHERE schemaname = current_schema() "
                            "AND tablename = 'schema_version'") == 0) {
        return 0;
    }
    return static_cast<int>(connection.queryInt("SELECT version FROM schema_version WHERE id = 1"));
}

namespace {

int migrateServer(Connection& connection, int target) {
    int version = schemaVersion(connection);
    if (version == 0 && target > 0) {
        if (target < kFirstPostgresSchemaVersion) {
            throw DbError(fmt::format(
                "database '{}': a server database is created at schema version {}, not {}",
                connection.path(), kFirstPostgresSchemaVersion, target));
        }
        Transaction tx(connection);
        try {
            createPostgresSchema(connection);
        } catch (const std::exception& e) {
            throw DbError(
                fmt::format("database '{}': creating the schema (version {}) failed, "
                            "the database stays empty: {}",
                            connection.path(), kFirstPostgresSchemaVersion, e.what()));
        }
        tx.commit();
        version = pgSchemaVersion();
    }
    for (const Migration& m : kMigrations) {
        if (m.version <= version || m.version > target) continue;
        if (!m.apply_postgres) {
            throw DbError(fmt::format(
                "database '{}': migration {} ({}) has no PostgreSQL form; the database stays at "
                "version {}",
                connection.path(), m.version, m.description, version));
        }
        Transaction tx(connection);
        try {
            m.apply_postgres(connection);
        } catch (const std::exception& e) {
            throw DbError(
                fmt::format("database '{}': migration to version {} ({}) failed, the "
                            "database stays at version {}: {}",
                            connection.path(), m.version, m.description, version, e.what()));
        }
        connection.prepare("UPDATE schema_version SET version = ? WHERE id = 1")
            .bind(1, m.version)
            .run();
        tx.commit();
        version = m.version;
    }
    return version;
}

}  // namespace

int migrate(Connection& connection, int target) {
    if (connection.isServer()) return migrateServer(connection, target);
    int version = schemaVersion(connection);
    for (const Migration& m : kMigrations) {
        if (m.version <= version || m.version > target) continue;
        Transaction tx(connection);
        try {
            m.apply(connection);
        } catch (const std::exception& e) {
            throw DbError(
                fmt::format("database '{}': migration to version {} ({}) failed, the "
                            "file stays at version {}: {}",
                            connection.path(), m.version, m.description, version, e.what()));
        }
        if (version == 0)
            connection.exec(fmt::format("PRAGMA application_id = {}", kApplicationId));
        connection.exec(fmt::format("PRAGMA user_version = {}", m.version));
        tx.commit();
        version = m.version;
    }
    return version;
}

}  // namespace exo::db
