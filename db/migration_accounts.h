#pragma once
// Schema 7: who did what. Accounts, the "before accounts" pseudo-user (to whom existing
// sessions are attributed), session.user_id, and the hash-chained audit trail with its
// head and the triggers that keep both append-only (db/audit_log.h).
#include "db/connection.h"

namespace exo::db {

void addAccountsAndAudit(Connection& c);

}  // namespace exo::db
