#include "ui/app/audit/audit_text.h"

#include <map>

#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>

#include "db/audit_actions.h"
#include "ui/app/audit/audit_change_text.h"
#include "ui/report/event_text.h"

namespace exo::ui {
namespace {

namespace a = db::audit_action;

bool endsWith(const std::string& s, const char* tail) {
    const std::string t(tail);
    return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

QJsonObject changesOf(const std::string& json) {
    return QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
}

// A set of learned weights by the number the Session page and History give it: its version
// for the subject (and controller), not its row's id.
QString weightsName(const db::AuditRow& row) {
    const QJsonValue version = changesOf(row.changes).value(QStringLiteral("version"));
    if (version.isDouble()) return AuditText::tr("learned weights v%1").arg(version.toInteger());
    return AuditText::tr("learned weights, record %1").arg(QString::fromStdString(row.object_id));
}

}  // namespace

QString AuditText::action(const std::string& action) {
    static const std::map<std::string, const char*> words = {
        {a::kLogin, QT_TR_NOOP("Logged in")},
        {a::kLoginFailed, QT_TR_NOOP("Login refused")},
        {a::kLockout, QT_TR_NOOP("Account locked out")},
        {a::kLogout, QT_TR_NOOP("Logged out")},
        {a::kLock, QT_TR_NOOP("Screen locked")},
        {a::kSubjectCreate, QT_TR_NOOP("Subject added")},
        {a::kSubjectEdit, QT_TR_NOOP("Subject edited")},
        {a::kSubjectArchive, QT_TR_NOOP("Subject archived")},
        {a::kSubjectUnarchive, QT_TR_NOOP("Subject unarchived")},
        {a::kSubjectRemove, QT_TR_NOOP("Subject removed (addition undone)")},
        {a::kExerciseCreate, QT_TR_NOOP("Exercise created")},
        {a::kExerciseEdit, QT_TR_NOOP("Exercise edited")},
        {a::kExerciseRemove, QT_TR_NOOP("Exercise removed (creation undone)")},
        {a::kSessionStart, QT_TR_NOOP("Session started")},
        {a::kSessionPause, QT_TR_NOOP("Session paused")},
        {a::kSessionResume, QT_TR_NOOP("Session resumed")},
        {a::kSessionStop, QT_TR_NOOP("Session stopped")},
        {a::kSessionEStop, QT_TR_NOOP("Emergency stop")},
        {a::kSessionAbort, QT_TR_NOOP("Session aborted")},
        {a::kSessionEnd, QT_TR_NOOP("Session ended")},
        {a::kSessionNote, QT_TR_NOOP("Session note written")},
        {a::kWeightsSaved, QT_TR_NOOP("Learned weights saved")},
        {a::kWeightsReused, QT_TR_NOOP("Learned weights reused")},
        {a::kExportPdf, QT_TR_NOOP("PDF report exported")},
        {a::kExportCsv, QT_TR_NOOP("CSV exported")},
        {a::kExportJson, QT_TR_NOOP("JSON exported")},
        {a::kRescueImport, QT_TR_NOOP("Rescued log imported")},
        {a::kAccountCreate, QT_TR_NOOP("Account created")},
        {a::kAccountDisable, QT_TR_NOOP("Account disabled")},
        {a::kAccountPassword, QT_TR_NOOP("Password changed")},
        {a::kConfigChange, QT_TR_NOOP("Configuration changed")},
    };
    const auto it = words.find(action);
    return it == words.end() ? QString::fromStdString(action) : tr(it->second);
}

QString AuditText::object(const db::AuditRow& row) {
    const QString id = QString::fromStdString(row.object_id);
    const std::string& type = row.object_type;
    QString text;
    if (type == db::audit_object::kSession)
        text = tr("session #%1").arg(id);
    else if (type == db::audit_object::kSubject)
        text = tr("subject %1").arg(id);
    else if (type == db::audit_object::kExercise)
        text = tr("exercise %1").arg(id);
    else if (type == db::audit_object::kAccount)
        text = tr("account %1").arg(id);
    else if (type == db::audit_object::kWeights)
        text = weightsName(row);
    else if (type == db::audit_object::kReport)
        text = tr("report %1").arg(id);
    else if (type == db::audit_object::kConfig)
        text = tr("configuration %1").arg(id);
    else
        text = QStringLiteral("%1 %2").arg(QString::fromStdString(type), id).trimmed();
    if (row.subject_code && type != db::audit_object::kSubject)
        text += QStringLiteral(" (%1)").arg(QString::fromStdString(*row.subject_code));
    return text;
}

QString AuditText::changes(const std::string& action, const std::string& json,
                           const std::optional<db::EndCause>& end) {
    const QJsonObject o = changesOf(json);
    // A creation has only new values, a removal only old ones: "(none) →" would say nothing.
    const bool created = endsWith(action, ".create");
    const bool removed = endsWith(action, ".remove");
    // One number for a set of weights: its version, which the row's object already names.
    const bool weights_row = action.rfind("weights.", 0) == 0;
    const QJsonValue start_version = o.value(QStringLiteral("initial_weights_version"));
    QStringList parts;
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QString field = AuditChangeText::field(it.key());
        if (it.key() == QLatin1String("initial_weights_version") ||
            (weights_row && it.key() == QLatin1String("version")))
            continue;
        if (it.key() == QLatin1String("initial_weights_id") && start_version.isDouble()) {
            parts << tr("%1: %2").arg(field,
                                      tr("learned weights v%1").arg(start_version.toInteger()));
            continue;
        }
        const QJsonObject edit = it.value().toObject();
        const auto value = [&](const char* side) {
            return AuditChangeText::value(it.key(), edit.value(QLatin1String(side)));
        };
        if (end && it.key() == QLatin1String("end_reason"))
            parts << tr("%1: %2").arg(
                field, EventText::endReason(end, it.value().toString().toStdString()));
        else if (!it.value().isObject() || !edit.contains(QStringLiteral("old")) ||
                 !edit.contains(QStringLiteral("new")))
            parts << tr("%1: %2").arg(field, AuditChangeText::value(it.key(), it.value()));
        else if (created && edit.value(QStringLiteral("old")).isNull())
            parts << tr("%1: %2").arg(field, value("new"));
        else if (removed && edit.value(QStringLiteral("new")).isNull())
            parts << tr("%1: %2").arg(field, value("old"));
        else
            parts << tr("%1: %2 → %3").arg(field, value("old"), value("new"));
    }
    return parts.join(QStringLiteral("; "));
}

QString AuditText::verification(const db::AuditVerification& v) {
    if (v.ok)
        return tr("The audit trail is intact: all %1 rows checked, none changed or removed.")
            .arg(v.rows_checked);
    if (v.bad_row)
        return tr("The audit trail has been changed: row %1 does not match what was recorded. "
                  "Rows from there on cannot be trusted.")
            .arg(*v.bad_row);
    return tr(
        "The audit trail has been changed: its last rows were removed (it ends before "
        "the last row recorded).");
}

}  // namespace exo::ui
