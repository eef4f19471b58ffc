#include "ui/report/session_text.h"

#include <QDateTime>

namespace exo::ui {

QString SessionText::status(db::SessionStatus status) {
    switch (status) {
        case db::SessionStatus::Running:
            return tr("running");
        case db::SessionStatus::Completed:
            return tr("completed");
        case db::SessionStatus::Aborted:
            return tr("aborted");
        case db::SessionStatus::Interrupted:
            return tr("interrupted");
        case db::SessionStatus::EndedEarly:
            return tr("ended early");
    }
    return {};
}

QString SessionText::localTime(const std::string& iso_utc, bool seconds) {
    const QDateTime t = QDateTime::fromString(QString::fromStdString(iso_utc), Qt::ISODateWithMs);
    if (!t.isValid()) return QString::fromStdString(iso_utc);
    return t.toLocalTime().toString(seconds ? QStringLiteral("yyyy-MM-dd HH:mm:ss")
                                            : QStringLiteral("yyyy-MM-dd HH:mm"));
}

}  // namespace exo::ui
