// The SQLite engine of Connection and Statement: with pg_engine.cpp, the only file that
// calls a database engine's C API.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include <fmt/format.h>
#include <sqlite3.h>

#include "db/db_error.h"
#include "db/engine.h"
#include "db/statement.h"

namespace exo::db::engine {
namespace {

class SqliteStatement final : public StatementEngine {
  public:
    SqliteStatement(const Connection& owner, sqlite3_stmt* stmt) noexcept
        : owner_(&owner), stmt_(stmt) {}
    ~SqliteStatement() override {
        if (stmt_) sqlite3_finalize(stmt_);
    }
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    void bindInt(int index, std::int64_t value) override {
        check(sqlite3_bind_int64(stmt_, index, value), "binding an integer");
    }
    void bindDouble(int index, double value) override {
        check(sqlite3_bind_double(stmt_, index, value), "binding a number");
    }
    void bindText(int index, std::string_view text) override {
        check(sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT,
                                  SQLITE_UTF8),
              "binding a text");
    }
    void bindBlob(int index, std::span<const std::uint8_t> blob) override {
        // A zero-length blob binds as an empty blob, not NULL (data() may be null).
        static const std::uint8_t empty = 0;
        check(sqlite3_bind_blob64(stmt_, index, blob.empty() ? &empty : blob.data(), blob.size(),
                                  SQLITE_TRANSIENT),
              "binding a blob");
    }
    void bindNull(int index) override { check(sqlite3_bind_null(stmt_, index), "binding NULL"); }
    bool step() override {
        const int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        owner_->fail(std::string("running '") + sqlite3_sql(stmt_) + "'", rc);
    }
    void reset() override {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    bool isNull(int column) const override {
        return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
    }
    std::int64_t getInt(int column) const override { return sqlite3_column_int64(stmt_, column); }
    double getDouble(int column) const override { return sqlite3_column_double(stmt_, column); }
    std::string getText(int column) const override {
        const auto* text = sqlite3_column_text(stmt_, column);
        const int size = sqlite3_column_bytes(stmt_, column);
        return text ? std::string(reinterpret_cast<const char*>(text),
                                  static_cast<std::size_t>(size))
                    : std::string();
    }
    std::vector<std::uint8_t> getBlob(int column) const override {
        const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, column));
        const int size = sqlite3_column_bytes(stmt_, column);
        if (!data || size <= 0) return {};
        return std::vector<std::uint8_t>(data, data + size);
    }

  private:
    void check(int rc, const char* what) const {
        if (rc != SQLITE_OK) owner_->fail(what, rc);
    }

    const Connection* owner_;
    sqlite3_stmt* stmt_;
};

class SqliteConnection final : public ConnectionEngine {
  public:
    SqliteConnection(const std::string& path, Connection::Mode mode) : path_(path) {
        int flags = SQLITE_OPEN_NOMUTEX;  // one connection per thread: no need for SQLite's mutex
        switch (mode) {
            case Connection::Mode::ReadWriteCreate:
                flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
                break;
            case Connection::Mode::ReadWrite:
                flags |= SQLITE_OPEN_READWRITE;
                break;
            case Connection::Mode::ReadOnly:
                flags |= SQLITE_OPEN_READONLY;
                break;
        }
        const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
        if (rc != SQLITE_OK) {
            const std::string reason = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
            close();
            throw DbError(fmt::format("cannot open database '{}': {}", path, reason), rc);
        }
        sqlite3_extended_result_codes(db_, 1);
        // Another process (the GUI, a second CLI) may hold the write lock for a moment.
        sqlite3_busy_timeout(db_, 5000);
        // Subjects own sessions, sessions own chunks, events and weights: enforce it.
        exec("PRAGMA foreign_keys = ON");
    }
    ~SqliteConnection() override { close(); }
    SqliteConnection(const SqliteConnection&) = delete;
    SqliteConnection& operator=(const SqliteConnection&) = delete;

    Connection::Dialect dialect() const override { return Connection::Dialect::Sqlite; }

    void configureForWriting() override {
        // WAL: readers (a report, the GUI's history page) never block the recorder, and a
        // crash leaves the last committed chunk intact.
        std::string mode;
        {
            sqlite3_stmt* stmt = nullptr;
            int rc = sqlite3_prepare_v2(db_, "PRAGMA journal_mode = WAL", -1, &stmt, nullptr);
            if (rc == SQLITE_OK) rc = sqlite3_step(stmt);
            if (rc == SQLITE_ROW) {
                const auto* text = sqlite3_column_text(stmt, 0);
                if (text) mode = reinterpret_cast<const char*>(text);
                rc = SQLITE_OK;
            }
            sqlite3_finalize(stmt);
            if (rc != SQLITE_OK) {
                throw DbError(fmt::format("database '{}': PRAGMA journal_mode failed: {}", path_,
                                          sqlite3_errmsg(db_)),
                              rc);
            }
        }
        if (mode != "wal") {
            throw DbError(
                fmt::format("database '{}': cannot switch to WAL journal mode (got '{}'); "
                            "is it on a file system without shared memory?",
                            path_, mode));
        }
        // FULL, not NORMAL: in WAL mode NORMAL survives a crash of the process but may lose
        // the last commits on a power cut; FULL syncs the WAL at each commit. The recorder
        // commits about once a second, so the extra fsync costs nothing measurable, and a
        // clinic's power cut then loses at most the chunk being written.
        exec("PRAGMA synchronous = FULL");
    }

    void exec(std::string_view sql) override {
        const std::string text(sql);
        char* error = nullptr;
        const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
        if (rc != SQLITE_OK) {
            const std::string reason = error ? error : sqlite3_errstr(rc);
            sqlite3_free(error);
            throw DbError(fmt::format("database '{}': {} failed: {}", path_,
                                      text.substr(0, text.find_first_of("(\n")), reason),
                          rc);
        }
    }

    std::unique_ptr<StatementEngine> prepare(const Connection& owner,
                                             std::string_view sql) override {
        sqlite3_stmt* stmt = nullptr;
        const int rc =
            sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt, nullptr);
        if (rc != SQLITE_OK) owner.fail(fmt::format("preparing '{}'", sql), rc);
        return std::make_unique<SqliteStatement>(owner, stmt);
    }

    std::int64_t lastInsertId() override { return sqlite3_last_insert_rowid(db_); }
    int changes() const override { return sqlite3_changes(db_); }
    bool inTransaction() const override { return sqlite3_get_autocommit(db_) == 0; }

    bool fileHasMoved() const override {
        int moved = 0;
        if (sqlite3_file_control(db_, "main", SQLITE_FCNTL_HAS_MOVED, &moved) != SQLITE_OK) {
            return false;  // a VFS that cannot tell (an in-memory database)
        }
        return moved != 0;
    }

    std::string lastError() const override { return sqlite3_errmsg(db_); }

    sqlite3* handle() const { return db_; }

  private:
    void close() noexcept {
        if (db_) sqlite3_close_v2(db_);
        db_ = nullptr;
    }

    sqlite3* db_ = nullptr;
    std::string path_;
};

}  // namespace

std::unique_ptr<ConnectionEngine> openSqlite(const std::string& path, Connection::Mode mode) {
    return std::make_unique<SqliteConnection>(path, mode);
}

std::unique_ptr<StatementEngine> adoptSqliteStatement(const Connection& owner, sqlite3_stmt* stmt) {
    return std::make_unique<SqliteStatement>(owner, stmt);
}

sqlite3* sqliteHandle(const ConnectionEngine& engine) {
    const auto* sqlite = dynamic_cast<const SqliteConnection*>(&engine);
    return sqlite ? sqlite->handle() : nullptr;
}

void backupSqlite(sqlite3* source, const std::string& source_path, const std::string& target) {
    // Created here, exclusively and private, before SQLite opens it: never another file.
    const int fd = ::open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        const int error = errno;
        throw DbError(fmt::format("cannot create the backup file '{}': {}{}", target,
                                  std::strerror(error),
                                  error == EEXIST ? " (a backup never overwrites a file: name a "
                                                    "new one, or move the old one away first)"
                                                  : ""));
    }
    ::close(fd);
    sqlite3* copy = nullptr;
    int rc = sqlite3_open_v2(target.c_str(), &copy, SQLITE_OPEN_READWRITE, nullptr);
    std::string reason;
    if (rc == SQLITE_OK) {
        sqlite3_backup* backup = sqlite3_backup_init(copy, "main", source, "main");
        if (backup == nullptr) {
            rc = sqlite3_errcode(copy);
            reason = sqlite3_errmsg(copy);
        } else {
            // -1: every page in one step, so one read transaction sees one moment.
            do {
                rc = sqlite3_backup_step(backup, -1);
                if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) sqlite3_sleep(20);
            } while (rc == SQLITE_OK || rc == SQLITE_BUSY || rc == SQLITE_LOCKED);
            sqlite3_backup_finish(backup);
            if (rc == SQLITE_DONE) {
                // One self-contained file to carry away (the source's WAL mode came with the
                // pages); whoever opens it for writing sets WAL again.
                rc = sqlite3_exec(copy, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
                if (rc != SQLITE_OK) reason = sqlite3_errmsg(copy);
            } else {
                reason = sqlite3_errstr(rc);
            }
        }
    } else {
        reason = copy != nullptr ? sqlite3_errmsg(copy) : sqlite3_errstr(rc);
    }
    if (copy != nullptr) sqlite3_close_v2(copy);
    if (rc != SQLITE_OK) {
        for (const char* suffix : {"", "-wal", "-shm", "-journal"})
            std::remove((target + suffix).c_str());
        throw DbError(fmt::format("{}: the backup to '{}' failed: {}", source_path, target, reason),
                      rc);
    }
}

}  // namespace exo::db::engine
