#include "ui/plot/plot_canvas.h"

#include <QFontMetricsF>
#include <QLocale>
#include <QPaintDevice>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ui/plot/plot_style.h"

namespace exo::ui {

namespace st = plot_style;

namespace {
constexpr int kYIntervals = 4;

QString tickText(double v, int decimals, double step, const QString& suffix) {
    if (std::fabs(v) < std::fabs(step) * 1e-6) v = 0.0;    // no "-0"
    return QLocale().toString(v, 'f', decimals) + suffix;  // 0,5 in French
}
}  // namespace

PlotCanvas::PlotCanvas() {
    titleFont_.setPixelSize(st::kTitlePixels);
    titleFont_.setBold(true);
    labelFont_.setPixelSize(st::kLabelPixels);
    AutoRange::Settings s;
    s.intervals = kYIntervals;
    autoY_ = AutoRange(s);
}

void PlotCanvas::setYAxis(const QString& label, const QString& unit, int decimals) {
    yLabel_ = label;
    yUnit_ = unit;
    yDecimals_ = std::clamp(decimals, 0, 6);
    labelledY_ = AxisRange{0.0, 0.0, 0.0};
    ++generation_;
}

void PlotCanvas::setYRangeFixed(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
        throw std::invalid_argument(
            "PlotCanvas::setYRangeFixed: the range needs finite lo < hi (got " +
            std::to_string(lo) + ", " + std::to_string(hi) + ")");
    }
    yFixed_ = true;
    fixedY_ = AxisRange{lo, hi, (hi - lo) / kYIntervals};
}

void PlotCanvas::setYRangeAuto(double minimumSpan, bool nonNegative) {
    if (!(minimumSpan > 0.0) || !std::isfinite(minimumSpan)) {
        throw std::invalid_argument(
            "PlotCanvas::setYRangeAuto: the minimum span must be a positive number in the "
            "data's unit (e.g. 1 for degrees)");
    }
    AutoRange::Settings s = autoY_.settings();
    s.minimumSpan = minimumSpan;
    s.nonNegative = nonNegative;
    autoY_ = AutoRange(s);
    yFixed_ = false;
}

void PlotCanvas::setScrollingWindow(double seconds, double stepSeconds) {
    if (!(seconds > 0.0) || !(stepSeconds > 0.0) || stepSeconds > seconds) {
        throw std::invalid_argument(
            "PlotCanvas::setScrollingWindow: need 0 < stepSeconds <= seconds (e.g. 10 s, 1 s)");
    }
    time_.seconds = seconds;
    time_.stepSeconds = stepSeconds;
}

void PlotCanvas::setFixedTimeRange(double t0, double t1, bool exact) {
    if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0)) {
        throw std::invalid_argument("PlotCanvas::setFixedTimeRange: need finite t0 < t1 (s)");
    }
    time_.mode = TimeMode::Fixed;
    time_.fixedT0 = t0;
    time_.fixedT1 = t1;
    time_.fixedExact = exact;
}

int PlotCanvas::addSeries(const QString& name, const SeriesData& data, SeriesStyle style) {
    const int index = seriesCount();
    QPen pen(st::seriesColor(style.colorIndex >= 0 ? style.colorIndex : index), st::kSeriesWidth);
    // Past the palette's 7 colours, an automatic colour repeats: dash it to tell it apart.
    const bool repeats = style.colorIndex < 0 && index >= st::kSeriesColorCount;
    if (style.dashed || repeats) pen.setStyle(Qt::DashLine);
    const double nameWidth = QFontMetricsF(labelFont_).horizontalAdvance(name);
    series_.push_back(Series{name, &data, pen, {}, {}, 0, 0, nameWidth, {}});
    ++generation_;
    return index;
}

int PlotCanvas::addMarker(const QString& label, double value) {
    markers_.push_back(Marker{label, value});
    ++generation_;
    return static_cast<int>(markers_.size()) - 1;
}

void PlotCanvas::setMarkerValue(int marker, double value) {
    if (marker < 0 || marker >= static_cast<int>(markers_.size())) {
        throw std::out_of_range("PlotCanvas::setMarkerValue: no marker " + std::to_string(marker) +
                                " (there are " + std::to_string(markers_.size()) + ")");
    }
    if (markers_[static_cast<std::size_t>(marker)].value != value) ++generation_;
    markers_[static_cast<std::size_t>(marker)].value = value;
}

int PlotCanvas::lastDrawnPointCount(int series) const {
    if (series < 0 || series >= seriesCount()) return 0;
    return series_[static_cast<std::size_t>(series)].drawn;
}

std::pair<double, double> PlotCanvas::lastDrawnValueSpan(int series) const {
    std::pair<double, double> span{std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity()};
    if (series < 0 || series >= seriesCount()) return span;
    for (const ColumnStats& c : series_[static_cast<std::size_t>(series)].columns) {
        if (c.empty()) continue;
        span.first = std::min(span.first, c.min);
        span.second = std::max(span.second, c.max);
    }
    return span;
}

QRectF PlotCanvas::lastPlotArea() const {
    return QRectF(origin_ + plotArea_.topLeft() * scale_, plotArea_.size() * scale_);
}

void PlotCanvas::paint(QPainter& p, const QRectF& rect) {
    p.save();
    const QPaintDevice* device = p.device();
    const double dpi = device != nullptr ? device->logicalDpiY() : 96.0;
    scale_ = std::fabs(dpi / 96.0 - 1.0) < 0.01 ? 1.0 : dpi / 96.0;
    origin_ = QPointF(0.0, 0.0);
    QRectF r = rect;
    if (scale_ != 1.0) {  // lay out in 1/96 inch: the same plot on a PDF page
        p.translate(rect.topLeft());
        p.scale(scale_, scale_);
        r = QRectF(0.0, 0.0, rect.width() / scale_, rect.height() / scale_);
        origin_ = rect.topLeft();
    }
    p.setRenderHint(QPainter::Antialiasing, antialiasing_);

    double first = std::numeric_limits<double>::infinity();
    double last = -first;
    hasData_ = false;
    for (const Series& s : series_) {
        if (s.data->empty()) continue;
        hasData_ = true;
        first = std::min(first, s.data->firstTime());
        last = std::max(last, s.data->lastTime());
    }
    window_ = timeWindowFor(time_, hasData_, first, last);

    merged_ = true;
    // Columns: one per pixel on screen, one per 1/96 inch on paper (what a pixel is at 96 dpi:
    // finer costs the PDF bytes and time, and the eye sees no more).
    // Two passes at most: the y labels' width is known once the range is.
    for (int pass = 0; pass < 2; ++pass) {
        layout(r);
        const int columns =
            std::clamp(static_cast<int>(std::lround(plotArea_.width())), 1, st::kMaxColumns);
        double lo = 0.0;
        double hi = 0.0;
        const bool anyColumn = reduceAll(columns, &lo, &hi);
        updateYRange(anyColumn, lo, hi, last);
        const double reserved = yLabelWidth_;
        refreshLabels();
        if (std::fabs(yLabelWidth_ - reserved) <= 0.5) break;  // laid out for these labels
    }

    const int type = device != nullptr ? device->devType() : QInternal::UnknownDevice;
    const bool raster =
        type == QInternal::Widget || type == QInternal::Image || type == QInternal::Pixmap;
    if (layerCache_ && raster) {
        paintCachedLayer(p, rect, r);
        paintCachedData(p, r);
    } else {
        drawStaticLayer(p, r);
        for (Series& s : series_) s.committedPoints = 0;
        drawSeries(p, 0, std::numeric_limits<std::size_t>::max(), false);
    }
    p.restore();
}

void PlotCanvas::drawStaticLayer(QPainter& p, const QRectF& r) const {
    p.fillRect(r, st::background());
    drawAxes(p);
    drawMarkers(p);
    drawHeader(p);
}

void PlotCanvas::layout(const QRectF& r) {
    const QFontMetricsF titleFm(titleFont_);
    const QFontMetricsF labelFm(labelFont_);
    const double pad = st::kPadding;
    const double width = r.width() - 2 * pad;
    double legendWidth = 0.0;
    for (const Series& s : series_) legendWidth += legendEntryWidth(s);
    const double titleWidth = titleFm.horizontalAdvance(title_);
    // The legend sits right of the title when it fits, else flows in rows under it.
    int rows = 0;
    if (titleWidth + 3 * pad + legendWidth <= width) {
        double x = r.left() + pad + width - legendWidth + 2 * pad;
        for (Series& s : series_) {
            s.legendAt = QPointF(x, r.top() + pad + (titleFm.height() - labelFm.height()) / 2);
            x += legendEntryWidth(s);
        }
    } else if (!series_.empty()) {
        double x = r.left() + pad;
        rows = 1;
        for (Series& s : series_) {
            if (x > r.left() + pad && x + legendEntryWidth(s) - 2 * pad > r.left() + pad + width) {
                x = r.left() + pad;
                ++rows;
            }
            s.legendAt =
                QPointF(x, r.top() + pad + titleFm.height() + (rows - 1) * labelFm.height());
            x += legendEntryWidth(s);
        }
    }
    header_ =
        QRectF(r.left() + pad, r.top() + pad, width, titleFm.height() + rows * labelFm.height());

    if (yLabels_.isEmpty()) {
        yLabelWidth_ = labelFm.horizontalAdvance(QString("-88.") + QString(yDecimals_, '8'));
    }
    const double left = r.left() + pad + labelFm.height() + pad + yLabelWidth_ + st::kTickLength;
    const double right = r.right() - pad - labelFm.horizontalAdvance(QStringLiteral("888 min")) / 2;
    const double top = header_.bottom() + pad + labelFm.height() / 2;
    const double bottom = r.bottom() - pad - labelFm.height() - st::kTickLength;
    // Whole units: crisp one-pixel frame and grid lines without antialiasing.
    const double l = std::round(left);
    const double t = std::round(top);
    plotArea_ = QRectF(QPointF(l, t), QPointF(std::max(l + 1.0, std::round(right)),
                                              std::max(t + 1.0, std::round(bottom))));
    outer_ = r;
}

bool PlotCanvas::reduceAll(int columns, double* lo, double* hi) {
    bool any = false;
    *lo = std::numeric_limits<double>::infinity();
    *hi = -*lo;
    for (Series& s : series_) {
        s.columns.resize(static_cast<std::size_t>(columns));  // no allocation once warmed
        s.data->reduceInto(window_.t0, window_.t1, s.columns, s.reduction);
        merged_ = merged_ && s.reduction.merged;
        for (const ColumnStats& c : s.columns) {
            if (c.empty()) continue;
            any = true;
            *lo = std::min(*lo, c.min);
            *hi = std::max(*hi, c.max);
        }
    }
    if (any) {
        for (const Marker& m : markers_) {
            *lo = std::min(*lo, m.value);
            *hi = std::max(*hi, m.value);
        }
    }
    return any;
}

void PlotCanvas::updateYRange(bool hasData, double lo, double hi, double now) {
    if (yFixed_) {
        yRange_ = fixedY_;
    } else if (hasData) {
        yRange_ = autoY_.update(lo, hi, now);
    } else if (!autoY_.hasRange()) {
        yRange_ = AxisRange{0.0, 1.0, 1.0 / kYIntervals};
    }
}

void PlotCanvas::refreshLabels() {
    const QFontMetricsF labelFm(labelFont_);
    if (!(labelledY_ == yRange_) || yLabels_.isEmpty()) {
        labelledY_ = yRange_;
        yLabels_.clear();
        const int decimals = std::clamp(std::max(yDecimals_, decimalsForStep(yRange_.step)), 0, 6);
        double widest = 0.0;
        for (int k = 0; k <= kYIntervals; ++k) {
            yLabels_.push_back(tickText(yRange_.lo + k * yRange_.step, decimals, yRange_.step, {}));
            widest = std::max(widest, labelFm.horizontalAdvance(yLabels_.back()));
        }
        yLabelWidth_ = widest;
    }
    if (!(labelledX_ == window_) || xLabels_.isEmpty()) {
        labelledX_ = window_;
        xLabels_.clear();
        const double unit = window_.inMinutes ? 60.0 : 1.0;
        const QString suffix = window_.inMinutes ? tr(" min") : tr(" s");
        const double step = window_.tickStep / unit;
        const int decimals = std::min(1, decimalsForStep(step));
        for (int k = 0; k <= window_.intervals; ++k) {
            xLabels_.push_back(tickText(window_.t0 / unit + k * step, decimals, step, suffix));
        }
    }
}

double PlotCanvas::yToPixel(double v) const {
    return plotArea_.bottom() - (v - yRange_.lo) / yRange_.span() * plotArea_.height();
}

void PlotCanvas::drawAxes(QPainter& p) const {
    const QRectF& a = plotArea_;
    p.setPen(QPen(st::grid(), 1.0));
    for (int k = 1; k < kYIntervals; ++k) {
        const double y = a.bottom() - a.height() * k / kYIntervals;
        p.drawLine(QPointF(a.left(), y), QPointF(a.right(), y));
    }
    for (int k = 1; timeAxisLabels_ && k < window_.intervals; ++k) {
        const double x = a.left() + a.width() * k / window_.intervals;
        p.drawLine(QPointF(x, a.top()), QPointF(x, a.bottom()));
    }
    p.setPen(QPen(st::frame(), 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(a);

    p.setFont(labelFont_);
    const QFontMetricsF fm(labelFont_);
    const double h = fm.height();
    p.setPen(st::text());
    for (int k = 0; k <= kYIntervals && k < yLabels_.size(); ++k) {
        const double y = a.bottom() - a.height() * k / kYIntervals;
        p.drawLine(QPointF(a.left() - st::kTickLength, y), QPointF(a.left(), y));
        const QRectF box(a.left() - st::kTickLength - 2 - yLabelWidth_, y - h / 2, yLabelWidth_, h);
        p.drawText(box, Qt::AlignRight | Qt::AlignVCenter, yLabels_[k]);
    }
    for (int k = 0; timeAxisLabels_ && k <= window_.intervals && k < xLabels_.size(); ++k) {
        const double x = a.left() + a.width() * k / window_.intervals;
        p.drawLine(QPointF(x, a.bottom()), QPointF(x, a.bottom() + st::kTickLength));
        const QRectF box(x - 50, a.bottom() + st::kTickLength, 100, h);
        p.drawText(box, Qt::AlignHCenter | Qt::AlignTop, xLabels_[k]);
    }
    // The axis title along the plot's height, never clipped: the label with its unit, else the
    // unit alone, else nothing (a low plot row on a small screen).
    const QString unit = yUnit_.isEmpty() ? QString() : "(" + yUnit_ + ")";
    QString yTitle = yUnit_.isEmpty() ? yLabel_ : yLabel_ + " " + unit;
    if (fm.horizontalAdvance(yTitle) > a.height()) yTitle = unit;
    if (fm.horizontalAdvance(yTitle) > a.height()) yTitle.clear();
    if (!yTitle.isEmpty()) {
        p.save();
        p.translate(outer_.left() + st::kPadding, a.center().y());
        p.rotate(-90.0);
        p.drawText(QRectF(-a.height() / 2, 0, a.height(), h), Qt::AlignCenter, yTitle);
        p.restore();
    }
    if (!hasData_) {
        p.setPen(st::mutedText());
        p.drawText(a, Qt::AlignCenter, tr("No data"));
    }
}

// Draws columns [from, to) of every curve; `commit`: into the data layer (counted there).
void PlotCanvas::drawSeries(QPainter& p, std::size_t from, std::size_t to, bool commit) {
    p.save();
    p.setClipRect(plotArea_.adjusted(0.5, 0.5, -0.5, -0.5), Qt::IntersectClip);
    // Heights are kept to the device's resolution (a pixel on screen, a quarter of 1/96 inch
    // on paper): a column then needs two or three points, not four, and a flat one a single.
    const double quantum = scale_ == 1.0 ? 1.0 : 0.25;
    for (Series& s : series_) {
        points_.clear();  // keeps its capacity
        const auto columns = static_cast<double>(s.columns.size());
        const double dx = plotArea_.width() / columns;
        for (std::size_t c = from; c < std::min(to, s.columns.size()); ++c) {
            const ColumnStats& col = s.columns[c];
            if (col.empty()) continue;
            const double x = plotArea_.left() + (static_cast<double>(c) + 0.5) * dx;
            for (const double v : {col.first, col.min, col.max, col.last}) {
                addPoint(x, std::round(yToPixel(v) / quantum) * quantum);
            }
        }
        const int n = static_cast<int>(points_.size());
        if (commit) {
            s.committedPoints += n;
        } else {
            s.drawn = s.committedPoints + n;
        }
        p.setPen(s.pen);
        if (n == 1) {
            p.drawPoint(points_.front());
        } else if (n > 1) {
            p.drawPolyline(points_.data(), n);
        }
    }
    p.restore();
}

// Appends (x, y) to the polyline, leaving out what draws nothing new: a repeated point, and
// a point on a vertical run between its neighbours (first, min, max, last of one column).
void PlotCanvas::addPoint(double x, double y) {
    const std::size_t n = points_.size();
    if (n > 0 && points_[n - 1].x() == x && points_[n - 1].y() == y) return;
    if (n > 1 && points_[n - 1].x() == x && points_[n - 2].x() == x) {
        const double before = points_[n - 2].y();
        const double last = points_[n - 1].y();
        if ((last - before) * (y - last) >= 0.0) {  // the run goes on the same way
            points_[n - 1].setY(y);
            return;
        }
    }
    points_.emplace_back(x, y);
}

void PlotCanvas::drawMarkers(QPainter& p) const {
    if (!hasData_) return;
    p.setFont(labelFont_);
    const QFontMetricsF fm(labelFont_);
    for (const Marker& m : markers_) {
        if (!yRange_.contains(m.value)) continue;
        const double y = yToPixel(m.value);
        p.setPen(QPen(st::marker(), 1.0, Qt::DashLine));
        p.drawLine(QPointF(plotArea_.left(), y), QPointF(plotArea_.right(), y));
        const bool above = y - fm.height() - 2 > plotArea_.top();
        const QRectF box(plotArea_.left(), above ? y - fm.height() - 1 : y + 1,
                         plotArea_.width() - st::kPadding, fm.height());
        p.setPen(st::marker());
        p.drawText(box, Qt::AlignRight | Qt::AlignVCenter, m.label);
    }
}

void PlotCanvas::drawHeader(QPainter& p) const {
    const QFontMetricsF titleFm(titleFont_);
    const QFontMetricsF labelFm(labelFont_);
    p.setPen(st::text());
    p.setFont(titleFont_);
    p.drawText(QRectF(header_.left(), header_.top(), header_.width(), titleFm.height()),
               Qt::AlignLeft | Qt::AlignVCenter, title_);

    p.setFont(labelFont_);
    const double h = labelFm.height();
    for (const Series& s : series_) {
        QPen swatch = s.pen;
        swatch.setWidthF(2.0);  // the swatch is read at a glance: thicker than the curve
        p.setPen(swatch);
        const double mid = s.legendAt.y() + h / 2;
        p.drawLine(QPointF(s.legendAt.x(), mid), QPointF(s.legendAt.x() + st::kLegendSwatch, mid));
        p.setPen(st::text());
        p.drawText(QRectF(s.legendAt.x() + st::kLegendSwatch + st::kPadding, s.legendAt.y(),
                          s.nameWidth + 1, h),
                   Qt::AlignLeft | Qt::AlignVCenter, s.name);
    }
}

double PlotCanvas::legendEntryWidth(const Series& s) {
    return st::kLegendSwatch + st::kPadding + s.nameWidth + 2 * st::kPadding;
}

}  // namespace exo::ui
