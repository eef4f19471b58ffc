#include "ui/report/session_report_tables.h"

#include "db/audit_user.h"
#include "services/session/event_lines.h"
#include "ui/report/event_clock_text.h"
#include "ui/report/event_text.h"
#include "ui/report/session_text.h"

#include <optional>
#include <string_view>

#include <QCoreApplication>
#include <QLocale>

#include "ui/report/controller_text.h"
#include "ui/report/report_document.h"
#include "ui/report/report_format.h"

namespace exo::ui::session_tables {
namespace {

namespace rf = report_format;
using rf::fixed;
using rf::number;
using rf::qs;
constexpr double kDeg = rf::kDegreesPerRadian;

struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionReport)
};

QFont cellFont() { return ReportDocument::font(8.5); }
QFont headFont() { return ReportDocument::font(8.5, true); }

// Two columns, key and value; or four (two pairs a row) when `pairs` is set.
TextTable keyValues(const std::vector<std::pair<QString, QString>>& kv, bool pairs) {
    std::vector<TextTable::Column> columns;
    if (pairs) {
        columns = {{{}, 1.0}, {{}, 1.3}, {{}, 1.0}, {{}, 1.3}};
    } else {
        columns = {{{}, 1.0}, {{}, 2.6}};
    }
    TextTable t(std::move(columns), cellFont(), headFont());
    const std::size_t step = pairs ? 2 : 1;
    for (std::size_t i = 0; i < kv.size(); i += step) {
        QStringList cells{kv[i].first + QStringLiteral(":"), kv[i].second};
        if (pairs && i + 1 < kv.size() && !kv[i + 1].first.isEmpty())
            cells << kv[i + 1].first + QStringLiteral(":") << kv[i + 1].second;
        t.addRow(cells);
    }
    return t;
}

// As stored: "left" or "right"; said in the reader's language.
QString side(const std::optional<std::string>& stored) {
    if (!stored) return QStringLiteral("—");
    if (*stored == "left") return Tr::tr("left", "the dominant side");
    if (*stored == "right") return Tr::tr("right", "the dominant side");
    return qs(*stored);
}

QString realtimeSetup(const nlohmann::json& timing) {
    const auto it = timing.find("realtime_setup");
    const QString setup =
        it != timing.end() && it->is_string() ? qs(it->get<std::string>()) : QStringLiteral("—");
    // Kept as data since issue 27: said first, in the reader's language.
    const auto fifo = timing.find("realtime_scheduling");
    if (fifo == timing.end() || !fifo->is_boolean()) return setup;
    const QString head =
        fifo->get<bool>()
            ? Tr::tr("real-time scheduling in effect (priority %1)")
                  .arg(timing.value("realtime_priority", 0))
            : Tr::tr("real-time scheduling NOT in effect: the loop ran with normal scheduling");
    // The loop's own words (priority, memory, CPU) are English: kept in English alone, the
    // stored facts said in the reader's language otherwise.
    if (QLocale().language() == QLocale::English) return head + QStringLiteral(". ") + setup;
    const auto locked = timing.find("memory_locked");
    if (locked == timing.end() || !locked->is_boolean()) return head;
    return head + QStringLiteral("; ") +
           (locked->get<bool>() ? Tr::tr("the loop's memory locked")
                                : Tr::tr("the loop's memory NOT all locked"));
}

}  // namespace

QString statusNotice(const report::SessionReportData& d) {
    const auto& series = d.log.series;
    const QString recorded =
        Tr::tr("This report shows what was recorded: %1.")
            .arg(SessionText::recorded(series.samples, series.t_last - series.t_first));
    switch (d.session.status) {
        case db::SessionStatus::Completed:
            return QString();
        case db::SessionStatus::Stopped:
            return Tr::tr(
                       "STOPPED: the therapist stopped the session before its planned end "
                       "(exercise given: %1); the arm was returned to rest. ")
                       .arg(SessionText::exerciseTime(d.session.exercise)) +
                   recorded;
        case db::SessionStatus::Interrupted:
            return Tr::tr(
                       "INTERRUPTED: the program ended before the session did (a crash, a "
                       "kill or a power cut). ") +
                   recorded;
        case db::SessionStatus::Aborted:
            return Tr::tr("ABORTED: the session was stopped before its end: %1. ")
                       .arg(EventText::endReason(d.session.end_cause, d.session.end_reason)) +
                   recorded;
        case db::SessionStatus::Running:
            return Tr::tr("STILL RUNNING: the session had not ended when this report was made. ") +
                   recorded;
        case db::SessionStatus::EndedEarly:
            // EventText::endReason says the arm was returned to rest: once, not twice.
            return Tr::tr("ENDED EARLY: a fault ended the exercise before its end. %1. ")
                       .arg(EventText::endReason(d.session.end_cause, d.session.end_reason)) +
                   recorded;
    }
    return QString();
}

TextTable subject(const report::SessionReportData& d) {
    if (!d.subject) {
        return keyValues({{Tr::tr("Code"), qs(d.session.subject_code)},
                          {Tr::tr("Record"), Tr::tr("not found in the file")}},
                         true);
    }
    const db::Subject& s = *d.subject;
    const QString age = rf::ageAt(s.birth_year, d.session.started_at);
    QString rom;
    for (int j = 0; j < kJoints; ++j) {
        const auto& r = s.rom[static_cast<std::size_t>(j)];
        if (!rom.isEmpty()) rom += QStringLiteral("; ");
        rom += (j == 0 ? Tr::tr("shoulder ") : Tr::tr("elbow ")) +
               (r ? Tr::tr("%1° to %2°").arg(fixed(r->min, 0, kDeg), fixed(r->max, 0, kDeg))
                  : Tr::tr("device limits"));
    }
    return keyValues({{Tr::tr("Code"), qs(s.code)},
                      {Tr::tr("Sex"), QString(QChar(s.sex))},
                      {Tr::tr("Age"), Tr::tr("%1 years (born %2)").arg(age).arg(s.birth_year)},
                      {Tr::tr("Dominant side"), side(s.dominant_side)},
                      {Tr::tr("Body mass"), Tr::tr("%1 kg").arg(fixed(s.body_mass_kg, 1))},
                      {Tr::tr("Height"), Tr::tr("%1 m").arg(fixed(s.height_m, 2))},
                      {Tr::tr("Allowed range"), rom}},
                     true);
}

TextTable session(const report::SessionReportData& d) {
    const db::SessionRecord& r = d.session;
    QString weights = Tr::tr("no: the learned weights started at zero");
    if (r.initial_weights_id) {
        weights = d.initial_weights
                      ? Tr::tr("yes: learned weights version %1, learned in session %2")
                            .arg(d.initial_weights->version)
                            .arg(d.initial_weights->session_id
                                     ? QString::number(*d.initial_weights->session_id)
                                     : Tr::tr("(unknown)"))
                      // Its version is gone with it: the record's id, named as such.
                      : Tr::tr("yes: learned weights no longer stored (record %1)")
                            .arg(*r.initial_weights_id);
    }
    const auto& series = d.log.series;
    const QString exercise =
        r.exercise ? Tr::tr("exercise %1").arg(SessionText::exerciseTime(r.exercise))
                   : Tr::tr("exercise %1 s").arg(fixed(number(d.metrics, "duration_s"), 1));
    return keyValues({{Tr::tr("Started"), SessionText::localTime(r.started_at, true)},
                      {Tr::tr("Ended"), r.ended_at ? SessionText::localTime(*r.ended_at, true)
                                                   : Tr::tr("— (no end stored)")},
                      {Tr::tr("Duration"),
                       Tr::tr("%1; recorded: %2", "the exercise, then the log's extent")
                           .arg(exercise, SessionText::recorded(series.samples,
                                                                series.t_last - series.t_first))},
                      {Tr::tr("Run by"), r.user_id == db::kBeforeAccountsUserId
                                             ? Tr::tr("(before accounts)")
                                             : QStringLiteral("%1 (%2)").arg(
                                                   qs(r.user_display_name), qs(r.user_name))},
                      {Tr::tr("Exercise"), qs(r.exercise_name)},
                      {Tr::tr("Controller"), ControllerText::name(r.controller_kind)},
                      {Tr::tr("Backend"), SessionText::backend(r.backend) +
                                              (r.realtime ? Tr::tr(", paced at the control rate")
                                                          : Tr::tr(", free-running (simulation)"))},
                      {Tr::tr("Real-time setup"), realtimeSetup(d.timing)},
                      {Tr::tr("Status"), SessionText::status(r.status)},
                      {Tr::tr("End reason"), r.end_reason || r.end_cause
                                                 ? EventText::endReason(r.end_cause, r.end_reason)
                                                 : QStringLiteral("—")},
                      {Tr::tr("Learned weights"), weights},
                      {Tr::tr("Therapist note"), r.note.empty() ? Tr::tr("(none)") : qs(r.note)}},
                     false);
}

TextTable metrics(const report::SessionReportData& d) {
    TextTable t({{Tr::tr("Per joint"), 2.6},
                 {Tr::tr("Shoulder"), 1.0, Qt::AlignRight},
                 {Tr::tr("Elbow"), 1.0, Qt::AlignRight}},
                cellFont(), headFont());
    const auto& m = d.metrics;
    const bool after = number(m, "duration_s").value_or(0.0) > 10.0;
    // A session that did not end has no stored metrics: the figures the log gives instead,
    // marked " *".
    const auto& lf = d.log.figures;
    const bool fallback = !m.contains("rms_error") && lf.exercise_samples > 0;
    using LogValue = double (*)(const report::JointLogFigures&);
    const auto joints = [&](const QString& label, const char* key, int decimals, double scale,
                            bool only_after = false, LogValue from_log = nullptr) {
        QStringList row{label};
        for (int j = 0; j < kJoints; ++j) {
            if (only_after && !after) {
                row << QStringLiteral("—");
            } else if (fallback && from_log != nullptr) {
                row << fixed(from_log(lf.joint[static_cast<std::size_t>(j)]), decimals, scale) +
                           QStringLiteral(" *");
            } else {
                row << fixed(number(m, key, j), decimals, scale);
            }
        }
        t.addRow(row);
    };
    joints(Tr::tr("RMS tracking error after 10 s (°)"), "rms_error_after_10s", 3, kDeg, true);
    joints(Tr::tr("Max |tracking error| after 10 s (°)"), "max_abs_error_after_10s", 3, kDeg, true);
    joints(Tr::tr("RMS tracking error, whole exercise (°)"), "rms_error", 3, kDeg, false,
           [](const report::JointLogFigures& f) { return f.rms_e; });
    joints(Tr::tr("Max |tracking error|, whole exercise (°)"), "max_abs_error", 3, kDeg, false,
           [](const report::JointLogFigures& f) { return f.max_abs_e; });
    joints(Tr::tr("Transient over (last |e| ≥ 0.57°) (s)"), "settling_time_s", 3, 1.0);
    QStringList rom{Tr::tr("Range of motion reached (°)")};
    QStringList rms{Tr::tr("RMS torque (N m)")};
    for (const auto& jf : d.log.figures.joint) {
        rom << (d.log.figures.exercise_samples
                    ? Tr::tr("%1 to %2", "a range reached")
                          .arg(fixed(jf.q_min, 1, kDeg), fixed(jf.q_max, 1, kDeg))
                    : QStringLiteral("—"));
        rms << (d.log.figures.exercise_samples ? fixed(jf.rms_u, 2) : QStringLiteral("—"));
    }
    t.addRow(rom);
    joints(Tr::tr("Peak |torque| (N m)"), "peak_abs_u", 2, 1.0, false,
           [](const report::JointLogFigures& f) { return f.peak_abs_u; });
    t.addRow(rms);
    joints(Tr::tr("Torque limit (N m)"), "torque_limit", 2, 1.0);
    if (fallback) {
        t.addRow({Tr::tr("* from the recorded log: the session did not end, no metrics were "
                         "stored"),
                  QString(), QString()});
    }
    return t;
}

TextTable adaptation(const report::SessionReportData& d) {
    const auto& m = d.metrics;
    const auto& f = d.log.figures;
    const auto last = number(m, "last_time_s_above_delta");
    const bool stored = m.contains("last_time_s_above_delta");
    const std::optional<double> from_log = f.exercise_samples == 0 ? std::nullopt
                                           : f.last_above_s >= 0.0 ? std::optional(f.last_above_s)
                                                                   : std::nullopt;
    QString surface =
        stored ? (last ? Tr::tr("%1 s (the last time ||s|| ≥ delta)").arg(fixed(last, 3))
                       : Tr::tr("from the start (||s|| never reached delta)"))
        : f.exercise_samples == 0
            ? QStringLiteral("—")
            : (from_log ? Tr::tr("%1 s * (the last time ||s|| ≥ delta in the recorded log)")
                              .arg(fixed(from_log, 3))
                        : Tr::tr("from the start * (||s|| never reached delta in the log)"));
    QString frozen = Tr::tr("never (||s|| never reached delta)");
    if (f.any_above_delta) {
        frozen = f.frozen_from_s >= 0.0
                     ? Tr::tr("for good from t = %1 s; adapting for %2 s in all")
                           .arg(fixed(f.frozen_from_s, 3), fixed(f.adaptation_active_s, 3))
                     : Tr::tr("not frozen at the end (||s|| ≥ delta on the last sample)");
    }
    const bool after = number(m, "duration_s").value_or(0.0) > 10.0;
    const auto share = [&](const char* key) {
        const auto it = m.find("u_nn_share");
        if (!after && std::string_view(key) == "after_10s") return QStringLiteral("—");
        if (it == m.end() || !it->is_object()) return QStringLiteral("—");
        return fixed(number(*it, key), 0, 100.0) + QStringLiteral(" %");
    };
    return keyValues(
        {{Tr::tr("Time to the sliding surface"), surface},
         {Tr::tr("Dead zone delta"), fixed(d.delta, 3)},
         {Tr::tr("Peak ||s||"),
          Tr::tr("%1; after 10 s: %2")
              .arg(stored || f.exercise_samples == 0
                       ? fixed(number(m, "peak_s_norm"), 4)
                       : fixed(f.peak_s_norm, 4) + QStringLiteral(" *"),
                   after ? fixed(number(m, "peak_s_norm_after_10s"), 4) : QStringLiteral("—"))},
         {Tr::tr("Adaptation frozen (||s|| < delta)"), frozen},
         {Tr::tr("Final ||W_hat||"), stored || f.exercise_samples == 0
                                         ? fixed(number(m, "final_w_norm"), 4)
                                         : fixed(f.final_w_norm, 4) + QStringLiteral(" *")},
         {Tr::tr("Share of the torque from u_NN"),
          Tr::tr("first second %1, after 10 s %2").arg(share("first_1s"), share("after_10s"))},
         {Tr::tr("Torque at its limit"),
          Tr::tr("%1 control steps").arg(fixed(number(m, "saturated_steps"), 0))}},
        false);
}

TextTable parameters(const report::ParameterList& list, const QString& empty_text) {
    std::vector<std::pair<QString, QString>> kv;
    for (const auto& [name, value] : list) kv.emplace_back(qs(name), qs(value));
    if (kv.empty()) kv.emplace_back(empty_text, QString());
    return keyValues(kv, false);
}

TextTable timing(const report::SessionReportData& d) {
    TextTable t({{Tr::tr("Control loop (µs)"), 2.0},
                 {Tr::tr("mean"), 1.0, Qt::AlignRight},
                 {Tr::tr("99th percentile"), 1.0, Qt::AlignRight},
                 {Tr::tr("max"), 1.0, Qt::AlignRight}},
                cellFont(), headFont());
    const auto& j = d.timing;
    const auto figures = [&](const QString& label, const char* key) {
        const auto it = j.find(key);
        const nlohmann::json none = nlohmann::json::object();
        const nlohmann::json& o = it != j.end() && it->is_object() ? *it : none;
        t.addRow({label, fixed(number(o, "mean"), 1), fixed(number(o, "p99"), 1),
                  fixed(number(o, "max"), 1)});
    };
    figures(Tr::tr("Period"), "period_us");
    figures(Tr::tr("Wake-up latency"), "wakeup_latency_us");
    figures(Tr::tr("Compute"), "compute_us");
    const auto count = [&](const QString& label, const nlohmann::json& o, const char* key) {
        t.addRow({label, fixed(number(o, key), 0), QString(), QString()});
    };
    count(Tr::tr("Cycles"), j, "cycles");
    count(Tr::tr("Overruns (deadline missed)"), j, "overruns");
    count(Tr::tr("Telemetry samples dropped"), j, "telemetry_dropped");
    const auto rec = j.find("recorder");
    count(Tr::tr("Samples lost by the recorder"), rec != j.end() ? *rec : nlohmann::json::object(),
          "samples_lost");
    return t;
}

int eventRowCount(const report::SessionReportData& d) {
    int rows = 0;
    for (const services::EventLine& line : services::eventLines(d.events)) {
        if (!EventText::line(line, &EventClockText::at).isEmpty()) ++rows;
    }
    return rows;
}

TextTable events(const report::SessionReportData& d) {
    TextTable t({{Tr::tr("Time"), 1.1, Qt::AlignRight},
                 {Tr::tr("Kind"), 1.5},
                 {Tr::tr("Joint"), 0.6},
                 {Tr::tr("What happened"), 4.7}},
                cellFont(), headFont());
    for (const services::EventLine& line : services::eventLines(d.events)) {
        const db::StoredEvent& e = line.event;
        const QString words = EventText::line(line, &EventClockText::at);
        if (words.isEmpty()) continue;  // the state machine's internal steps
        // The safety trips stand out; a stall warning is not one.
        t.addRow(
            {EventClockText::at(e.time, e.t), EventText::kind(e.code),
             e.joint ? (*e.joint == 0 ? Tr::tr("shoulder") : Tr::tr("elbow")) : QString(), words},
            line.stalls <= 1 && EventText::isTrip(e.code));
    }
    if (d.events.empty()) t.addRow({QString(), Tr::tr("(no events stored)"), QString(), QString()});
    return t;
}

}  // namespace exo::ui::session_tables
