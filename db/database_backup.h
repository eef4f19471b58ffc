#pragma once
// `db backup`: a consistent copy of a live database file, checked before it is called good:
// SQLite's integrity check and the audit chain's verification, on the copy itself.
#include <cstdint>
#include <string>
#include <vector>

#include "db/audit_log.h"
#include "db/database.h"

namespace exo::db {

struct BackupReport {
    std::string path;  // the copy
    std::int64_t bytes = 0;
    std::int64_t schema_version = 0;
    std::int64_t sessions = 0;
    std::int64_t log_samples = 0;                 // the 1 kHz log's samples in the copy
    std::vector<std::string> integrity_problems;  // empty: PRAGMA integrity_check said ok
    AuditVerification audit;

    bool ok() const { return integrity_problems.empty() && audit.ok; }
};

// Copies `source` into a new file at `target` (refused when it exists) and checks the copy,
// opened read-only so that the check changes nothing in it. Throws DbError when the copy
// cannot be made; a copy that fails its checks is kept and its report says why.
BackupReport backupDatabase(Database& source, const std::string& target);

}  // namespace exo::db
