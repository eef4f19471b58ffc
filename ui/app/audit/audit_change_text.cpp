#include "ui/app/audit/audit_change_text.h"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include "db/session_repository.h"
#include "services/accounts/role.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/common/units.h"
#include "ui/app/subjects/subject_table_model.h"
#include "ui/report/controller_text.h"
#include "ui/report/session_text.h"

namespace exo::ui {
namespace {

// How a value reads: its kind decides the words and the unit.
enum class Kind {
    Plain,       // a string, a number, a boolean as they are (numbers in the locale)
    Kilograms,   // the subject's mass
    Metres,      // the subject's height
    Sex,         // "F", "M"
    Side,        // "left", "right", none
    Range,       // [min, max] in rad, none: the device's range
    Motion,      // {a_rad, b_rad, omega_rad_s, phi_rad}
    Seconds,     // a duration or a time on the exercise clock
    Role,        // "admin", "therapist"
    Status,      // a session's stored status
    Via,         // "gui", "cli"
    Reason,      // why a login was refused
    Event,       // the session event's code name
    Phase,       // where the exercise's clock stood still: approach, hold, return
    StoppedBy,   // who asked for a stop (db/stop_cause.h's keys)
    Controller,  // "nn-itsm", ...
    Backend,     // "sim", "can-emulated", "can:IFACE"
    Session,     // a session's id
    Weights,     // a weights set's id, none: from zero
    Report,      // which report ("progress")
    UtcTime,     // ISO-8601 UTC
};

struct Field {
    const char* context;  // the translation context of the label: the form's own
    const char* label;
    Kind kind;
};

constexpr const char* kSubjectForm = "exo::ui::SubjectFormDialog";
constexpr const char* kExerciseForm = "exo::ui::ExerciseEditor";
constexpr const char* kSessionForm = "exo::ui::SessionControls";
constexpr const char* kAccountsForm = "exo::ui::AccountsDialog";
constexpr const char* kOwn = "exo::ui::AuditChangeText";

const std::map<QString, Field>& fields() {
    static const std::map<QString, Field> table = {
        // Subjects (services/records/change_set: subjectFields), as the subject form says.
        {"code",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Code"), Kind::Plain}},
        {"sex", {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Sex"), Kind::Sex}},
        {"birth_year",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Birth year"),
          Kind::Plain}},
        {"body_mass_kg",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Body mass"),
          Kind::Kilograms}},
        {"height_m",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Height"), Kind::Metres}},
        {"dominant_side",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Dominant side"),
          Kind::Side}},
        {"rom_shoulder",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Shoulder range"),
          Kind::Range}},
        {"rom_elbow",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Elbow range"),
          Kind::Range}},
        {"notes",
         {kSubjectForm, QT_TRANSLATE_NOOP("exo::ui::SubjectFormDialog", "Notes"), Kind::Plain}},
        {"archived",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Archived"), Kind::Plain}},
        // Exercises (exerciseFields), as the exercise editor says.
        {"name",
         {kExerciseForm, QT_TRANSLATE_NOOP("exo::ui::ExerciseEditor", "Name"), Kind::Plain}},
        {"duration_s",
         {kExerciseForm, QT_TRANSLATE_NOOP("exo::ui::ExerciseEditor", "Duration"), Kind::Seconds}},
        {"ramp_in_s",
         {kExerciseForm, QT_TRANSLATE_NOOP("exo::ui::ExerciseEditor", "Ramp-in"), Kind::Seconds}},
        {"motion_shoulder",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Shoulder motion"), Kind::Motion}},
        {"motion_elbow",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Elbow motion"), Kind::Motion}},
        // Sessions and their weights (db/session_audit), as the Session page says.
        {"exercise",
         {kSessionForm, QT_TRANSLATE_NOOP("exo::ui::SessionControls", "Exercise"), Kind::Plain}},
        {"controller",
         {kSessionForm, QT_TRANSLATE_NOOP("exo::ui::SessionControls", "Controller"),
          Kind::Controller}},
        {"backend",
         {kSessionForm, QT_TRANSLATE_NOOP("exo::ui::SessionControls", "Backend"), Kind::Backend}},
        {"initial_weights_id",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Starting weights"), Kind::Weights}},
        // Shown in place of the id it comes with (AuditText::changes), never on its own line.
        {"initial_weights_version",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Starting weights' version"),
          Kind::Plain}},
        // A session event's times: t joins the log; tau is the exercise's clock the lists show.
        {"t", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Session time"), Kind::Seconds}},
        {"tau",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Exercise time"), Kind::Seconds}},
        {"phase", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Phase"), Kind::Phase}},
        {"phase_elapsed",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Time in the phase"), Kind::Seconds}},
        {"stopped_by",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Stopped by"), Kind::StoppedBy}},
        {"event", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Event"), Kind::Event}},
        {"status", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Status"), Kind::Status}},
        {"end_reason",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "How it ended"), Kind::Plain}},
        {"session_id",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Session"), Kind::Session}},
        {"version", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Version"), Kind::Plain}},
        {"learned_in_session",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Learned in session"),
          Kind::Session}},
        {"note", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Note"), Kind::Plain}},
        // Exports and the rescue import (services/records/session_records).
        {"path", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "File"), Kind::Plain}},
        {"rows", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Rows"), Kind::Plain}},
        {"report", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Report"), Kind::Report}},
        {"lost_session_id",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Lost session"), Kind::Session}},
        {"samples", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Samples"), Kind::Plain}},
        {"subject_created",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Subject added"), Kind::Plain}},
        {"exercise_created",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Exercise added"), Kind::Plain}},
        {"run_by", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Run by"), Kind::Plain}},
        {"run_by_found",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Run by an account of this station"),
          Kind::Plain}},
        {"text",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Configuration text"), Kind::Plain}},
        // Accounts and logins (services/accounts), as the accounts dialog says.
        {"user_name",
         {kAccountsForm, QT_TRANSLATE_NOOP("exo::ui::AccountsDialog", "User name"), Kind::Plain}},
        {"display_name",
         {kAccountsForm, QT_TRANSLATE_NOOP("exo::ui::AccountsDialog", "Display name"),
          Kind::Plain}},
        {"role", {kAccountsForm, QT_TRANSLATE_NOOP("exo::ui::AccountsDialog", "Role"), Kind::Role}},
        {"disabled",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Disabled"), Kind::Plain}},
        {"via", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Where"), Kind::Via}},
        {"reason", {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Reason"), Kind::Reason}},
        {"failed_attempts",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Failed attempts"), Kind::Plain}},
        {"locked_until",
         {kOwn, QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "Locked until"), Kind::UtcTime}},
    };
    return table;
}

// No group separator: a birth year reads 1961, not 1,961.
QString number(double v) {
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(v, 'g', 6);
}

// Any JSON value as it is, numbers in the locale's format.
QString plain(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null:
        case QJsonValue::Undefined:
            return AuditChangeText::tr("(none)");
        case QJsonValue::Bool:
            return v.toBool() ? AuditChangeText::tr("yes") : AuditChangeText::tr("no");
        case QJsonValue::Double:
            return number(v.toDouble());
        case QJsonValue::String:
            return v.toString().isEmpty() ? AuditChangeText::tr("(empty)") : v.toString();
        case QJsonValue::Array:
        case QJsonValue::Object:
            return QString::fromUtf8(
                QJsonDocument::fromVariant(v.toVariant()).toJson(QJsonDocument::Compact));
    }
    return {};
}

QString fromContext(const char* context, const char* text) {
    return QCoreApplication::translate(context, text);
}

// One decimal, as the exercise editor's spin boxes show angles.
QString degrees(double rad) {
    return QLocale().toString(toDegrees(rad), 'f', 1) + QStringLiteral("°");
}

QString motion(const QJsonObject& m) {
    return AuditChangeText::tr("A %1, B %2, ω %3 rad/s, φ %4")
        .arg(degrees(m.value(QStringLiteral("a_rad")).toDouble()),
             degrees(m.value(QStringLiteral("b_rad")).toDouble()),
             number(m.value(QStringLiteral("omega_rad_s")).toDouble()),
             degrees(m.value(QStringLiteral("phi_rad")).toDouble()));
}

// As the Session page's picker names it (one list for every page and the reports).
QString controller(const QString& kind) { return ControllerText::name(kind.toStdString()); }

QString backend(const QString& name) {
    // Marked here so the string stays in this context's translations.
    (void)QT_TRANSLATE_NOOP("exo::ui::AuditChangeText", "SocketCAN %1");
    return SessionText::backend(name.toStdString());
}

QString reason(const QString& r) {
    if (r == QLatin1String("wrong password")) return AuditChangeText::tr("wrong password");
    if (r == QLatin1String("unknown user")) return AuditChangeText::tr("no account of that name");
    if (r == QLatin1String("locked out")) return AuditChangeText::tr("account locked out");
    if (r == QLatin1String("disabled")) return AuditChangeText::tr("account disabled");
    return r;
}

QString phase(const QString& key) {
    if (key == QLatin1String("approach"))
        return AuditChangeText::tr("moving to the start position");
    if (key == QLatin1String("hold")) return AuditChangeText::tr("paused");
    if (key == QLatin1String("return")) return AuditChangeText::tr("returning to rest");
    if (key == QLatin1String("exercise")) return AuditChangeText::tr("the exercise");
    return key;
}

QString stoppedBy(const QString& key) {
    if (key == QLatin1String("therapist")) return AuditChangeText::tr("the therapist");
    if (key == QLatin1String("recording_failed"))
        return AuditChangeText::tr("the application: the recording failed");
    if (key == QLatin1String("window_silent"))
        return AuditChangeText::tr("the application: its window stopped responding");
    if (key == QLatin1String("quit"))
        return AuditChangeText::tr("the application: it was closed during the session");
    if (key == QLatin1String("assessment_done"))
        return AuditChangeText::tr("the assessment: its last stretch was done");
    return key;
}

QString event(const QString& code) {
    if (code == QLatin1String("stop_requested")) return AuditChangeText::tr("stop asked");
    if (code == QLatin1String("emergency_stop")) return AuditChangeText::tr("emergency stop");
    if (code == QLatin1String("state_changed")) return AuditChangeText::tr("change of state");
    return code;
}

std::optional<std::string> text(const QJsonValue& v) {
    if (!v.isString()) return std::nullopt;
    return v.toString().toStdString();
}

// The value in its kind's words; none where the value is not of the kind's form (then it
// reads as it is).
std::optional<QString> worded(Kind kind, const QJsonValue& v) {
    switch (kind) {
        case Kind::Plain:
            return std::nullopt;
        case Kind::Kilograms:
            if (!v.isDouble()) return std::nullopt;
            return fromContext("exo::ui::SubjectTableModel", "%1 kg")
                .arg(formatNumber(v.toDouble(), 1));
        case Kind::Metres:
            if (!v.isDouble()) return std::nullopt;
            return fromContext("exo::ui::SubjectTableModel", "%1 m")
                .arg(formatNumber(v.toDouble(), 2));
        case Kind::Sex:
            if (!v.isString() || v.toString().size() != 1) return std::nullopt;
            return SubjectTableModel::formatSex(v.toString().at(0).toLatin1());
        case Kind::Side:
            if (v.isNull()) return SubjectTableModel::formatSide(std::nullopt);
            if (v.toString() != QLatin1String("left") && v.toString() != QLatin1String("right"))
                return std::nullopt;
            return SubjectTableModel::formatSide(text(v));
        case Kind::Range: {
            if (v.isNull()) return SubjectTableModel::formatRange(std::nullopt);
            const QJsonArray a = v.toArray();
            if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble()) return std::nullopt;
            return SubjectTableModel::formatRange(
                db::RangeOfMotion{a[0].toDouble(), a[1].toDouble()});
        }
        case Kind::Motion:
            if (!v.isObject()) return std::nullopt;
            return motion(v.toObject());
        case Kind::Seconds:
            if (!v.isDouble()) return std::nullopt;
            return AuditChangeText::tr("%1 s").arg(number(v.toDouble()));
        case Kind::Role:
            try {
                return AccountText::role(accounts::parseRole(v.toString().toStdString()));
            } catch (const std::invalid_argument&) {
                return std::nullopt;
            }
        case Kind::Status:
            try {
                return SessionText::status(db::parseSessionStatus(v.toString().toStdString()));
            } catch (const std::exception&) {
                return std::nullopt;
            }
        case Kind::Via:
            if (v.toString() == QLatin1String("gui"))
                return AuditChangeText::tr("in the application");
            if (v.toString() == QLatin1String("cli"))
                return AuditChangeText::tr("on the command line");
            return std::nullopt;
        case Kind::Reason:
            return v.isString() ? std::optional(reason(v.toString())) : std::nullopt;
        case Kind::Event:
            return v.isString() ? std::optional(event(v.toString())) : std::nullopt;
        case Kind::Phase:
            return v.isString() ? std::optional(phase(v.toString())) : std::nullopt;
        case Kind::StoppedBy:
            return v.isString() ? std::optional(stoppedBy(v.toString())) : std::nullopt;
        case Kind::Controller:
            return v.isString() ? std::optional(controller(v.toString())) : std::nullopt;
        case Kind::Backend:
            return v.isString() ? std::optional(backend(v.toString())) : std::nullopt;
        case Kind::Session:
            if (!v.isDouble()) return std::nullopt;
            return AuditChangeText::tr("#%1").arg(v.toInteger());
        case Kind::Weights:
            if (v.isNull()) return AuditChangeText::tr("none (learning from zero)");
            if (!v.isDouble()) return std::nullopt;
            // A row from before the version was stored beside the id: the id, named as a
            // record's, so it is not read as the set's version.
            return AuditChangeText::tr("learned set, record %1").arg(v.toInteger());
        case Kind::Report:
            if (v.toString() == QLatin1String("progress"))
                return AuditChangeText::tr("progress report");
            return std::nullopt;
        case Kind::UtcTime:
            if (!v.isString()) return std::nullopt;
            return SessionText::localTime(v.toString().toStdString(), true);
    }
    return std::nullopt;
}

}  // namespace

QString AuditChangeText::field(const QString& key) {
    const auto it = fields().find(key);
    return it == fields().end() ? key : fromContext(it->second.context, it->second.label);
}

QString AuditChangeText::value(const QString& key, const QJsonValue& v) {
    const auto it = fields().find(key);
    if (it == fields().end()) return plain(v);
    return worded(it->second.kind, v).value_or(plain(v));
}

}  // namespace exo::ui
