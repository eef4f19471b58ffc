#pragma once
// Who acts: the logged-in account, carried with every action that is recorded.
#include <cstdint>
#include <string>

#include "db/audit_user.h"
#include "services/accounts/role.h"

namespace exo::accounts {

struct Actor {
    std::int64_t user_id = db::kBeforeAccountsUserId;
    std::string user_name = db::kBeforeAccountsUserName;
    std::string display_name = db::kBeforeAccountsDisplayName;
    Role role = Role::Admin;
};

// Who acts on a database that has no account yet (and whom migrated sessions name): the
// "before accounts" pseudo-user, who may do everything, as anyone could before accounts.
// It cannot log in.
inline Actor beforeAccountsActor() { return Actor{}; }

// The actor as the audit trail names it.
inline db::AuditUser auditUser(const Actor& a) { return db::AuditUser{a.user_id, a.user_name}; }

}  // namespace exo::accounts
