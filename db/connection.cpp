#include "db/connection.h"

#include <fmt/format.h>

#include "db/database_location.h"
#include "db/db_error.h"
#include "db/engine.h"
#include "db/statement.h"

namespace exo::db {

Connection::Connection(const std::string& location, Mode mode)
    : engine_(isServerUri(location) ? engine::openPostgres(location, mode)
                                    : engine::openSqlite(location, mode)),
      path_(location) {}

Connection::~Connection() = default;

Connection::Connection(Connection&& other) noexcept = default;

Connection& Connection::operator=(Connection&& other) noexcept = default;

void Connection::configureForWriting() { engine_->configureForWriting(); }

void Connection::exec(std::string_view sql) { engine_->exec(sql); }

Statement Connection::prepare(std::string_view sql) {
    return Statement(*this, engine_->prepare(*this, sql));
}

std::int64_t Connection::queryInt(std::string_view sql) {
    Statement s = prepare(sql);
    if (!s.step()) throw DbError(fmt::format("database '{}': '{}' returned no row", path_, sql));
    return s.getInt(0);
}

std::int64_t Connection::lastInsertId() const { return engine_->lastInsertId(); }

int Connection::changes() const { return engine_->changes(); }

bool Connection::inTransaction() const { return engine_->inTransaction(); }

Connection::Dialect Connection::dialect() const { return engine_->dialect(); }

std::optional<std::string> Connection::clientOption(std::string_view keyword) const {
    if (keyword == "password" || keyword == "sslpassword") return std::nullopt;
    return engine_->clientOption(keyword);
}

sqlite3* Connection::handle() const { return engine::sqliteHandle(*engine_); }

bool Connection::fileHasMoved() const { return engine_->fileHasMoved(); }

bool Connection::isLost() { return engine_->isLost(); }

void Connection::fail(std::string_view what, int code) const {
    throw DbError(fmt::format("database '{}': {}: {}", path_, what, engine_->lastError()), code);
}

void Connection::backupTo(const std::string& target) const {
    if (isServer()) {
        throw DbError(
            "db backup copies a station's SQLite file; a clinic server is backed up with its own "
            "tools (pg_dump, pg_restore: the README's \"A clinic server\" section)");
    }
    engine::backupSqlite(handle(), path_, target);
}

}  // namespace exo::db
