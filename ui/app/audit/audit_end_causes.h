#pragma once
// How the sessions of the trail's end rows (session.end, session.abort) ended, as codes, so
// that the Audit page words the end as History does instead of showing the stored English.
// A row gets its session's EndCause only when the session's stored end text is the row's
// own (they are written from the same outcome): a session row that no longer matches the
// trail is not put in the trail's mouth; that row keeps its text as stored.
#include <cstdint>
#include <map>
#include <vector>

#include "db/audit_log.h"
#include "db/connection.h"
#include "db/session_repository.h"

namespace exo::ui {

// By audit row id. Read on the database worker with the rows.
using AuditEndCauses = std::map<std::int64_t, db::EndCause>;

AuditEndCauses readAuditEndCauses(db::Connection& c, const std::vector<db::AuditRow>& rows);

}  // namespace exo::ui
