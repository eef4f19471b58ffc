#pragma once
// An action refused for the actor's role: says who, what, and which role it needs.
#include <stdexcept>
#include <string>

#include "services/accounts/actor.h"
#include "services/accounts/role.h"

namespace exo::accounts {

class PermissionDenied : public std::runtime_error {
  public:
    // what(): "user 'anna' (therapist) may not archive subjects: that needs the
    // administrator role".
    PermissionDenied(const Actor& actor, Permission permission);

    Permission permission() const noexcept { return permission_; }
    Role actorRole() const noexcept { return actor_role_; }
    Role required() const noexcept { return required_; }
    const std::string& userName() const noexcept { return user_name_; }

  private:
    Permission permission_;
    Role actor_role_;
    Role required_;
    std::string user_name_;
};

// Throws PermissionDenied unless the actor's role allows `p`.
void require(const Actor& actor, Permission p);

}  // namespace exo::accounts
