#include "db/database.h"

#include <filesystem>

#include <fmt/format.h>

#include "core/io/app_paths.h"
#include "db/db_error.h"
#include "db/migrations.h"
#include "db/session_repository.h"

namespace exo::db {
namespace {

Connection openCreatingFolder(const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::exists(parent, ec)) {
        std::filesystem::create_directories(parent, ec);
        if (ec) {
            throw DbError(fmt::format("cannot create the folder '{}' for the database: {}",
                                      parent.string(), ec.message()));
        }
    }
    return Connection(path, Connection::Mode::ReadWriteCreate);
}

}  // namespace

std::string defaultDatabasePath() {
    try {
        return (std::filesystem::path(appDataDir()) / "exorehab.sqlite").string();
    } catch (const std::runtime_error& e) {
        throw DbError(fmt::format("no default database ({}): give --db FILE", e.what()));
    }
}

int checkOwnershipAndVersion(Connection& c) {
    std::int64_t application_id = 0;
    std::int64_t version = 0;
    std::int64_t objects = 0;
    try {
        application_id = c.queryInt("PRAGMA application_id");
        version = c.queryInt("PRAGMA user_version");
        objects = c.queryInt("SELECT count(*) FROM sqlite_schema");
    } catch (const DbError& e) {
        throw DbError(fmt::format("'{}' is not an ExoRehab database (SQLite cannot read it: {}); "
                                  "it was left untouched: give --db another FILE",
                                  c.path(), e.what()),
                      e.sqliteCode());
    }
    const bool empty = application_id == 0 && version == 0 && objects == 0;
    if (!empty && application_id != kApplicationId) {
        throw DbError(fmt::format(
            "'{}' is an SQLite file of another application (application_id {:#010x}, ExoRehab's "
            "is {:#010x}); it was left untouched: give --db another FILE",
            c.path(), static_cast<std::uint32_t>(application_id),
            static_cast<std::uint32_t>(kApplicationId)));
    }
    if (version > latestSchemaVersion()) {
        throw DbError(fmt::format(
            "'{}' has schema version {}, newer than this build reads (up to {}); it was left "
            "untouched: use a newer ExoRehab",
            c.path(), version, latestSchemaVersion()));
    }
    return static_cast<int>(version);
}

Database::Database(const std::string& path) : connection_(openCreatingFolder(path)) {
    report_.version_before = checkOwnershipAndVersion(connection_);
    connection_.configureForWriting();
    report_.version_after = migrate(connection_);
    report_.sessions_interrupted = markRunningSessionsInterrupted(connection_);
}

Connection Database::openAnotherConnection() const {
    Connection c(connection_.path(), Connection::Mode::ReadWrite);
    c.configureForWriting();
    return c;
}

}  // namespace exo::db
