#include "ui/report/session_report.h"

#include "ui/report/session_text.h"

#include <memory>

#include <QCoreApplication>
#include <QPainter>

#include "ui/plot/plot_style.h"
#include "ui/report/controller_text.h"
#include "ui/report/impedance_report_pages.h"
#include "ui/report/report_document.h"
#include "ui/report/report_flow.h"
#include "ui/report/session_report_tables.h"

namespace exo::ui {
namespace {

namespace tables = session_tables;

struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SessionReport)
};

constexpr int kPlotsPerPage = 4;  // one column, full width: a 10-minute session stays legible

// Plots [first, first + kPlotsPerPage) of the paper's eight, stacked into `area`.
void paintPlots(QPainter& p, const QRectF& area, const report::SessionReportData& d,
                const SessionPlotData* data, int first, SessionReportLayout& layout) {
    if (data == nullptr) {
        p.setPen(plot_style::mutedText());
        p.setFont(ReportDocument::font(11.0));
        const QString why =
            d.log_error.empty()
                ? Tr::tr("No samples were recorded: nothing to plot.")
                : Tr::tr("The log cannot be read: %1").arg(QString::fromStdString(d.log_error));
        p.drawText(area, Qt::AlignCenter | Qt::TextWordWrap, why);
        return;
    }
    const double h = area.height() / kPlotsPerPage;
    for (int k = 0; k < kPlotsPerPage && first + k < CanvasCount; ++k) {
        const int i = first + k;
        PlotCanvas canvas;
        setUpSessionPlot(canvas, static_cast<SessionPlot>(i), *data, d.delta);
        canvas.setAntialiasing(true);
        canvas.paint(p, QRectF(area.left(), area.top() + k * h, area.width(), h));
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

SessionReportLayout writeSessionReport(const report::SessionReportData& d, const QString& path) {
    const QString code = QString::fromStdString(d.session.subject_code);
    ReportDocument doc(path, Tr::tr("ExoRehab session report"), code);
    SessionReportLayout layout;

    ReportFlow flow;
    flow.addTitle(Tr::tr("Session %1 · %2 · %3")
                      .arg(d.session.id)
                      .arg(code, SessionText::status(d.session.status)));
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
    flow.addPageBreak();
    if (d.impedance) {  // an assessment: what it measured comes before how the loop ran
        addAssessmentPage(flow, *d.impedance, layout.torque_frames);
        flow.addPageBreak();
    }
    // The series the plots point at: built once, shared by both pages.
    const std::unique_ptr<const SessionPlotData> data =
        d.log.series.samples > 0 ? std::make_unique<const SessionPlotData>(d.log.series) : nullptr;
    const int plot_pages = data ? CanvasCount / kPlotsPerPage : 1;
    for (int page = 0; page < plot_pages; ++page) {
        if (page > 0) flow.addPageBreak();
        flow.addHeading(page == 0 ? Tr::tr("Plots over the whole session: angles and tracking "
                                           "errors (degrees)")
                                  : Tr::tr("Plots over the whole session: torques (N m), the "
                                           "sliding variable and the network weights"));
        const int first = page * kPlotsPerPage;
        flow.addBlock(-1.0, [&d, &data, &layout, first](QPainter& p, const QRectF& area) {
            paintPlots(p, area, d, data.get(), first, layout);
        });
    }
    flow.addPageBreak();
    // The rows shown (a run of stalls is one), not the events stored.
    flow.addHeading(Tr::tr("Events (%1)").arg(tables::eventRowCount(d)));
    flow.addTable(tables::events(d));
    // The controller's internals, in SI units, for the engineer: after what the therapist
    // reads (issue 31).
    flow.addPageBreak();
    flow.addTitle(Tr::tr("Appendix: the controller and its loop (for the engineer)"));
    flow.addHeading(Tr::tr("Sliding surface and adaptation"));
    flow.addTable(tables::adaptation(d));
    flow.addHeading(Tr::tr("Exercise parameters (SI units: rad, s, rad/s)"));
    flow.addTable(tables::parameters(d.exercise_parameters, Tr::tr("(not stored)")));
    flow.addHeading(
        Tr::tr("Controller gains: %1").arg(ControllerText::name(d.session.controller_kind)));
    flow.addTable(tables::parameters(d.controller_gains, Tr::tr("(not stored)")));
    flow.addHeading(Tr::tr("Timing of the control loop"));
    flow.addTable(tables::timing(d));
    if (d.audit_head) {
        // The head of its time, in words a witness file keeps as they are: a chain rewritten
        // later no longer has this row with this hash (`audit verify --against`).
        flow.addHeading(Tr::tr("The audit trail when this report was made"));
        const QString line = QString::fromStdString(db::audit::headLine(*d.audit_head));
        flow.addBlock(6.0, [line](QPainter& p, const QRectF& area) {
            p.save();
            p.setPen(plot_style::text());
            // Monospaced, without ligatures: "ff" must stay two letters when copied out.
            QFont mono = ReportDocument::font(8.0);
            mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
            mono.setStyleHint(QFont::Monospace);
            p.setFont(mono);
            p.drawText(area, Qt::AlignLeft | Qt::AlignVCenter, line);
            p.restore();
        });
    }

    layout.pages = flow.plan(doc.device(), doc.body());
    const int first_plot_block = d.impedance ? 1 : 0;
    if (d.impedance) layout.assessment_page = flow.blockPlacement(0).page;
    for (int i = 0; i < CanvasCount; ++i) {
        const int block = first_plot_block + (data ? i / kPlotsPerPage : 0);
        layout.plot_pages[static_cast<std::size_t>(i)] = flow.blockPlacement(block).page;
    }
    doc.start(layout.pages);
    flow.paint(doc);
    doc.finish();
    return layout;
}

}  // namespace exo::ui
