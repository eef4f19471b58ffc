#include "db/migration_end_feel.h"

namespace exo::db {

void addEndFeelRangeAndSegments(Connection& c) {
    c.exec(R"sql(
-- Where each slow stretch toward each end stopped, rad (mean), why (exo::StretchEnd: 0 the
-- edge of the allowed range, 1 the end-feel torque, 2 the drive near its limit) and the
-- tissue's resistance there, N m; NULL for an ordinary session and before version 12.
ALTER TABLE session_impedance_joint ADD COLUMN rom_low REAL;
ALTER TABLE session_impedance_joint ADD COLUMN rom_low_end INTEGER;
ALTER TABLE session_impedance_joint ADD COLUMN rom_low_torque REAL;
ALTER TABLE session_impedance_joint ADD COLUMN rom_high REAL;
ALTER TABLE session_impedance_joint ADD COLUMN rom_high_end INTEGER;
ALTER TABLE session_impedance_joint ADD COLUMN rom_high_torque REAL;
ALTER TABLE session_impedance_joint ADD COLUMN rom_end_feel_torque REAL;  -- N m
ALTER TABLE session_impedance_joint ADD COLUMN why_not_torque REAL;       -- too_stiff's, N m
-- An assessment's segments as it ran them, s of the exercise's clock.
CREATE TABLE assessment_segment (
  session_id INTEGER NOT NULL REFERENCES session(id) ON DELETE CASCADE,
  seq        INTEGER NOT NULL,
  joint      INTEGER NOT NULL CHECK (joint IN (-1, 0, 1)),  -- -1: a transit
  band       TEXT NOT NULL CHECK (band IN ('slow', 'fast', 'hold', 'transit')),
  start_s    REAL NOT NULL,
  end_s      REAL NOT NULL,
  velocity   REAL NOT NULL,  -- rad/s, signed
  ended_by   INTEGER NOT NULL DEFAULT 0,  -- exo::StretchEnd
  PRIMARY KEY (session_id, seq)
);
)sql");
}

}  // namespace exo::db
