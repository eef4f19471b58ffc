#include "db/account_repository.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include "db/audit_user.h"
#include "db/db_error.h"
#include "db/statement.h"

namespace exo::db {
namespace {

constexpr const char* kSelect =
    "SELECT id, user_name, display_name, role, coalesce(password_hash, ''), disabled, "
    "failed_attempts, locked_until, created_at FROM account ";

AccountRow readRow(const Statement& st) {
    AccountRow r;
    r.id = st.getInt(0);
    r.user_name = st.getText(1);
    r.display_name = st.getText(2);
    r.role = st.getText(3);
    r.password_hash = st.getText(4);
    r.disabled = st.getInt(5) != 0;
    r.failed_attempts = static_cast<int>(st.getInt(6));
    r.locked_until = st.getOptionalText(7);
    r.created_at = st.getText(8);
    return r;
}

}  // namespace

std::int64_t AccountRepository::insert(const AccountRow& row) {
    if (findByName(row.user_name)) {
        throw DbError(fmt::format("an account named '{}' exists already", row.user_name),
                      SQLITE_CONSTRAINT);
    }
    c_.prepare(
          "INSERT INTO account (user_name, display_name, role, password_hash, disabled) "
          "VALUES (?, ?, ?, ?, ?)")
        .bind(1, row.user_name)
        .bind(2, row.display_name)
        .bind(3, row.role)
        .bind(4, row.password_hash.empty() ? std::optional<std::string>() : row.password_hash)
        .bind(5, row.disabled ? 1 : 0)
        .run();
    return c_.lastInsertId();
}

std::optional<AccountRow> AccountRepository::findByName(const std::string& user_name) const {
    Statement st = c_.prepare(std::string(kSelect) + "WHERE user_name = ?");
    st.bind(1, user_name);
    if (!st.step()) return std::nullopt;
    return readRow(st);
}

std::optional<AccountRow> AccountRepository::findById(std::int64_t id) const {
    Statement st = c_.prepare(std::string(kSelect) + "WHERE id = ?");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return readRow(st);
}

std::vector<AccountRow> AccountRepository::list() const {
    Statement st = c_.prepare(std::string(kSelect) + "WHERE id <> ? ORDER BY user_name");
    st.bind(1, kBeforeAccountsUserId);
    std::vector<AccountRow> out;
    while (st.step()) out.push_back(readRow(st));
    return out;
}

std::int64_t AccountRepository::realAccountCount() const {
    Statement st = c_.prepare("SELECT count(*) FROM account WHERE id <> ?");
    st.bind(1, kBeforeAccountsUserId);
    st.step();
    return st.getInt(0);
}

void AccountRepository::setDisabled(std::int64_t id, bool disabled) {
    c_.prepare("UPDATE account SET disabled = ? WHERE id = ?")
        .bind(1, disabled ? 1 : 0)
        .bind(2, id)
        .run();
}

void AccountRepository::setPasswordHash(std::int64_t id, const std::string& hash) {
    c_.prepare("UPDATE account SET password_hash = ? WHERE id = ?").bind(1, hash).bind(2, id).run();
}

void AccountRepository::setFailures(std::int64_t id, int failed_attempts,
                                    const std::optional<std::string>& locked_until) {
    c_.prepare("UPDATE account SET failed_attempts = ?, locked_until = ? WHERE id = ?")
        .bind(1, failed_attempts)
        .bind(2, locked_until)
        .bind(3, id)
        .run();
}

}  // namespace exo::db
