#include "db/impedance_reason_schema.h"

namespace exo::db {

void addNotFittedReasonCode(Connection& c) {
    // The codes are db::NotFittedCode's: 0 fitted, 1 text only (the rows before version 9).
    // The figures are NULL where the code has none.
    c.exec(R"sql(
ALTER TABLE session_impedance_joint ADD COLUMN why_not_code INTEGER NOT NULL DEFAULT 0
  CHECK (why_not_code >= 0);
ALTER TABLE session_impedance_joint ADD COLUMN why_not_measured REAL;
ALTER TABLE session_impedance_joint ADD COLUMN why_not_needed REAL;
UPDATE session_impedance_joint SET why_not_code = 1 WHERE fitted = 0;
)sql");
}

}  // namespace exo::db
