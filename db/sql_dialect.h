#pragma once
// The few SQL spellings where SQLite and PostgreSQL differ, asked of the connection's
// dialect, so that a repository keeps one SQL text for both engines.
#include <string>
#include <string_view>

#include "db/connection.h"
#include "db/pg_schema.h"

namespace exo::db {

// The current UTC time as text, "2026-12-24T21:30:05.123Z" on both engines.
inline const char* utcNowSql(const Connection& c) {
    return c.dialect() == Connection::Dialect::Postgres ? kPgUtcNowSql
                                                        : "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";
}

// The number `expr` as text with 3 decimals ("12.500"): SQLite's printf('%.3f', expr).
inline std::string fixed3Sql(const Connection& c, std::string_view expr) {
    return c.dialect() == Connection::Dialect::Postgres
               ? "to_char((" + std::string(expr) + ")::numeric, 'FM999999999990.000')"
               : "printf('%.3f', " + std::string(expr) + ")";
}

}  // namespace exo::db
