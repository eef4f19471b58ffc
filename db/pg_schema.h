#pragma once
// The schema in PostgreSQL's dialect, as the SQLite migrations build it at one version
// (pgSchemaVersion()): a server database is created at that version in one transaction,
// its version kept in the one-row table schema_version (SQLite: PRAGMA user_version).
#include "db/connection.h"

namespace exo::db {

// The version createPostgresSchema builds: the SQLite migrations' latest.
int pgSchemaVersion();

// Creates every table, index and trigger, the 'paper' preset and the pseudo-user of the
// rows before accounts, and schema_version; in the caller's transaction.
void createPostgresSchema(Connection& c);

// The text of the current UTC time as SQLite's strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
// writes it ("2026-12-24T21:30:05.123Z"), as an SQL expression of PostgreSQL.
inline constexpr const char* kPgUtcNowSql =
    R"sql(to_char(statement_timestamp() AT TIME ZONE 'utc', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"'))sql";

}  // namespace exo::db
