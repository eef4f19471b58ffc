#include "db/pg_station_role.h"

#include <fmt/format.h>

namespace exo::db {

bool grantStationRole(Connection& c) {
    if (!c.isServer()) return false;
    if (c.queryInt(
            fmt::format("SELECT count(*) FROM pg_roles WHERE rolname = '{}'", kStationRole)) == 0 ||
        c.queryInt("SELECT count(*) FROM pg_tables WHERE schemaname = current_schema() AND "
                   "tablename = 'audit' AND tableowner = current_user") == 0) {
        return false;
    }
    // The schema's name is an identifier: quoted as one (quote_ident).
    c.exec(fmt::format(R"sql(
DO $$
DECLARE s text := quote_ident(current_schema());
BEGIN
  EXECUTE 'GRANT USAGE ON SCHEMA ' || s || ' TO {0}';
  EXECUTE 'GRANT SELECT, INSERT, UPDATE, DELETE ON ALL TABLES IN SCHEMA ' || s || ' TO {0}';
  EXECUTE 'GRANT USAGE, SELECT ON ALL SEQUENCES IN SCHEMA ' || s || ' TO {0}';
END $$;
REVOKE UPDATE, DELETE, TRUNCATE ON audit, audit_head FROM {0};
REVOKE INSERT ON audit_head FROM {0};
REVOKE INSERT, UPDATE, DELETE, TRUNCATE ON schema_version FROM {0};
REVOKE UPDATE, DELETE, TRUNCATE ON audit, audit_head FROM PUBLIC;
)sql",
                       kStationRole));
    return true;
}

}  // namespace exo::db
