#include "ui/report/impedance_report_pages.h"

#include <memory>

#include <QCoreApplication>
#include <QPainter>

#include "ui/plot/plot_canvas.h"
#include "ui/plot/plot_style.h"
#include "ui/report/impedance_text.h"
#include "ui/report/report_document.h"
#include "ui/report/report_format.h"

namespace exo::ui {
namespace {

struct Tr {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::ImpedanceReport)
};

TextTable paragraph(const QString& text) {
    TextTable t({{QString(), 1.0}}, ReportDocument::font(8.5), ReportDocument::font(8.5));
    t.addRow({text});
    return t;
}

TextTable mdcTable(const report::ImpedanceTrend& trend) {
    TextTable t({{Tr::tr("Figure"), 1.6},
                 {Tr::tr("Baseline (first assessment day)"), 1.3, Qt::AlignRight},
                 {Tr::tr("SEM"), 0.9, Qt::AlignRight},
                 {Tr::tr("MDC95"), 0.9, Qt::AlignRight},
                 {Tr::tr("From"), 1.6}},
                ReportDocument::font(8.0), ReportDocument::font(8.0, true));
    for (int j = 0; j < kJoints; ++j) {
        for (report::ImpedanceQuantity q : report::kTrendQuantityList) {
            const report::QuantityTrend& qt = trend.joints[static_cast<std::size_t>(j)].of(q);
            const QString unit = ImpedanceText::siUnit(q);
            const double scale = q == report::ImpedanceQuantity::RangeOfMotion
                                     ? report_format::kDegreesPerRadian
                                     : 1.0;  // the range in degrees
            const auto value = [&](double v) {
                return QStringLiteral("%1 %2").arg(ImpedanceText::number(v * scale, 3), unit);
            };
            t.addRow({ImpedanceText::figureTitle(j, q),
                      qt.baseline ? value(*qt.baseline) : QStringLiteral("—"),
                      qt.mdc ? value(qt.mdc->sem) : QStringLiteral("—"),
                      qt.mdc ? value(qt.mdc->mdc95) : QStringLiteral("—"),
                      qt.mdc ? Tr::tr("days with repeats: %1; their assessments: %2")
                                   .arg(qt.mdc->days)
                                   .arg(qt.mdc->measurements)
                             : Tr::tr("none yet: needs two assessments on one day")});
        }
    }
    return t;
}

void paintTorquePlots(QPainter& p, const QRectF& area, const report::SessionImpedanceData& d,
                      std::array<QRectF, kJoints>& frames) {
    const double h = area.height() / kJoints;
    for (int j = 0; j < kJoints; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        const QRectF cell(area.left(), area.top() + j * h, area.width(), h);
        const bool fitted = d.fit && d.fit->joints[ju].fitted && !d.measured[ju].empty();
        if (!fitted) {
            p.setPen(plot_style::mutedText());
            p.setFont(ReportDocument::font(10.0));
            p.drawText(cell, Qt::AlignCenter | Qt::TextWordWrap,
                       Tr::tr("%1: no fitted torque to plot.").arg(ImpedanceText::jointName(j)));
            continue;
        }
        const SeriesData measured = SeriesData::fromPoints(d.measured[ju]);
        const SeriesData model = SeriesData::fromPoints(d.fitted[ju]);
        PlotCanvas canvas;
        canvas.setTitle(
            Tr::tr("%1: the arm's torque, measured and fitted").arg(ImpedanceText::jointName(j)));
        canvas.setYAxis(Tr::tr("torque"), Tr::tr("N m"), 1);
        canvas.setYRangeAuto(0.5);
        canvas.setFixedTimeRange(d.measured[ju].front().t, d.measured[ju].back().t);
        canvas.setAntialiasing(true);
        canvas.addSeries(Tr::tr("measured (drives less the exoskeleton's model)"), measured,
                         {.colorIndex = 6});
        canvas.addSeries(Tr::tr("fitted model"), model, {.colorIndex = 1});
        canvas.paint(p, cell);
        frames[ju] = canvas.lastPlotArea();
    }
}

TextTable figuresTable(const db::StoredJointImpedance& joint) {
    TextTable t({{ImpedanceText::tableHeader(0), 1.1},
                 {ImpedanceText::tableHeader(1), 1.5, Qt::AlignRight},
                 {ImpedanceText::tableHeader(2), 1.5, Qt::AlignRight}},
                ReportDocument::font(8.5), ReportDocument::font(8.5, true));
    const auto rows = ImpedanceText::figureRows(joint);
    const auto unreliable = ImpedanceText::rowsNotReliable(joint);
    for (std::size_t r = 0; r < rows.size(); ++r) t.addRow(rows[r], false, unreliable[r]);
    return t;
}

}  // namespace

void addImpedanceTrendPage(ReportFlow& flow, const report::ImpedanceTrend& trend,
                           ImpedanceTrendGeometry& geometry) {
    flow.addHeading(
        Tr::tr("Joint impedance over the sessions (● assessment, ○ ordinary "
               "session; whiskers: 95 % intervals; band: MDC)"));
    flow.addTable(paragraph(impedanceTrendSummary(trend)));
    if (trend.empty()) return;
    flow.addBlock(190.0, [&trend, &geometry](QPainter& p, const QRectF& area) {
        geometry = paintImpedanceTrends(p, area, trend, ImpedanceTrendLayout::JointColumns);
    });
    flow.addHeading(
        Tr::tr("Minimal detectable change (MDC95 = 1.96·√2·SEM; SEM: the "
               "within-day standard deviation of repeated assessments)"));
    flow.addTable(mdcTable(trend));
}

void addAssessmentPage(ReportFlow& flow, const report::SessionImpedanceData& d,
                       std::array<QRectF, kJoints>& frames) {
    flow.addHeading(Tr::tr("Passive stretch assessment: the arm's joint impedance"));
    if (!d.fit) {
        flow.addTable(paragraph(Tr::tr("No estimate could be made from this session's log: %1")
                                    .arg(QString::fromStdString(d.error))));
    }
    flow.addBlock(120.0, [&d, &frames](QPainter& p, const QRectF& area) {
        paintTorquePlots(p, area, d, frames);
    });
    if (!d.fit) return;
    for (int j = 0; j < kJoints; ++j) {
        const db::StoredJointImpedance& joint = d.fit->joints[static_cast<std::size_t>(j)];
        flow.addHeading(ImpedanceText::jointName(j));
        if (const QString range = ImpedanceText::range(joint); !range.isEmpty())
            flow.addTable(paragraph(range));
        if (!joint.fitted) {
            flow.addTable(paragraph(ImpedanceText::notFitted(joint)));
            continue;
        }
        flow.addTable(figuresTable(joint));
        flow.addTable(paragraph(ImpedanceText::fitLine(joint)));
    }
}

}  // namespace exo::ui
