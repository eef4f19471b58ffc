#pragma once
// Account rows (schema 7). The roles are stored as text ("admin", "therapist"); the rules
// (who may, lock-outs, passwords) are in services/accounts.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/connection.h"

namespace exo::db {

struct AccountRow {
    std::int64_t id = 0;  // 0 until stored (and the "before accounts" pseudo-user's)
    std::string user_name;
    std::string display_name;
    std::string role;           // "admin" or "therapist"
    std::string password_hash;  // libsodium's encoded Argon2id string; empty: cannot log in
    bool disabled = false;
    int failed_attempts = 0;
    std::optional<std::string> locked_until;  // ISO-8601 UTC
    std::string created_at;
};

class AccountRepository {
  public:
    explicit AccountRepository(Connection& connection) : c_(connection) {}

    // Returns the id. Throws DbError for a user name in use.
    std::int64_t insert(const AccountRow& row);
    std::optional<AccountRow> findByName(const std::string& user_name) const;
    std::optional<AccountRow> findById(std::int64_t id) const;
    // Real accounts (not the pseudo-user), by user name.
    std::vector<AccountRow> list() const;
    std::int64_t realAccountCount() const;
    void setDisabled(std::int64_t id, bool disabled);
    void setPasswordHash(std::int64_t id, const std::string& hash);
    // Failed attempts in a row and the lock-out they led to (none: not locked).
    void setFailures(std::int64_t id, int failed_attempts,
                     const std::optional<std::string>& locked_until);

  private:
    Connection& c_;
};

}  // namespace exo::db
