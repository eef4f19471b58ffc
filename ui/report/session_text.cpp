#include "ui/report/session_text.h"

#include <optional>

#include <QDateTime>
#include <QLocale>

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

namespace {

std::optional<QDateTime> parsedLocal(const std::string& iso_utc) {
    const QDateTime t = QDateTime::fromString(QString::fromStdString(iso_utc), Qt::ISODateWithMs);
    if (!t.isValid()) return std::nullopt;
    return t.toLocalTime();
}

}  // namespace

QString SessionText::localTime(const std::string& iso_utc, bool seconds) {
    const auto t = parsedLocal(iso_utc);
    if (!t) return QString::fromStdString(iso_utc);
    const QLocale locale;
    if (!seconds) return locale.toString(*t, QLocale::ShortFormat);
    // The long time format names the time zone; the short one with the seconds added.
    QString time = locale.timeFormat(QLocale::ShortFormat);
    if (!time.contains(QLatin1String("ss")))
        time.replace(QLatin1String("mm"), QLatin1String("mm:ss"));
    return locale.toString(t->date(), QLocale::ShortFormat) + QLatin1Char(' ') +
           locale.toString(t->time(), time);
}

QString SessionText::localTimeInWords(const std::string& iso_utc) {
    const auto t = parsedLocal(iso_utc);
    if (!t) return QString::fromStdString(iso_utc);
    const QLocale locale;
    //: The date in a sentence, in QDate's format letters (MMM: the month's short name).
    const QString date_format = tr("d MMM yyyy");
    //: A date, then a time, in a sentence: "17 Dec 2026, 11:28".
    return tr("%1, %2").arg(locale.toString(t->date(), date_format),
                            locale.toString(t->time(), QLocale::ShortFormat));
}

}  // namespace exo::ui
