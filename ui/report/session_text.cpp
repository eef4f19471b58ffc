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
        case db::SessionStatus::Stopped:
            return tr("stopped");
    }
    return {};
}

namespace {
// The Session page's pickers' context: one translation for the picker and every list.
constexpr const char* kPickers = "exo::ui::SessionControls";
QString picker(const char* text) { return QCoreApplication::translate(kPickers, text); }
}  // namespace

QString SessionText::backend(const std::string& name) {
    if (name == "sim") return picker("Simulator");
    if (name == "can-emulated") return picker("Emulated CAN");
    if (name.rfind("can:", 0) == 0)
        return QCoreApplication::translate("exo::ui::AuditChangeText", "SocketCAN %1")
            .arg(QString::fromStdString(name.substr(4)));
    return QString::fromStdString(name);
}

QString SessionText::recorded(std::int64_t samples, double span_s) {
    return tr("%1 samples over %2 s")
        .arg(QLocale().toString(static_cast<qlonglong>(samples)),
             QLocale().toString(span_s, 'f', 1));
}

QString SessionText::exerciseTime(const std::optional<db::ExerciseTime>& x) {
    if (!x) return QStringLiteral("—");
    return tr("%1 of %2", "exercise time delivered of planned, mm:ss")
        .arg(minutes(x->delivered), minutes(x->planned));
}

QString SessionText::minutes(double s) {
    const long total = s > 0.0 ? static_cast<long>(s + 1e-6) : 0;
    return QStringLiteral("%1:%2")
        .arg(total / 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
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
