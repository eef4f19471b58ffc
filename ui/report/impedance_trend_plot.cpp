#include "ui/report/impedance_trend_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <QFontMetricsF>
#include <QPainter>

#include "ui/plot/plot_canvas.h"
#include "ui/plot/plot_style.h"
#include "ui/report/impedance_text.h"
#include "ui/report/report_format.h"

namespace exo::ui {

namespace {

// The y range that holds every interval and the band, on nice ticks.
AxisRange yRangeOf(const ImpedanceTrendPlot& plot) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const auto& pt : plot.points) {
        lo = std::min({lo, pt.low, pt.value});
        hi = std::max({hi, pt.high, pt.value});
    }
    if (plot.bandLow && plot.bandHigh) {
        lo = std::min(lo, *plot.bandLow);
        hi = std::max(hi, *plot.bandHigh);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) return niceRange(0.0, 1.0, 4, 0.1);
    const double pad = 0.05 * (hi - lo);
    return niceRange(lo - pad, hi + pad, 4, std::max(0.01, 0.1 * std::abs(hi)));
}

}  // namespace

ImpedanceTrendPlot::Geometry ImpedanceTrendPlot::paint(QPainter& p, const QRectF& rect) const {
    const int n = std::max(1, sessionCount);
    std::vector<report::Sample> line;
    for (const Point& pt : points) line.push_back({pt.session + 1.0, pt.value});
    const auto data = line.empty() ? std::make_unique<SeriesData>(SeriesCapacity{1, 0, 0.1})
                                   : std::make_unique<SeriesData>(SeriesData::fromPoints(line));
    const AxisRange range = yRangeOf(*this);
    PlotCanvas canvas;
    canvas.setTitle(title);
    canvas.setYAxis(label, unit, decimals);
    canvas.setYRangeFixed(range.lo, range.hi);
    canvas.setFixedTimeRange(0.5, n + 0.5, true);  // session k at x = k
    canvas.setTimeAxisLabels(false);
    canvas.setAntialiasing(true);
    canvas.addSeries(tr("fitted value"), *data, {.colorIndex = colorIndex});
    canvas.paint(p, rect);

    Geometry g;
    g.plotArea = canvas.lastPlotArea();
    g.y = canvas.lastYRange();
    const QRectF a = g.plotArea;
    const TimeWindow& x = canvas.lastTimeWindow();
    const auto px = [&](double t) { return a.left() + (t - x.t0) / (x.t1 - x.t0) * a.width(); };
    const auto py = [&](double v) { return a.bottom() - (v - g.y.lo) / g.y.span() * a.height(); };
    const double px96 = p.device() ? p.device()->logicalDpiY() / 96.0 : 1.0;  // 1/96 inch
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    QFont font = p.font();
    font.setPixelSize(static_cast<int>(std::lround(plot_style::kLabelPixels * px96)));
    p.setFont(font);
    const QFontMetricsF fm(font, p.device());
    if (bandLow && bandHigh) {
        const QRectF band(QPointF(a.left(), py(*bandHigh)), QPointF(a.right(), py(*bandLow)));
        g.band = band;
        QColor fill = plot_style::seriesColor(2);
        fill.setAlpha(48);
        p.fillRect(band, fill);
        p.setPen(plot_style::mutedText());
        p.drawText(band.adjusted(4 * px96, 1 * px96, -4 * px96, 0), Qt::AlignRight | Qt::AlignTop,
                   bandLabel);
    }
    const QColor own = plot_style::seriesColor(colorIndex);
    const double cap = 3.0 * px96;
    bool any_unreliable = false;
    for (const Point& pt : points) {
        const double cx = px(pt.session + 1.0);
        const QColor color = pt.reliable ? own : plot_style::mutedText();
        any_unreliable = any_unreliable || !pt.reliable;
        p.setPen(QPen(color, 1.2 * px96));
        const double top = py(std::min(pt.high, g.y.hi));
        const double bottom = py(std::max(pt.low, g.y.lo));
        p.drawLine(QPointF(cx, top), QPointF(cx, bottom));
        p.drawLine(QPointF(cx - cap, top), QPointF(cx + cap, top));
        p.drawLine(QPointF(cx - cap, bottom), QPointF(cx + cap, bottom));
        p.setPen(QPen(color, 1.5 * px96));
        p.setBrush(pt.assessment ? QBrush(color) : QBrush(Qt::white));
        p.drawEllipse(QPointF(cx, py(std::clamp(pt.value, g.y.lo, g.y.hi))), 3.5 * px96,
                      3.5 * px96);
    }
    if (any_unreliable) {
        p.setPen(plot_style::mutedText());
        p.drawText(a.adjusted(4 * px96, 1 * px96, -4 * px96, 0), Qt::AlignLeft | Qt::AlignTop,
                   tr("grey: not reliable (interval wider than the figure)"));
    }
    // The sessions' ids under the axis; every k-th when they are many.
    p.setPen(plot_style::text());
    const double widest = std::max(1.0, fm.horizontalAdvance(QStringLiteral("#8888")));
    const int every = std::max(1, static_cast<int>(std::ceil(widest / (a.width() / n))));
    for (int i = 0; i < n && i < sessionLabels.size(); i += every) {
        const QRectF box(px(i + 1.0) - widest, a.bottom() + plot_style::kTickLength * px96,
                         2 * widest, fm.height());
        p.drawText(box, Qt::AlignHCenter | Qt::AlignTop, sessionLabels[i]);
    }
    p.restore();
    return g;
}

ImpedanceTrendPlot impedanceTrendPlot(const report::ImpedanceTrend& trend, int joint,
                                      report::ImpedanceQuantity quantity) {
    const report::QuantityTrend& q = trend.joints[static_cast<std::size_t>(joint)].of(quantity);
    ImpedanceTrendPlot plot;
    plot.title = ImpedanceText::figureTitle(joint, quantity);
    plot.label = ImpedanceText::symbol(quantity);
    plot.unit = ImpedanceText::siUnit(quantity);
    plot.decimals = quantity == report::ImpedanceQuantity::Damping ? 2 : 1;
    plot.colorIndex = joint;
    plot.sessionCount = static_cast<int>(trend.sessions.size());
    // The range reads in degrees, as on the card.
    const double scale = quantity == report::ImpedanceQuantity::RangeOfMotion
                             ? report_format::kDegreesPerRadian
                             : 1.0;
    for (const report::TrendSession& s : trend.sessions)
        plot.sessionLabels << QStringLiteral("#%1").arg(s.session_id);
    for (const report::TrendPoint& pt : q.points)
        plot.points.push_back({pt.session, pt.figure.value * scale, pt.figure.ci_low * scale,
                               pt.figure.ci_high * scale, pt.from_assessment,
                               !report::notReliable(pt.figure)});
    if (q.mdc && q.baseline) {
        plot.bandLow = (*q.baseline - q.mdc->mdc95) * scale;
        plot.bandHigh = (*q.baseline + q.mdc->mdc95) * scale;
        plot.bandLabel = ImpedanceTrendPlot::tr("MDC ± %1")
                             .arg(ImpedanceText::number(q.mdc->mdc95 * scale, plot.decimals + 1));
    }
    return plot;
}

ImpedanceTrendGeometry paintImpedanceTrends(QPainter& p, const QRectF& area,
                                            const report::ImpedanceTrend& trend,
                                            ImpedanceTrendLayout layout) {
    ImpedanceTrendGeometry g{};
    const bool joint_rows = layout == ImpedanceTrendLayout::JointRows;
    const int columns = joint_rows ? report::kTrendQuantities : kJoints;
    const int rows = joint_rows ? kJoints : report::kTrendQuantities;
    const double w = area.width() / columns;
    const double h = area.height() / rows;
    for (int q = 0; q < report::kTrendQuantities; ++q) {
        const auto quantity = report::kTrendQuantityList[static_cast<std::size_t>(q)];
        for (int j = 0; j < kJoints; ++j) {
            const int column = joint_rows ? q : j;
            const int row = joint_rows ? j : q;
            const QRectF cell(area.left() + column * w, area.top() + row * h, w, h);
            g[static_cast<std::size_t>(q)][static_cast<std::size_t>(j)] =
                impedanceTrendPlot(trend, j, quantity).paint(p, cell);
        }
    }
    return g;
}

QString impedanceTrendSummary(const report::ImpedanceTrend& trend) {
    if (trend.empty())
        return ImpedanceTrendPlot::tr(
            "No joint impedance measured yet: run a passive stretch assessment on the Session "
            "page.");
    const int ordinary = static_cast<int>(trend.sessions.size()) - trend.assessments;
    QString text = ImpedanceTrendPlot::tr(
                       "Assessments: %1 (filled points). Ordinary sessions: %2 "
                       "(hollow points; one speed band: wider intervals). ")
                       .arg(trend.assessments)
                       .arg(ordinary);
    bool any_mdc = false;
    for (const report::JointTrend& j : trend.joints)
        for (const report::QuantityTrend& q : j.quantities) any_mdc = any_mdc || q.mdc;
    text += any_mdc ? ImpedanceTrendPlot::tr(
                          "Band: the first assessment day's mean ± the minimal detectable change "
                          "(MDC95 = 1.96·√2·SEM, SEM from assessments repeated on one day); a "
                          "point outside it has really changed.")
                    : ImpedanceTrendPlot::tr(
                          "No minimal detectable change yet: it needs two assessments on the "
                          "same day.");
    // The sessions whose fit of a joint failed are not drawn: say how many and the latest's
    // reason.
    for (int j = 0; j < kJoints; ++j) {
        const report::JointTrend& jt = trend.joints[static_cast<std::size_t>(j)];
        if (jt.not_fitted == 0 || !jt.last_not_fitted) continue;
        text += QLatin1Char(' ') + ImpedanceTrendPlot::tr(
                                       "%1: sessions not fitted: %2 of %3, not drawn; the "
                                       "latest: %4.")
                                       .arg(ImpedanceText::jointName(j))
                                       .arg(jt.not_fitted)
                                       .arg(trend.sessions.size())
                                       .arg(ImpedanceText::reason(*jt.last_not_fitted));
    }
    return text;
}

}  // namespace exo::ui
