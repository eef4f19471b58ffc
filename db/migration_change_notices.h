#pragma once
// Schema 15: a server tells every station what changed (issue 28, item 4). Each change to a
// table the pages show sends a NOTIFY on kChangeChannel when its transaction commits (none
// after a rollback), carrying the table, the operation and ids only, never the row's
// contents (health data): each station re-reads what it shows (db/change_listener.h).
// On SQLite nothing: a single station has no one to tell.
#include "db/connection.h"

namespace exo::db {

// The channel the server's change notices go on (LISTEN exorehab_changes).
inline constexpr const char* kChangeChannel = "exorehab_changes";

void addChangeNotices(Connection& c);          // SQLite: nothing
void addChangeNoticesPostgres(Connection& c);  // the trigger function and its triggers

}  // namespace exo::db
