#include "ui/app/audit_text.h"

#include <map>

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>

#include "db/audit_actions.h"

namespace exo::ui {
namespace {

namespace a = db::audit_action;

QString valueText(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null:
        case QJsonValue::Undefined:
            return AuditText::tr("(none)");
        case QJsonValue::Bool:
            return v.toBool() ? AuditText::tr("yes") : AuditText::tr("no");
        case QJsonValue::Double:
            return QString::number(v.toDouble(), 'g', 6);
        case QJsonValue::String:
            return v.toString().isEmpty() ? AuditText::tr("(empty)") : v.toString();
        case QJsonValue::Array:
        case QJsonValue::Object:
            return QString::fromUtf8(
                QJsonDocument::fromVariant(v.toVariant()).toJson(QJsonDocument::Compact));
    }
    return {};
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
        text = tr("weights %1").arg(id);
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

QString AuditText::changes(const std::string& json) {
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
    QStringList parts;
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QJsonObject edit = it.value().toObject();
        if (it.value().isObject() && edit.contains(QStringLiteral("old")) &&
            edit.contains(QStringLiteral("new")))
            parts << tr("%1: %2 → %3")
                         .arg(it.key(), valueText(edit.value(QStringLiteral("old"))),
                              valueText(edit.value(QStringLiteral("new"))));
        else
            parts << tr("%1: %2").arg(it.key(), valueText(it.value()));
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
