#include "db/pg_placeholders.h"

#include <algorithm>
#include <cctype>

namespace exo::db {

RewrittenSql rewritePlaceholders(std::string_view sql) {
    RewrittenSql out;
    out.sql.reserve(sql.size() + 16);
    std::size_t i = 0;
    auto copyUntil = [&](std::string_view closing) {
        // Copies from i up to and including `closing` (or the end).
        const auto end = sql.find(closing, i);
        const std::size_t stop = end == std::string_view::npos ? sql.size() : end + closing.size();
        out.sql.append(sql.substr(i, stop - i));
        i = stop;
    };
    while (i < sql.size()) {
        const char c = sql[i];
        if (c == '\'' || c == '"') {
            // A quoted literal or name; a doubled quote inside is an escaped one, which the
            // loop meets as the start of the next quoted part: the same text either way.
            out.sql.push_back(c);
            ++i;
            copyUntil(std::string_view(&c, 1));
        } else if (c == '-' && i + 1 < sql.size() && sql[i + 1] == '-') {
            copyUntil("\n");
        } else if (c == '/' && i + 1 < sql.size() && sql[i + 1] == '*') {
            out.sql.append("/*");
            i += 2;
            copyUntil("*/");
        } else if (c == '?') {
            ++i;
            int n = 0;
            bool numbered = false;
            while (i < sql.size() && std::isdigit(static_cast<unsigned char>(sql[i]))) {
                n = n * 10 + (sql[i] - '0');
                numbered = true;
                ++i;
            }
            if (!numbered) n = out.parameter_count + 1;
            out.parameter_count = std::max(out.parameter_count, n);
            out.sql.push_back('$');
            out.sql.append(std::to_string(n));
        } else {
            out.sql.push_back(c);
            ++i;
        }
    }
    return out;
}

}  // namespace exo::db
