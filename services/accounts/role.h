#pragma once
// Who may do what: two roles, and the permissions each action needs. Therapists run
// sessions, edit subjects and exercises, write notes and export; administrators may do
// all that and also manage accounts, archive subjects, change the configuration and read
// the audit trail.
#include <string>

namespace exo::accounts {

enum class Role { Therapist, Admin };

enum class Permission {
    RunSession,
    EditSubjects,
    EditExercises,
    WriteNotes,
    Export,
    ArchiveSubjects,
    ManageAccounts,
    ChangeConfig,
    ViewAudit,
};

// The least role that has the permission.
Role requiredRole(Permission p) noexcept;
bool allows(Role role, Permission p) noexcept;
// "admin" or "therapist": the stored and the command-line spelling.
const char* roleName(Role role) noexcept;
// "administrator" or "therapist": how messages name it.
const char* roleTitle(Role role) noexcept;
// Throws std::invalid_argument naming the accepted values ("admin", "therapist").
Role parseRole(const std::string& text);
// What the permission lets one do, as a verb phrase: "archive subjects".
const char* permissionName(Permission p) noexcept;

}  // namespace exo::accounts
