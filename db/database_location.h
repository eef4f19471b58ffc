#pragma once
// Where a database lives: a file path (SQLite, the embedded default) or a libpq
// connection URI (PostgreSQL: "postgresql://..." or "postgres://..."). No I/O.
#include <string>
#include <string_view>

namespace exo::db {

// True for a libpq connection URI, whose scheme libpq itself recognises
// ("postgresql://" or "postgres://"); anything else is a file path.
inline bool isServerUri(std::string_view location) noexcept {
    return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

// `text` as one plain file name: letters, digits, '.' and '-' kept, anything else (a URI's
// '/', '?', '&', '@') '_'. For the station's own files about a server (its rescue files, its
// witness of the audit chain), which live in the station's data folder.
inline std::string fileNamePart(std::string_view text) {
    std::string out;
    for (const char ch : text) {
        const bool plain = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                           (ch >= '0' && ch <= '9') || ch == '.' || ch == '-';
        out += plain ? ch : '_';
    }
    return out;
}

}  // namespace exo::db
