#pragma once
// What the CLI says of a rescue file brought into a database: `db import-rescue`, and the
// rescues a station kept while its clinic server was away, imported by themselves before a
// session starts (services/records/pending_rescues.h).
#include <string>

#include "db/database.h"
#include "db/rescue_import.h"
#include "services/accounts/actor.h"

namespace exo::cli {

void printRescueImport(const std::string& rescue_path, const db::RescueImport& r,
                       const std::string& database_path);

// On a server: imports this station's pending rescues of it as `actor`, a few lines each;
// returns how many failed (each said). Nothing on a file.
int importPendingRescuesSaying(db::Database& database, const accounts::Actor& actor);

}  // namespace exo::cli
