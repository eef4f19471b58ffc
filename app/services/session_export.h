#pragma once
// A stored session's 1 kHz log as CSV: the columns of `simulate --csv`, the parameter
// columns named and counted as the session's controller does. One copy for the CLI
// (`session export`) and the GUI (History page).
#include <cstdint>
#include <string>

#include "db/database.h"

namespace exo::services {

// Writes session `session_id`'s log to `path` and returns the number of rows (samples).
// The rows go to a temporary file next to `path`, renamed over it once complete, so a
// failure leaves no partial file. Throws std::invalid_argument for an unknown session,
// std::runtime_error naming the path when it cannot be written, db::DbError for a bad log.
std::int64_t exportSessionCsv(db::Database& database, std::int64_t session_id,
                              const std::string& path);

}  // namespace exo::services
