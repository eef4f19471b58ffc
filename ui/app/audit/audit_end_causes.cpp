#include "ui/app/audit/audit_end_causes.h"

#include <string>

#include <QJsonDocument>
#include <QJsonObject>

#include "db/audit_actions.h"

namespace exo::ui {

AuditEndCauses readAuditEndCauses(db::Connection& c, const std::vector<db::AuditRow>& rows) {
    AuditEndCauses out;
    db::SessionRepository sessions(c);
    for (const db::AuditRow& row : rows) {
        if (row.action != db::audit_action::kSessionEnd &&
            row.action != db::audit_action::kSessionAbort)
            continue;
        std::int64_t id = 0;
        try {
            id = std::stoll(row.object_id);
        } catch (const std::exception&) {
            continue;  // not a session id: the row reads as stored
        }
        const auto session = sessions.find(id);
        if (!session || !session->end_cause || !session->end_reason) continue;
        const QJsonObject changes =
            QJsonDocument::fromJson(QByteArray::fromStdString(row.changes)).object();
        const QString recorded = changes.value(QStringLiteral("end_reason")).toString();
        if (recorded.toStdString() == *session->end_reason) out[row.id] = *session->end_cause;
    }
    return out;
}

}  // namespace exo::ui
