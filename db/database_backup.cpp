#include "db/database_backup.h"

#include <filesystem>

#include "db/integrity_check.h"

namespace exo::db {

BackupReport backupDatabase(Database& source, const std::string& target) {
    source.connection().backupTo(target);
    BackupReport report;
    report.path = target;
    report.bytes = static_cast<std::int64_t>(std::filesystem::file_size(target));
    Connection copy(target, Connection::Mode::ReadOnly);
    report.integrity_problems = integrityProblems(copy);
    report.schema_version = copy.queryInt("PRAGMA user_version");
    report.sessions = copy.queryInt("SELECT count(*) FROM session");
    report.log_samples =
        copy.queryInt("SELECT coalesce(sum(sample_count), 0) FROM telemetry_chunk");
    report.audit = audit::verify(copy);
    return report;
}

}  // namespace exo::db
