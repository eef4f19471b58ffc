#include "ui/report/trend_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <QFontMetricsF>
#include <QPainter>

#include "ui/plot/plot_canvas.h"
#include "ui/plot/plot_style.h"

namespace exo::ui {

bool TrendPlot::isUnfinished(int session) const {
    return session < static_cast<int>(unfinished.size()) &&
           unfinished[static_cast<std::size_t>(session)];
}

QRectF TrendPlot::paint(QPainter& p, const QRectF& rect) const {
    const auto n = static_cast<int>(warm.size());
    // The sessions sit at x = 1..n; the plot component draws x as "time", unlabelled here.
    std::vector<std::unique_ptr<SeriesData>> data;
    PlotCanvas canvas;
    canvas.setTitle(title);
    canvas.setYAxis(label, unit, decimals);
    canvas.setYRangeAuto(minimumSpan);
    canvas.setFixedTimeRange(0.5, std::max(1, n) + 0.5, true);  // session k at x = k
    canvas.setTimeAxisLabels(false);
    canvas.setAntialiasing(true);
    for (const TrendSeries& s : series) {
        std::vector<report::Sample> points;
        for (int i = 0; i < n && i < static_cast<int>(s.values.size()); ++i) {
            const auto& v = s.values[static_cast<std::size_t>(i)];
            // An unfinished session is marked, not joined: its figures are not comparable.
            if (isUnfinished(i)) continue;
            if (v && std::isfinite(*v)) points.push_back({i + 1.0, *v});
        }
        data.push_back(points.empty()
                           ? std::make_unique<SeriesData>(SeriesCapacity{1, 0, 0.1})
                           : std::make_unique<SeriesData>(SeriesData::fromPoints(points)));
        canvas.addSeries(s.name, *data.back(), {.colorIndex = s.colorIndex});
    }
    canvas.paint(p, rect);

    const QRectF a = canvas.lastPlotArea();
    const AxisRange& y = canvas.lastYRange();
    const TimeWindow& x = canvas.lastTimeWindow();
    const auto px = [&](double t) { return a.left() + (t - x.t0) / (x.t1 - x.t0) * a.width(); };
    const auto py = [&](double v) { return a.bottom() - (v - y.lo) / y.span() * a.height(); };
    const double px96 = p.device() ? p.device()->logicalDpiY() / 96.0 : 1.0;  // 1/96 inch
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    const auto cross = [&](const QPointF& at) {
        const double r = 6.0 * px96;
        p.setPen(QPen(QColor(0xC0, 0x30, 0x20), 1.5 * px96));
        p.drawLine(at + QPointF(-r, -r), at + QPointF(r, r));
        p.drawLine(at + QPointF(-r, r), at + QPointF(r, -r));
    };
    std::vector<bool> marked(static_cast<std::size_t>(n), false);
    for (const TrendSeries& s : series) {
        const QColor color = plot_style::seriesColor(s.colorIndex);
        for (int i = 0; i < n && i < static_cast<int>(s.values.size()); ++i) {
            const auto& v = s.values[static_cast<std::size_t>(i)];
            if (!v || !std::isfinite(*v)) continue;
            // Kept inside the frame: an aborted session's figure may be far off the others.
            const QPointF at(px(i + 1.0), py(std::clamp(*v, y.lo, y.hi)));
            p.setPen(QPen(color, 1.5 * px96));
            p.setBrush(warm[static_cast<std::size_t>(i)] ? QBrush(color) : QBrush(Qt::white));
            p.drawEllipse(at, 3.5 * px96, 3.5 * px96);
            if (isUnfinished(i)) cross(at);
            marked[static_cast<std::size_t>(i)] = true;
        }
    }
    // An unfinished session without a figure: its cross on the axis.
    for (int i = 0; i < n; ++i) {
        if (isUnfinished(i) && !marked[static_cast<std::size_t>(i)]) {
            cross(QPointF(px(i + 1.0), a.bottom() - 8.0 * px96));
        }
    }
    // The sessions' ids under the axis; every k-th when they are many.
    QFont font = p.font();
    font.setPixelSize(static_cast<int>(std::lround(plot_style::kLabelPixels * px96)));
    p.setFont(font);
    p.setPen(plot_style::text());
    const QFontMetricsF fm(font, p.device());
    const double widest = std::max(1.0, fm.horizontalAdvance(QStringLiteral("#8888")));
    const int every =
        std::max(1, static_cast<int>(std::ceil(widest / (a.width() / std::max(1, n)))));
    for (int i = 0; i < n && i < sessionLabels.size(); i += every) {
        const QRectF box(px(i + 1.0) - widest, a.bottom() + plot_style::kTickLength * px96,
                         2 * widest, fm.height());
        p.drawText(box, Qt::AlignHCenter | Qt::AlignTop, sessionLabels[i]);
    }
    p.restore();
    return a;
}

}  // namespace exo::ui
