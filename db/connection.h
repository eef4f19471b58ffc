#pragma once
// An open SQLite database file (RAII over sqlite3*). One connection per thread: the
// recorder thread owns its own. Settings applied on every open (why in connection.cpp).
#include <cstdint>
#include <string>
#include <string_view>

struct sqlite3;

namespace exo::db {

class Statement;

class Connection {
  public:
    enum class Mode { ReadWriteCreate, ReadWrite, ReadOnly };

    // Opens (and with ReadWriteCreate creates) the file; sets foreign keys and the busy
    // timeout only: journal mode and synchronous are set by configureForWriting(), after
    // the caller has checked that the file is ours (so a foreign file is never changed).
    Connection(const std::string& path, Mode mode);
    ~Connection();
    Connection(Connection&& other) noexcept;
    Connection& operator=(Connection&& other) noexcept;
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    // WAL journal, synchronous=FULL.
    void configureForWriting();

    void exec(std::string_view sql);
    Statement prepare(std::string_view sql);
    // The single integer a query such as "PRAGMA user_version" returns.
    std::int64_t queryInt(std::string_view sql);
    std::int64_t lastInsertId() const;
    int changes() const;
    // Whether a transaction is open on this connection (SQLite is not in autocommit mode).
    bool inTransaction() const;

    const std::string& path() const { return path_; }
    sqlite3* handle() const { return db_; }
    // Whether the file at path() is no longer the one this connection has open (removed,
    // renamed or replaced): SQLite's SQLITE_FCNTL_HAS_MOVED. Writes then go to an inode
    // nobody will open again.
    bool fileHasMoved() const;
    // A consistent copy of the whole database as of one moment, taken while other
    // connections go on writing (SQLite's online backup API, in one read transaction: WAL
    // writers are not held up), into a new file at `target` (mode 0600: health data).
    // Refused when `target` exists: a backup never overwrites a file.
    void backupTo(const std::string& target) const;

    // "FILE: what failed: SQLite's message", with the current error code.
    [[noreturn]] void fail(std::string_view what, int code) const;

  private:
    void close() noexcept;

    sqlite3* db_ = nullptr;
    std::string path_;
};

}  // namespace exo::db
