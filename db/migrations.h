#pragma once
// The schema, as an ordered list of migrations: migration N takes a file from
// PRAGMA user_version N-1 to N, in one transaction, so a failure leaves the file at
// N-1. The first also stamps PRAGMA application_id, which tells our files from others.
//
// Two engines, one schema version. A PostgreSQL database starts at version 13, built in
// one transaction by db/pg_schema.cpp (the same tables, constraints, indexes and triggers
// in PostgreSQL's dialect), its version in the one-row table schema_version.
// EVERY MIGRATION AFTER VERSION 13 IS WRITTEN FOR BOTH ENGINES: `apply` for SQLite and
// `apply_postgres` for a server; migrate() refuses to take a server past a migration
// that has no `apply_postgres`.
#include <cstdint>
#include <functional>
#include <span>

#include "db/connection.h"

namespace exo::db {

inline constexpr std::int32_t kApplicationId = 0x45584F52;  // "EXOR"

struct Migration {
    int version;
    const char* description;
    std::function<void(Connection&)> apply;
    // The same change in PostgreSQL's dialect; required for every version above 13.
    std::function<void(Connection&)> apply_postgres = {};
};

// The first version a server database is created at (db/pg_schema.cpp).
inline constexpr int kFirstPostgresSchemaVersion = 13;

// The schema version of the database: PRAGMA user_version, or a server's schema_version
// row (0: an empty database).
int schemaVersion(Connection& connection);

std::span<const Migration> migrations();
int latestSchemaVersion();

// Applies the migrations above the file's version, up to `target` (tests build
// earlier versions with it; a server database is built at kFirstPostgresSchemaVersion or
// later, never earlier). Returns the version the file is at afterwards.
int migrate(Connection& connection, int target = latestSchemaVersion());

}  // namespace exo::db
