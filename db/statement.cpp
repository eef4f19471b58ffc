#include "db/statement.h"

#include "db/engine.h"

namespace exo::db {

Statement::Statement(const Connection& connection, sqlite3_stmt* stmt)
    : connection_(&connection), impl_(engine::adoptSqliteStatement(connection, stmt)) {}

Statement::Statement(const Connection& connection,
                     std::unique_ptr<engine::StatementEngine> impl) noexcept
    : connection_(&connection), impl_(std::move(impl)) {}

Statement::~Statement() = default;

Statement::Statement(Statement&& other) noexcept = default;

Statement& Statement::bind(int index, std::int64_t value) {
    impl_->bindInt(index, value);
    return *this;
}

Statement& Statement::bind(int index, double value) {
    impl_->bindDouble(index, value);
    return *this;
}

Statement& Statement::bind(int index, std::string_view text) {
    impl_->bindText(index, text);
    return *this;
}

Statement& Statement::bind(int index, std::span<const std::uint8_t> blob) {
    impl_->bindBlob(index, blob);
    return *this;
}

Statement& Statement::bindNull(int index) {
    impl_->bindNull(index);
    return *this;
}

bool Statement::step() { return impl_->step(); }

void Statement::run() {
    while (step()) {
    }
}

void Statement::reset() { impl_->reset(); }

bool Statement::isNull(int column) const { return impl_->isNull(column); }

std::int64_t Statement::getInt(int column) const { return impl_->getInt(column); }

double Statement::getDouble(int column) const { return impl_->getDouble(column); }

std::string Statement::getText(int column) const { return impl_->getText(column); }

std::optional<std::string> Statement::getOptionalText(int column) const {
    if (isNull(column)) return std::nullopt;
    return getText(column);
}

std::optional<double> Statement::getOptionalDouble(int column) const {
    if (isNull(column)) return std::nullopt;
    return getDouble(column);
}

std::optional<std::int64_t> Statement::getOptionalInt(int column) const {
    if (isNull(column)) return std::nullopt;
    return getInt(column);
}

std::vector<std::uint8_t> Statement::getBlob(int column) const { return impl_->getBlob(column); }

}  // namespace exo::db
