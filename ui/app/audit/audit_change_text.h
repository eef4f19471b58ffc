#pragma once
// One key of an audit row's changes (the JSON that services/records, services/accounts and
// db/session_audit write) and its value, in the words and units of the forms that set them:
// "Body mass: 72.5 kg", "Role: administrator", "Shoulder range: 10° to 150°". A key with no
// words here shows as stored, so a newer writer's key is never hidden.
#include <QCoreApplication>
#include <QJsonValue>
#include <QString>

namespace exo::ui {

class AuditChangeText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::AuditChangeText)
  public:
    // The field's name as its form labels it; an unknown key: the key.
    static QString field(const QString& key);
    // The value in that field's words and units; an unknown key's: the JSON value as it is.
    static QString value(const QString& key, const QJsonValue& value);
};

}  // namespace exo::ui
