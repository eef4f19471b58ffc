#include "ui/report/progress_report.h"

#include "ui/report/session_text.h"

#include <QCoreApplication>
#include <QPainter>

#include "ui/plot/plot_style.h"
#include "ui/report/impedance_report_pages.h"
#include "ui/report/report_document.h"
#include "ui/report/report_flow.h"
#include "ui/report/report_format.h"
#include "ui/report/session_report_tables.h"
#include "ui/report/trend_plot.h"

namespace exo::ui {
namespace {

namespace rf = report_format;
using rf::fixed;
using rf::number;
using rf::qs;

struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::ProgressReport)
};

bool hasAfter10s(const report::ProgressSession& s) {
    return number(s.metrics, "duration_s").value_or(0.0) > 10.0;
}

// Stored as null when ||s|| never reached delta: on the surface from the start, 0 s.
std::optional<double> surfaceTime(const report::ProgressSession& s) {
    const auto it = s.metrics.find("last_time_s_above_delta");
    if (it == s.metrics.end()) return std::nullopt;
    return it->is_number() ? it->get<double>() : 0.0;
}

std::optional<double> rmsAfter(const report::ProgressSession& s, int joint) {
    if (!hasAfter10s(s)) return std::nullopt;
    const auto v = number(s.metrics, "rms_error_after_10s", joint);
    return v ? std::optional(*v * rf::kDegreesPerRadian) : std::nullopt;
}

QString startedFrom(const report::ProgressSession& s) {
    if (!s.warm_started) return Tr::tr("zero");
    if (!s.weights_version) return Tr::tr("learned (set gone)");
    return s.weights_from ? Tr::tr("session %1 (v%2)").arg(*s.weights_from).arg(*s.weights_version)
                          : Tr::tr("learned v%1").arg(*s.weights_version);
}

TextTable sessionsTable(const report::ProgressReportData& d) {
    TextTable t({{Tr::tr("Session"), 0.95, Qt::AlignRight},
                 {Tr::tr("Date"), 2.0},
                 {Tr::tr("Exercise"), 1.05},
                 {Tr::tr("Controller"), 1.45},
                 {Tr::tr("Status"), 1.35},
                 {Tr::tr("Started from"), 1.5},
                 {Tr::tr("RMS error shoulder (°)"), 1.1, Qt::AlignRight},
                 {Tr::tr("RMS error elbow (°)"), 1.1, Qt::AlignRight},
                 {Tr::tr("Time to sliding surface (s)"), 1.1, Qt::AlignRight},
                 {Tr::tr("Peak torque shoulder (N m)"), 1.1, Qt::AlignRight},
                 {Tr::tr("Peak torque elbow (N m)"), 1.1, Qt::AlignRight}},
                ReportDocument::font(7.5), ReportDocument::font(7.0, true));
    for (const report::ProgressSession& s : d.sessions) {
        const db::SessionRecord& r = s.session;
        t.addRow({QString::number(r.id), SessionText::localTime(r.started_at), qs(r.exercise_name),
                  SessionText::controller(r.controller_kind), SessionText::status(r.status),
                  startedFrom(s), fixed(rmsAfter(s, 0), 3), fixed(rmsAfter(s, 1), 3),
                  fixed(surfaceTime(s), 3), fixed(number(s.metrics, "peak_abs_u", 0), 2),
                  fixed(number(s.metrics, "peak_abs_u", 1), 2)},
                 s.warm_started);
    }
    if (d.sessions.empty()) t.addRow({QString(), Tr::tr("(no sessions stored)")});
    return t;
}

std::array<TrendPlot, ProgressReportLayout::kTrends> trends(const report::ProgressReportData& d) {
    std::array<TrendPlot, ProgressReportLayout::kTrends> plots;
    std::vector<bool> warm;
    std::vector<bool> unfinished;
    QStringList labels;
    TrendSeries rms[2] = {{Tr::tr("shoulder"), {}, 0}, {Tr::tr("elbow"), {}, 1}};
    TrendSeries peak[2] = {{Tr::tr("shoulder"), {}, 0}, {Tr::tr("elbow"), {}, 1}};
    TrendSeries surface{Tr::tr("last ||s|| ≥ delta"), {}, 2};
    for (const report::ProgressSession& s : d.sessions) {
        warm.push_back(s.warm_started);
        unfinished.push_back(s.session.status != db::SessionStatus::Completed);
        labels << QStringLiteral("#%1").arg(s.session.id);
        for (int j = 0; j < 2; ++j) {
            rms[j].values.push_back(rmsAfter(s, j));
            peak[j].values.push_back(number(s.metrics, "peak_abs_u", j));
        }
        surface.values.push_back(surfaceTime(s));
    }
    const auto trend = [&](const QString& title, const QString& label, const QString& unit,
                           int decimals, double span, std::vector<TrendSeries> series) {
        return TrendPlot{title, label,      unit,  decimals, span, std::move(series),
                         warm,  unfinished, labels};
    };
    plots[0] = trend(Tr::tr("RMS tracking error after 10 s"), Tr::tr("error"), Tr::tr("°"), 2, 0.05,
                     {rms[0], rms[1]});
    plots[1] = trend(Tr::tr("Time to the sliding surface"), Tr::tr("time"), Tr::tr("s"), 1, 1.0,
                     {surface});
    plots[2] =
        trend(Tr::tr("Peak torque"), Tr::tr("|u|"), Tr::tr("N m"), 1, 1.0, {peak[0], peak[1]});
    return plots;
}

}  // namespace

ProgressReportLayout writeProgressReport(const report::ProgressReportData& d, const QString& path) {
    const QString code = qs(d.subject.code);
    ReportDocument doc(path, Tr::tr("ExoRehab progress report"), code);
    ProgressReportLayout layout;
    ReportFlow flow;
    flow.addTitle(Tr::tr("Progress of subject %1").arg(code));
    const db::Subject& s = d.subject;
    TextTable who({{QString(), 1.0}}, ReportDocument::font(9.0), ReportDocument::font(9.0, true));
    who.addRow({Tr::tr("%1, born %2, %3 kg, %4 m. %5 sessions, %6 of them started from learned "
                       "weights (tinted rows, filled points).")
                    .arg(QString(QChar(s.sex)))
                    .arg(s.birth_year)
                    .arg(fixed(s.body_mass_kg, 1), fixed(s.height_m, 2))
                    .arg(d.sessions.size())
                    .arg(d.warmStartedCount())});
    flow.addTable(std::move(who));
    flow.addHeading(
        Tr::tr("Trends over the sessions (● from learned weights, ○ from zero, × did not "
               "complete)"));
    const auto plots = trends(d);
    flow.addBlock(195.0, [&plots, &layout](QPainter& p, const QRectF& area) {
        const double h = area.height() / ProgressReportLayout::kTrends;
        for (int i = 0; i < ProgressReportLayout::kTrends; ++i) {
            const QRectF cell(area.left(), area.top() + i * h, area.width(), h);
            layout.trend_frames[static_cast<std::size_t>(i)] =
                plots[static_cast<std::size_t>(i)].paint(p, cell);
        }
    });
    // The joint impedance's trends on a page of their own; without any, a line saying so.
    if (!d.impedance.empty()) flow.addPageBreak();
    addImpedanceTrendPage(flow, d.impedance, layout.impedance);
    flow.addPageBreak();
    flow.addHeading(Tr::tr("Sessions (oldest first; tinted: started from learned weights)"));
    TextTable note({{QString(), 1.0}}, ReportDocument::font(7.5), ReportDocument::font(7.5));
    note.addRow(
        {Tr::tr("RMS error: after the first 10 s (the transient), — for shorter "
                "sessions. Time to the sliding surface: the last time ||s|| ≥ delta, 0 "
                "when it never was. Peak torque: the largest |u| applied.")});
    flow.addTable(std::move(note));
    flow.addTable(sessionsTable(d));
    layout.pages = flow.plan(doc.device(), doc.body());
    layout.trends_page = flow.blockPlacement(0).page;
    layout.impedance_page = d.impedance.empty() ? 0 : flow.blockPlacement(1).page;
    doc.start(layout.pages);
    flow.paint(doc);
    doc.finish();
    return layout;
}

}  // namespace exo::ui
