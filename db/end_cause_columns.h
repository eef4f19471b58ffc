#pragma once
// The six columns that hold how a session ended as data (EndCause: code, event, t, joint,
// value1, value2), in that order. The session table has them (schema 6) and so does a rescue
// file's session row; both bind and read them here.
#include <optional>

#include "db/session_repository.h"
#include "db/statement.h"

namespace exo::db {

// Binds parameters first..first+5; none bound (NULL) when there is no cause.
void bindEndCause(Statement& st, int first, const std::optional<EndCause>& cause);

// Reads result columns first..first+5; none when the code column is NULL (rows written
// before the columns existed).
std::optional<EndCause> readEndCause(const Statement& st, int first);

}  // namespace exo::db
