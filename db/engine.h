#pragma once
// The engine behind Connection and Statement (internal to db/): SQLite in sqlite_engine.cpp,
// PostgreSQL through libpq in pg_engine.cpp. Only these two files call an engine's C API,
// and pg_change_listener.cpp (db/change_listener.h: a server's change notices, over a libpq
// connection of its own that startPostgres opens).
// The repositories keep one SQL text with `?` / `?N` placeholders; an engine that needs
// another spelling rewrites it (pg_engine.cpp: `$N`).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "db/connection.h"

struct pg_conn;  // libpq's PGconn

namespace exo::db::engine {

class StatementEngine {
  public:
    virtual ~StatementEngine() = default;
    virtual void bindInt(int index, std::int64_t value) = 0;
    virtual void bindDouble(int index, double value) = 0;
    virtual void bindText(int index, std::string_view text) = 0;
    virtual void bindBlob(int index, std::span<const std::uint8_t> blob) = 0;
    virtual void bindNull(int index) = 0;
    virtual bool step() = 0;
    virtual void reset() = 0;
    virtual bool isNull(int column) const = 0;
    virtual std::int64_t getInt(int column) const = 0;
    virtual double getDouble(int column) const = 0;
    virtual std::string getText(int column) const = 0;
    virtual std::vector<std::uint8_t> getBlob(int column) const = 0;
};

class ConnectionEngine {
  public:
    virtual ~ConnectionEngine() = default;
    virtual Connection::Dialect dialect() const = 0;
    virtual void configureForWriting() = 0;
    virtual void exec(std::string_view sql) = 0;
    virtual std::unique_ptr<StatementEngine> prepare(const Connection& owner,
                                                     std::string_view sql) = 0;
    virtual std::int64_t lastInsertId() = 0;
    virtual int changes() const = 0;
    virtual bool inTransaction() const = 0;
    virtual bool fileHasMoved() const = 0;
    // A server's connection that is gone (reads what arrived first, without waiting).
    virtual bool isLost() { return false; }
    // The engine's own words for the last failure on this connection.
    virtual std::string lastError() const = 0;
    // A libpq connection option in effect ("keepalives_idle", ...); none on SQLite.
    virtual std::optional<std::string> clientOption(std::string_view) const { return {}; }
};

std::unique_ptr<ConnectionEngine> openSqlite(const std::string& path, Connection::Mode mode);
std::unique_ptr<ConnectionEngine> openPostgres(const std::string& uri, Connection::Mode mode);
// A libpq connection to `uri` begun without waiting (PQconnectStartParams), with the same
// checks of the URI (DbError) and options as openPostgres'; the caller PQfinishes it.
pg_conn* startPostgres(const std::string& uri, const char* application_name);
// The SQLite statement of an sqlite3_stmt prepared elsewhere (Statement's old constructor).
std::unique_ptr<StatementEngine> adoptSqliteStatement(const Connection& owner, sqlite3_stmt* stmt);
// For Connection::handle(): the sqlite3* of an SQLite engine, nullptr for another.
sqlite3* sqliteHandle(const ConnectionEngine& engine);
// Connection::backupTo on an SQLite file: the online backup API into a new file.
void backupSqlite(sqlite3* source, const std::string& source_path, const std::string& target);

}  // namespace exo::db::engine
