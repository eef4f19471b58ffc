#include "services/accounts/permission_denied.h"

#include <fmt/format.h>

namespace exo::accounts {

PermissionDenied::PermissionDenied(const Actor& actor, Permission permission)
    : std::runtime_error(fmt::format(
          "user '{}' ({}) may not {}: that needs the {} role", actor.user_name,
          roleTitle(actor.role), permissionName(permission), roleTitle(requiredRole(permission)))),
      permission_(permission),
      actor_role_(actor.role),
      required_(requiredRole(permission)),
      user_name_(actor.user_name) {}

void require(const Actor& actor, Permission p) {
    if (!allows(actor.role, p)) throw PermissionDenied(actor, p);
}

}  // namespace exo::accounts
