#pragma once
// Where a database lives: a file path (SQLite, the embedded default) or a libpq
// connection URI (PostgreSQL: "postgresql://..." or "postgres://..."). No I/O.
#include <string_view>

namespace exo::db {

// True for a libpq connection URI, whose scheme libpq itself recognises
// ("postgresql://" or "postgres://"); anything else is a file path.
inline bool isServerUri(std::string_view location) noexcept {
    return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

}  // namespace exo::db
