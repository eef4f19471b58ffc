#include "services/accounts/role.h"

#include <stdexcept>

namespace exo::accounts {

Role requiredRole(Permission p) noexcept {
    switch (p) {
        case Permission::RunSession:
        case Permission::EditSubjects:
        case Permission::EditExercises:
        case Permission::WriteNotes:
        case Permission::Export:
            return Role::Therapist;
        case Permission::ArchiveSubjects:
        case Permission::ManageAccounts:
        case Permission::ChangeConfig:
        case Permission::ViewAudit:
            return Role::Admin;
    }
    return Role::Admin;  // an unknown permission needs the most
}

bool allows(Role role, Permission p) noexcept {
    return role == Role::Admin || requiredRole(p) == Role::Therapist;
}

const char* roleName(Role role) noexcept { return role == Role::Admin ? "admin" : "therapist"; }

const char* roleTitle(Role role) noexcept {
    return role == Role::Admin ? "administrator" : "therapist";
}

Role parseRole(const std::string& text) {
    if (text == "admin") return Role::Admin;
    if (text == "therapist") return Role::Therapist;
    throw std::invalid_argument("unknown role '" + text + "': give admin or therapist");
}

const char* permissionName(Permission p) noexcept {
    switch (p) {
        case Permission::RunSession:
            return "run sessions";
        case Permission::EditSubjects:
            return "add or edit subjects";
        case Permission::EditExercises:
            return "add or edit exercises";
        case Permission::WriteNotes:
            return "write session notes";
        case Permission::Export:
            return "export sessions and reports";
        case Permission::ArchiveSubjects:
            return "archive subjects";
        case Permission::ManageAccounts:
            return "manage accounts";
        case Permission::ChangeConfig:
            return "change the safety and device configuration";
        case Permission::ViewAudit:
            return "read the audit trail";
    }
    return "do this";
}

}  // namespace exo::accounts
