#pragma once
// The role the stations connect as on a clinic server. The README's server set-up creates a
// NOLOGIN group role `exorehab_station` and one login role per station in it; the database
// belongs to another role (the owner), who creates and migrates the schema. Each time the
// owner opens the database, the group is granted what a station needs and nothing more on
// the audit trail: it may read and append rows, never UPDATE, DELETE or TRUNCATE them, nor
// move the chain's head itself (a SECURITY DEFINER trigger does, schema 14). The triggers that
// refuse edits stay for the owner; a superuser can get past both, which is what the chain and
// its witnessed heads (db/audit_witness.h) are for.
#include <string>

#include "db/connection.h"

namespace exo::db {

inline constexpr const char* kStationRole = "exorehab_station";

// On a server, when the connected role owns the schema's tables and `exorehab_station`
// exists: grants it the stations' privileges (again: idempotent, and it covers tables that
// later migrations added). Returns whether it did. A file, a station's own connection, or a
// server without that role: nothing (false).
bool grantStationRole(Connection& connection);

}  // namespace exo::db
