#include "db/impedance_schema.h"

namespace exo::db {

void addSessionKindAndImpedance(Connection& c) {
    c.exec(R"sql(
-- Rows from before version 8 were all ordinary exercise sessions.
ALTER TABLE session ADD COLUMN kind TEXT NOT NULL DEFAULT 'exercise'
  CHECK (kind IN ('exercise', 'assessment'));
-- One fit per session (a later fit of the same session replaces it).
CREATE TABLE session_impedance (
  session_id        INTEGER PRIMARY KEY REFERENCES session(id) ON DELETE CASCADE,
  from_assessment   INTEGER NOT NULL CHECK (from_assessment IN (0, 1)),
  estimator_version INTEGER NOT NULL CHECK (estimator_version >= 1),
  computed_at       TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
-- Per joint (0 shoulder, 1 elbow), SI units: N m/rad, N m s/rad, rad, N m s/rad, rad/s.
-- Each figure with its 95 % interval; all NULL when the joint could not be fitted (why_not).
CREATE TABLE session_impedance_joint (
  session_id  INTEGER NOT NULL REFERENCES session_impedance(session_id) ON DELETE CASCADE,
  joint       INTEGER NOT NULL CHECK (joint IN (0, 1)),
  fitted      INTEGER NOT NULL CHECK (fitted IN (0, 1)),
  why_not     TEXT NOT NULL DEFAULT '',
  stiffness REAL, stiffness_low REAL, stiffness_high REAL,
  damping REAL, damping_low REAL, damping_high REAL,
  rest_angle REAL, rest_angle_low REAL, rest_angle_high REAL,
  reflex_gain REAL, reflex_gain_low REAL, reflex_gain_high REAL,
  reflex_threshold REAL, reflex_threshold_low REAL, reflex_threshold_high REAL,
  r2          REAL,
  catch_angle REAL,  -- rad, the Tardieu-style catch; NULL when there is none
  samples     INTEGER NOT NULL CHECK (samples >= 0),
  single_speed_band INTEGER NOT NULL CHECK (single_speed_band IN (0, 1)),
  PRIMARY KEY (session_id, joint),
  CHECK (fitted = 0 OR (stiffness IS NOT NULL AND damping IS NOT NULL AND r2 IS NOT NULL)),
  CHECK (fitted = 1 OR why_not <> '')
);
)sql");
}

}  // namespace exo::db
