#pragma once
// SQLite's own check of a file (PRAGMA integrity_check): `db init` runs it on the database,
// `db backup` on its copy. Not for a server, which keeps its own pages.
#include <string>
#include <vector>

#include "db/connection.h"

namespace exo::db {

// What the check reports; empty when it says "ok".
std::vector<std::string> integrityProblems(Connection& c);

}  // namespace exo::db
