#pragma once
// An open database: an SQLite file (the embedded default) or a PostgreSQL server reached
// through a libpq connection URI (db/database_location.h tells them apart). The engine is
// behind db/engine.h; the repositories see only this class and Statement. One connection
// per thread: the recorder thread owns its own. Settings applied on every open (why in
// sqlite_engine.cpp and pg_engine.cpp).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

struct sqlite3;
struct sqlite3_stmt;

namespace exo::db {

class Statement;
namespace engine {
class ConnectionEngine;
}

class Connection {
  public:
    enum class Mode { ReadWriteCreate, ReadWrite, ReadOnly };
    // Which SQL the engine speaks, for the few spots where the two differ (the current
    // time as text, number formatting, the schema's version): see db/sql_dialect.h.
    enum class Dialect { Sqlite, Postgres };

    // `location` is a file path or a libpq URI ("postgresql://..." / "postgres://...").
    // A file: opens (and with ReadWriteCreate creates) it; sets foreign keys and the busy
    // timeout only: journal mode and synchronous are set by configureForWriting(), after
    // the caller has checked that the file is ours (so a foreign file is never changed).
    // A URI: connects (credentials from libpq's ~/.pgpass or service file, never the URI);
    // Mode does not create a database on a server, and ReadOnly makes its transactions
    // read-only. Throws DbError saying what is wrong with a bad URI or an unreachable server.
    Connection(const std::string& location, Mode mode);
    ~Connection();
    Connection(Connection&& other) noexcept;
    Connection& operator=(Connection&& other) noexcept;
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    // SQLite: WAL journal, synchronous=FULL. A server: nothing (its durability is its own).
    void configureForWriting();

    void exec(std::string_view sql);
    Statement prepare(std::string_view sql);
    // The single integer a query such as "SELECT count(*) FROM subject" returns.
    std::int64_t queryInt(std::string_view sql);
    // The id the last INSERT generated (SQLite's rowid; PostgreSQL's lastval()).
    std::int64_t lastInsertId() const;
    int changes() const;
    // Whether a transaction is open on this connection (SQLite is not in autocommit mode;
    // PostgreSQL's transaction status is not idle).
    bool inTransaction() const;

    Dialect dialect() const;
    bool isServer() const { return dialect() == Dialect::Postgres; }
    // The file path, or the URI (which never carries a password: such a URI is refused).
    const std::string& path() const { return path_; }
    // A libpq connection option as in effect on this connection ("keepalives_idle",
    // "tcp_user_timeout", "sslmode"...): the URI's, else ours, else libpq's default; none
    // on SQLite. Never "password" or "sslpassword".
    std::optional<std::string> clientOption(std::string_view keyword) const;
    // SQLite's handle; nullptr on a server.
    sqlite3* handle() const;
    // Whether the file at path() is no longer the one this connection has open (removed,
    // renamed or replaced): SQLite's SQLITE_FCNTL_HAS_MOVED. Writes then go to an inode
    // nobody will open again. Always false on a server.
    bool fileHasMoved() const;
    // Whether a server's connection is gone (the server stopped or restarted, the network
    // failed): every statement on it fails, a new Connection is needed. Reads what the
    // server sent meanwhile, without waiting (a closed connection is seen before a
    // statement fails on it). Always false on SQLite.
    bool isLost();
    // A consistent copy of the whole database as of one moment, taken while other
    // connections go on writing (SQLite's online backup API, in one read transaction: WAL
    // writers are not held up), into a new file at `target` (mode 0600: health data).
    // Refused when `target` exists: a backup never overwrites a file. On a server: refused,
    // pointing to pg_dump (the README's clinic server section).
    void backupTo(const std::string& target) const;

    // Set by audit::append, taken by the outermost Transaction's commit: on a server the
    // station then keeps the chain's new head (db/station_witness.h); cleared by a rollback.
    void noteAuditAppended() { audit_appended_ = true; }
    bool takeAuditAppended() { return std::exchange(audit_appended_, false); }
    // Why the station's witness of the last head could not be written (empty: it was).
    const std::string& witnessProblem() const { return witness_problem_; }
    void setWitnessProblem(std::string why) { witness_problem_ = std::move(why); }

    // "LOCATION: what failed: the engine's message", with the current error code.
    [[noreturn]] void fail(std::string_view what, int code) const;

  private:
    std::unique_ptr<engine::ConnectionEngine> engine_;
    std::string path_;
    bool audit_appended_ = false;
    std::string witness_problem_;
};

}  // namespace exo::db
