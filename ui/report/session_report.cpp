#include "ui/report/session_report.h"

#include <memory>

#include <QCoreApplication>
#include <QPainter>

#include "ui/plot/plot_style.h"
#include "ui/report/report_document.h"
#include "ui/report/report_flow.h"
#include "ui/report/session_report_tables.h"

namespace exo::ui {
namespace {

namespace tables = session_tables;

struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionReport)
};

// The paper's eight plots, two columns by four rows, into `area`.
void paintPlots(QPainter& p, const QRectF& area, const SessionReportData& d,
                SessionReportLayout& layout) {
    if (d.log.series.samples == 0) {
        p.setPen(plot_style::mutedText());
        p.setFont(ReportDocument::font(11.0));
        const QString why =
            d.log_error.empty()
                ? Tr::tr("No samples were recorded: nothing to plot.")
                : Tr::tr("The log cannot be read: %1").arg(QString::fromStdString(d.log_error));
        p.drawText(area, Qt::AlignCenter | Qt::TextWordWrap, why);
        return;
    }
    const SessionPlotData data(d.log.series);
    const double w = area.width() / 2.0;
    const double h = area.height() / 4.0;
    for (int i = 0; i < CanvasCount; ++i) {
        PlotCanvas canvas;
        setUpSessionPlot(canvas, static_cast<SessionPlot>(i), data, d.delta);
        canvas.setAntialiasing(true);
        const QRectF cell(area.left() + (i % 2) * w, area.top() + (i / 2) * h, w, h);
        canvas.paint(p, cell);
        layout.plot_frames[static_cast<std::size_t>(i)] = canvas.lastPlotArea();
        layout.drawn_points[static_cast<std::size_t>(i)] = canvas.lastDrawnPointCount(0);
    }
}

TextTable noticeTable(const QString& notice) {
    TextTable t({{QString(), 1.0}}, ReportDocument::font(10.0, true),
                ReportDocument::font(10.0, true));
    t.addRow({notice}, true);
    t.setMarkFrame(QColor(0xC0, 0x30, 0x20));  // red: this session did not run to its end
    return t;
}

}  // namespace

SessionReportLayout writeSessionReport(const SessionReportData& d, const QString& path) {
    const QString code = QString::fromStdString(d.session.subject_code);
    ReportDocument doc(path, Tr::tr("ExoRehab session report"), code);
    SessionReportLayout layout;

    ReportFlow flow;
    flow.addTitle(Tr::tr("Session %1 · %2 · %3")
                      .arg(d.session.id)
                      .arg(code, tables::statusText(d.session.status)));
    if (const QString notice = tables::statusNotice(d); !notice.isEmpty()) {
        flow.addTable(noticeTable(notice));
    }
    flow.addHeading(Tr::tr("Subject"));
    flow.addTable(tables::subject(d));
    flow.addHeading(Tr::tr("Session"));
    flow.addTable(tables::session(d));
    flow.addHeading(
        Tr::tr("Tracking, per joint (over the exercise; the transient is the first 10 s)"));
    flow.addTable(tables::metrics(d));
    flow.addHeading(Tr::tr("Sliding surface and adaptation"));
    flow.addTable(tables::adaptation(d));
    flow.addPageBreak();
    flow.addHeading(Tr::tr("Exercise parameters (SI units: rad, s, rad/s)"));
    flow.addTable(tables::parameters(d.exercise_parameters, Tr::tr("(not stored)")));
    flow.addHeading(
        Tr::tr("Controller gains (%1)").arg(QString::fromStdString(d.session.controller_kind)));
    flow.addTable(tables::parameters(d.controller_gains, Tr::tr("(not stored)")));
    flow.addHeading(Tr::tr("Timing of the control loop"));
    flow.addTable(tables::timing(d));
    flow.addPageBreak();
    flow.addHeading(Tr::tr("Plots over the whole session (angles and errors in degrees)"));
    flow.addBlock(
        -1.0, [&d, &layout](QPainter& p, const QRectF& area) { paintPlots(p, area, d, layout); });
    flow.addPageBreak();
    flow.addHeading(Tr::tr("Events (%1)").arg(d.events.size()));
    flow.addTable(tables::events(d));

    layout.pages = flow.plan(doc.device(), doc.body());
    layout.plots_page = flow.blockPlacement(0).page;
    doc.start(layout.pages);
    flow.paint(doc);
    doc.finish();
    return layout;
}

}  // namespace exo::ui
