#include "db/database.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "core/io/app_paths.h"
#include "db/database_location.h"
#include "db/db_error.h"
#include "db/migrations.h"
#include "db/pg_station_role.h"
#include "db/session_repository.h"

namespace exo::db {
namespace {

// Health data: a folder we create is 0700 and a file we create 0600 (umask may only
// narrow them). SQLite creates -wal and -shm with the database file's mode.
void createPrivateFolders(const std::filesystem::path& folder) {
    std::error_code ec;
    if (folder.empty() || std::filesystem::exists(folder, ec)) return;
    createPrivateFolders(folder.parent_path());
    if (::mkdir(folder.c_str(), S_IRWXU) != 0 && errno != EEXIST) {
        throw DbError(fmt::format("cannot create the folder '{}' for the database: {}",
                                  folder.string(), std::strerror(errno)));
    }
}

void createPrivateFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, S_IRUSR | S_IWUSR);
    if (fd >= 0) ::close(fd);
    // Any other failure (it exists, no permission...) is SQLite's to report on open.
}

// A file that is ours but readable by others (made before this rule) is narrowed to
// 0600, with its -wal and -shm. Best effort: a file of another owner keeps its mode.
void narrowToOwner(const std::string& path) {
    for (const char* suffix : {"", "-wal", "-shm"}) {
        const std::string file = path + suffix;
        struct stat st {};
        if (::stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
        if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) ::chmod(file.c_str(), S_IRUSR | S_IWUSR);
    }
}

Connection openCreatingFolder(const std::string& path) {
    // A server: no file of ours to create, narrow or check for a foreign owner.
    if (isServerUri(path)) return Connection(path, Connection::Mode::ReadWrite);
    createPrivateFolders(std::filesystem::path(path).parent_path());
    createPrivateFile(path);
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
    if (c.isServer()) {
        // A server database of ours has the one-row table schema_version.
        objects = c.queryInt(
            "SELECT count(*) FROM pg_class k JOIN pg_namespace n ON n.oid = k.relnamespace "
            "WHERE n.nspname = current_schema() AND k.relkind IN ('r', 'v', 'm', 'p', 'f')");
        version = schemaVersion(c);
        if (objects != 0 && version == 0) {
            throw DbError(fmt::format(
                "'{}' is not an ExoRehab database (it has tables but no schema_version); it was "
                "left untouched: give --db another database",
                c.path()));
        }
        if (version != 0) {
            application_id = c.queryInt("SELECT application_id FROM schema_version WHERE id = 1");
        }
    } else {
        try {
            application_id = c.queryInt("PRAGMA application_id");
            version = c.queryInt("PRAGMA user_version");
            objects = c.queryInt("SELECT count(*) FROM sqlite_schema");
        } catch (const DbError& e) {
            throw DbError(
                fmt::format("'{}' is not an ExoRehab database (SQLite cannot read it: {}); "
                            "it was left untouched: give --db another FILE",
                            c.path(), e.what()),
                e.sqliteCode());
        }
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
    if (!connection_.isServer()) narrowToOwner(path);  // only once the file is known to be ours
    connection_.configureForWriting();
    report_.version_after = migrate(connection_);
    grantStationRole(connection_);  // the owner's open: the stations' privileges, again
    report_.sessions_interrupted = markRunningSessionsInterrupted(connection_);
}

bool Database::reconnectIfLost() {
    if (!connection_.isServer() || !connection_.isLost()) return false;
    Connection again(connection_.path(), Connection::Mode::ReadWrite);
    const int version = checkOwnershipAndVersion(again);
    if (version != report_.version_after) {
        throw DbError(
            fmt::format("the database server {} came back at schema version {}, not {}: "
                        "open it again",
                        connection_.path(), version, report_.version_after));
    }
    connection_ = std::move(again);
    return true;
}

Connection Database::openAnotherConnection() const {
    Connection c(connection_.path(), Connection::Mode::ReadWrite);
    c.configureForWriting();
    return c;
}

}  // namespace exo::db
