#pragma once
// Who an audit row names, as the database keeps it; services/accounts' Actor converts to it.
#include <cstdint>
#include <string>

namespace exo::db {

// The pseudo-user of schema 7 to whom sessions from before accounts are attributed, and who
// acts on a database that has no account yet. Its row cannot log in.
inline constexpr std::int64_t kBeforeAccountsUserId = 0;
inline constexpr const char* kBeforeAccountsUserName = "before-accounts";
inline constexpr const char* kBeforeAccountsDisplayName = "(before accounts)";

struct AuditUser {
    std::int64_t id = kBeforeAccountsUserId;
    std::string name = kBeforeAccountsUserName;
};

}  // namespace exo::db
