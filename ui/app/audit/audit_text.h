#pragma once
// The audit trail's rows in the administrator's words: each stored action name
// (db/audit_actions.h), the object it concerns and what changed (the row's JSON of old and
// new values), and the result of verifying the chain.
#include <optional>
#include <string>

#include <QCoreApplication>
#include <QString>

#include "db/audit_log.h"
#include "db/session_repository.h"

namespace exo::ui {

class AuditText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::AuditText)
  public:
    // "Session started"; an action this version does not know: its stored name.
    static QString action(const std::string& action);
    // "subject P-0042", "session #12 (P-0042)"
    static QString object(const db::AuditRow& row);
    // "Height: 1.65 m → 1.70 m; Notes: (empty) → tires fast" (AuditChangeText words each
    // key); a creation (action "*.create") shows its new values, a removal its old ones.
    // Empty for "{}". With `end` (a session.end or .abort row's session's own cause, see
    // audit_end_causes.h), its end_reason is worded from it, as History words it.
    static QString changes(const std::string& action, const std::string& json,
                           const std::optional<db::EndCause>& end = std::nullopt);
    static QString verification(const db::AuditVerification& v);
};

}  // namespace exo::ui
