#pragma once
// The repositories write SQLite's placeholders (`?`, `?N`); PostgreSQL takes `$N`. Pure
// text work, no libpq: tested without a server.
#include <string>
#include <string_view>

namespace exo::db {

struct RewrittenSql {
    std::string sql;
    int parameter_count = 0;  // the highest N (SQLite's numbering: a bare `?` is max + 1)
};

// `?` and `?N` outside quoted literals ('...'), quoted names ("...") and comments become
// `$N`, numbered as SQLite numbers them.
RewrittenSql rewritePlaceholders(std::string_view sql);

}  // namespace exo::db
