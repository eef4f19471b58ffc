#include "db/connection.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include <fmt/format.h>
#include <sqlite3.h>

#include "db/db_error.h"
#include "db/statement.h"

namespace exo::db {

Connection::Connection(const std::string& path, Mode mode) : path_(path) {
    int flags = SQLITE_OPEN_NOMUTEX;  // one connection per thread: no need for SQLite's mutex
    switch (mode) {
        case Mode::ReadWriteCreate:
            flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
            break;
        case Mode::ReadWrite:
            flags |= SQLITE_OPEN_READWRITE;
            break;
        case Mode::ReadOnly:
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

Connection::~Connection() { close(); }

Connection::Connection(Connection&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(std::move(other.path_)) {}

Connection& Connection::operator=(Connection&& other) noexcept {
    if (this != &other) {
        close();
        db_ = std::exchange(other.db_, nullptr);
        path_ = std::move(other.path_);
    }
    return *this;
}

void Connection::close() noexcept {
    if (db_) sqlite3_close_v2(db_);
    db_ = nullptr;
}

void Connection::configureForWriting() {
    // WAL: readers (a report, the GUI's history page) never block the recorder, and a
    // crash leaves the last committed chunk intact.
    const std::string mode = [&] {
        Statement s = prepare("PRAGMA journal_mode = WAL");
        s.step();
        return s.getText(0);
    }();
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

void Connection::exec(std::string_view sql) {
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

Statement Connection::prepare(std::string_view sql) {
    sqlite3_stmt* stmt = nullptr;
    const int rc =
        sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt, nullptr);
    if (rc != SQLITE_OK) fail(fmt::format("preparing '{}'", sql), rc);
    return Statement(*this, stmt);
}

std::int64_t Connection::queryInt(std::string_view sql) {
    Statement s = prepare(sql);
    if (!s.step()) throw DbError(fmt::format("database '{}': '{}' returned no row", path_, sql));
    return s.getInt(0);
}

std::int64_t Connection::lastInsertId() const { return sqlite3_last_insert_rowid(db_); }

int Connection::changes() const { return sqlite3_changes(db_); }

bool Connection::inTransaction() const { return sqlite3_get_autocommit(db_) == 0; }

bool Connection::fileHasMoved() const {
    int moved = 0;
    if (sqlite3_file_control(db_, "main", SQLITE_FCNTL_HAS_MOVED, &moved) != SQLITE_OK) {
        return false;  // a VFS that cannot tell (an in-memory database)
    }
    return moved != 0;
}

void Connection::fail(std::string_view what, int code) const {
    throw DbError(fmt::format("database '{}': {}: {}", path_, what, sqlite3_errmsg(db_)), code);
}

void Connection::backupTo(const std::string& target) const {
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
        sqlite3_backup* backup = sqlite3_backup_init(copy, "main", db_, "main");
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
        throw DbError(fmt::format("{}: the backup to '{}' failed: {}", path_, target, reason), rc);
    }
}

}  // namespace exo::db
