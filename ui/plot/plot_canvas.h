#pragma once
// ExoRehab's plot component (ui/plot), on QPainter: no Qt Charts, no OpenGL.
//
//   SeriesData   one channel's samples: a fixed full-rate ring (60 s at 1 kHz by default)
//                and a decimated whole-session history (min/max per 100 ms, 2 h). Feed it
//                from the GUI thread: data.append(t, v) or data.append(span<const report::Sample>).
//                SeriesData::fromPoints(points) makes a static series (exercise preview).
//   PlotCanvas   one plot: title, y axis (label, unit, decimals; auto range with
//                hysteresis or fixed), time axis (scrolling window, whole session or a fixed
//                span), series (non-owning: each SeriesData must outlive the canvas),
//                dashed horizontal markers with a label (e.g. delta), legend.
//                paint(painter, rect) draws it into ANY QPainter: a widget, a QImage,
//                a QPdfWriter (vectors; sizes are in 1/96 inch and scale with the device).
//   PlotWidget   a QWidget showing canvases in a grid; call update() from a ~30 Hz timer.
//
// Each series is reduced to first/min/max/last per pixel column of the visible window
// and drawn as one polyline from a reused buffer: no allocation per frame once warmed.
// On a raster device (a widget, an image) the static layer (background, grid, frame, tick
// labels, axis title, markers, title and legend) is drawn once into an image, and the curves'
// settled columns (those no new sample can reach) are added to a copy of it in batches; a
// frame blits that copy and draws only the newest columns. Both are drawn again when the
// size, a range, the window or a setting changes: once a time step on a scrolling plot.
// A PDF gets everything as vectors.
// While the window stays put (between its 1 s steps) only the new samples are merged.
// The whole-session view reduces the 100 ms history afresh each paint (about 10 ms CPU
// for 24 series after 20 min): refresh it less often than the live view if needed.
// Tick counts and label formats are fixed; the time axis moves in whole steps and the
// y range changes rarely, so the labels stay still while the curves scroll.
// Antialiasing is off by default (it is what costs on live plots); turn it on for PDF.
//
//   exo::ui::SeriesData q1, q1des;
//   exo::ui::PlotCanvas plot;
//   plot.setTitle(tr("Shoulder angle"));
//   plot.setYAxis(tr("angle"), tr("°"), 0);
//   plot.addSeries(tr("desired"), q1des, {.dashed = true});
//   plot.addSeries(tr("measured"), q1);
//   plot.paint(painter, rect);  plot.lastDrawnPointCount(1);
#include <QCoreApplication>
#include <QFont>
#include <QImage>
#include <QPen>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <utility>
#include <vector>

#include "ui/plot/axis_range.h"
#include "ui/plot/column_stats.h"
#include "ui/plot/series_data.h"
#include "ui/plot/time_window.h"

class QPainter;

namespace exo::ui {

struct SeriesStyle {
    int colorIndex = -1;  // into the colour-blind-safe palette; -1: the series' index
    bool dashed = false;  // e.g. a desired trajectory next to the measured one
};

class PlotCanvas {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::PlotCanvas)

  public:
    PlotCanvas();

    void setTitle(const QString& title) {
        title_ = title;
        ++generation_;
    }
    const QString& title() const { return title_; }
    // The y axis title reads "label (unit)"; tick labels have at least `decimals` decimals
    // (more when the tick step needs them).
    void setYAxis(const QString& label, const QString& unit, int decimals);
    void setYRangeFixed(double lo, double hi);
    // Auto range (the default); minimumSpan in the data's unit (e.g. 1 degree).
    void setYRangeAuto(double minimumSpan, bool nonNegative = false);

    void setTimeMode(TimeMode mode) { time_.mode = mode; }
    TimeMode timeMode() const { return time_.mode; }
    void setScrollingWindow(double seconds, double stepSeconds);
    // Also selects TimeMode::Fixed; widened to nice ticks unless `exact`.
    void setFixedTimeRange(double t0, double t1, bool exact = false);

    // Returns the series' index. The canvas keeps a pointer: `data` must outlive it.
    int addSeries(const QString& name, const SeriesData& data, SeriesStyle style = {});
    int seriesCount() const { return static_cast<int>(series_.size()); }
    // A dashed horizontal line at `value`, labelled; it is kept inside the y range.
    int addMarker(const QString& label, double value);
    void setMarkerValue(int marker, double value);

    void setAntialiasing(bool on) {
        antialiasing_ = on;
        ++generation_;
    }
    // The static layer's image on raster devices (on by default); off, every paint draws
    // everything (the path before the cache: the frame benchmark compares both).
    void setLayerCache(bool on) { layerCache_ = on; }
    bool layerCache() const { return layerCache_; }
    // How many times the static layer was drawn into its image (a test reads it).
    int layerDraws() const { return layerDraws_; }
    // Off: no time tick labels or vertical grid lines (a plot whose x is not time, such as
    // a trend over sessions, labels its own x axis).
    void setTimeAxisLabels(bool on) {
        timeAxisLabels_ = on;
        ++generation_;
    }

    // Paints the whole plot into `rect` of `painter`; the painter's state is restored.
    void paint(QPainter& painter, const QRectF& rect);

    // What the last paint() drew: polyline points per series, the axes' ranges.
    int lastDrawnPointCount(int series) const;
    // The lowest and highest value the last paint's columns of `series` held ({inf, -inf}
    // when none): what the curve showed, not what the axis allowed.
    std::pair<double, double> lastDrawnValueSpan(int series) const;
    const AxisRange& lastYRange() const { return yRange_; }
    const TimeWindow& lastTimeWindow() const { return window_; }
    QRectF lastPlotArea() const;  // in the painter's coordinates

  private:
    struct Series {
        QString name;
        const SeriesData* data;
        QPen pen;
        std::vector<ColumnStats> columns;
        ReductionState reduction;  // lets the next frame merge only the new samples
        int drawn = 0;
        int committedPoints = 0;  // drawn into the data layer since it was last rebuilt
        double nameWidth = 0.0;   // in the legend's font
        QPointF legendAt;         // the legend entry's top left, from layout()
    };
    struct Marker {
        QString label;
        double value;
    };
    // What the static layer's image was drawn for.
    struct LayerKey {
        QRectF rect;
        QRectF plotArea;  // the y labels' width moves it
        double devicePixelRatio = 0.0;
        AxisRange y;
        TimeWindow x;
        bool hasData = false;
        int generation = -1;
        bool operator==(const LayerKey&) const = default;
    };

    void layout(const QRectF& r);
    static double legendEntryWidth(const Series& s);
    bool reduceAll(int columns, double* lo, double* hi);
    void updateYRange(bool hasData, double lo, double hi, double now);
    void refreshLabels();
    void drawStaticLayer(QPainter& p, const QRectF& r) const;
    void paintCachedLayer(QPainter& p, const QRectF& rect, const QRectF& r);
    void drawAxes(QPainter& p) const;
    void drawSeries(QPainter& p, std::size_t from, std::size_t to, bool commit);
    void paintCachedData(QPainter& p, const QRectF& r);
    void preparePainter(QPainter& p, const QRectF& r) const;
    void addPoint(double x, double y);
    void drawMarkers(QPainter& p) const;
    void drawHeader(QPainter& p) const;
    double yToPixel(double v) const;

    QString title_;
    QString yLabel_;
    QString yUnit_;
    int yDecimals_ = 1;
    bool yFixed_ = false;
    AxisRange fixedY_{};
    AutoRange autoY_{};
    TimeWindowSettings time_{};
    bool antialiasing_ = false;
    bool timeAxisLabels_ = true;
    bool layerCache_ = true;
    int generation_ = 0;  // counts the changes of what the static layer shows
    int layerDraws_ = 0;
    QImage layer_;
    LayerKey layerKey_{};
    QImage dataLayer_;  // layer_ with the columns [0, committed_) of every curve
    std::size_t committed_ = 0;
    int dataLayerOf_ = -1;  // the layerDraws_ it was copied from
    bool merged_ = false;   // this paint's reduction only merged new samples
    std::vector<Series> series_;
    std::vector<Marker> markers_;

    // Per paint, kept to avoid allocating again.
    QFont titleFont_;
    QFont labelFont_;
    std::vector<QPointF> points_;
    AxisRange yRange_{};
    TimeWindow window_{};
    double scale_ = 1.0;  // device units per 1/96 inch
    QPointF origin_;
    QRectF outer_;
    QRectF plotArea_;
    QRectF header_;
    bool hasData_ = false;
    // Tick labels, made again only when a range changes.
    QStringList yLabels_;
    QStringList xLabels_;
    AxisRange labelledY_{0.0, 0.0, 0.0};
    TimeWindow labelledX_{0.0, 0.0, 0.0, false};
    double yLabelWidth_ = 0.0;
};

}  // namespace exo::ui
