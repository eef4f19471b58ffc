#include "db/migration_stations.h"

namespace exo::db {

void addStations(Connection& c) {
    c.exec(R"sql(
ALTER TABLE audit ADD COLUMN station TEXT;  -- NULL: a row from before version 14
ALTER TABLE audit ADD COLUMN clock TEXT NOT NULL DEFAULT 'station'
  CHECK (clock IN ('station', 'server'));
ALTER TABLE audit ADD COLUMN hash_format INTEGER NOT NULL DEFAULT 1
  CHECK (hash_format IN (1, 2));
ALTER TABLE session ADD COLUMN station TEXT;  -- NULL: a session from before version 14
)sql");
}

void addStationsPostgres(Connection& c) {
    c.exec(R"sql(
ALTER TABLE audit ADD COLUMN station TEXT;
ALTER TABLE audit ADD COLUMN clock TEXT NOT NULL DEFAULT 'station'
  CHECK (clock IN ('station', 'server'));
ALTER TABLE audit ADD COLUMN hash_format BIGINT NOT NULL DEFAULT 1
  CHECK (hash_format IN (1, 2));
ALTER TABLE session ADD COLUMN station TEXT;
-- The head moves as the schema's owner: a station may insert audit rows, never update the
-- head by itself (search_path fixed, as a SECURITY DEFINER function must).
ALTER FUNCTION audit_head_moves() SECURITY DEFINER;
ALTER FUNCTION audit_head_moves() SET search_path FROM CURRENT;
)sql");
}

}  // namespace exo::db
