// PlotCanvas painting into a QImage: curves, markers, the empty plot.
#include <QImage>
#include <QPainter>
#include <QTest>
#include <cmath>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/plot_canvas.h"
#include "ui/plot/plot_style.h"

namespace exo::ui::test {

namespace {
int countColor(const QImage& image, const QRect& area, QRgb color) {
    int n = 0;
    for (int y = std::max(0, area.top()); y <= std::min(image.height() - 1, area.bottom()); ++y) {
        for (int x = std::max(0, area.left()); x <= std::min(image.width() - 1, area.right());
             ++x) {
            if ((image.pixel(x, y) & 0xFFFFFF) == (color & 0xFFFFFF)) ++n;
        }
    }
    return n;
}

int countNotBackground(const QImage& image, const QRect& area) {
    return area.width() * area.height() - countColor(image, area, plot_style::background().rgb());
}

QImage paintInto(PlotCanvas& canvas, QSize size = QSize(600, 300)) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::magenta);  // anything the canvas leaves unpainted shows
    QPainter p(&image);
    canvas.paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
    p.end();
    return image;
}
}  // namespace

class CanvasTest : public QObject {
    Q_OBJECT

  private slots:
    void drawsTheSeriesAndTheMarkerInsideTheFrame() {
        SeriesData s;
        for (int i = 0; i < 8000; ++i) s.append(i * 0.001, 0.2 + 0.1 * std::sin(i * 0.003));
        PlotCanvas canvas;
        canvas.setTitle(QStringLiteral("||s|| and delta"));
        canvas.setYAxis(QStringLiteral("||s||"), QStringLiteral("rad/s"), 2);
        canvas.addSeries(QStringLiteral("||s||"), s);
        canvas.addMarker(QStringLiteral("delta"), 0.05);
        const QImage image = paintInto(canvas);

        const QRect area = canvas.lastPlotArea().toRect();
        QVERIFY(area.width() > 400 && area.height() > 150);
        QCOMPARE(countColor(image, QRect(0, 0, 600, 300), qRgb(255, 0, 255)), 0);
        const int curve = countColor(image, area, plot_style::seriesColor(0).rgb());
        QVERIFY2(curve > 400, qPrintable(QString("only %1 curve pixels").arg(curve)));
        QVERIFY(canvas.lastDrawnPointCount(0) > area.width());  // every column, min and max
        QVERIFY(canvas.lastDrawnPointCount(0) <= 4 * (area.width() + 1));

        // The marker: a dashed line across the plot at its value.
        const AxisRange y = canvas.lastYRange();
        QVERIFY(y.contains(0.05));
        const QRectF a = canvas.lastPlotArea();
        const int row = static_cast<int>(a.bottom() - (0.05 - y.lo) / y.span() * a.height());
        const int dashes = countColor(image, QRect(area.left(), row - 1, area.width(), 3),
                                      plot_style::marker().rgb());
        QVERIFY2(dashes > area.width() / 4, qPrintable(QString("%1 marker pixels").arg(dashes)));
    }

    void aOneSampleSpikeReachesTheScreen() {
        SeriesData s;
        for (int i = 0; i < 10000; ++i) s.append(i * 0.001, i == 4321 ? 10.0 : 0.0);
        PlotCanvas canvas;
        canvas.setYRangeFixed(-1.0, 11.0);
        canvas.addSeries(QStringLiteral("u"), s);
        const QImage image = paintInto(canvas);
        const QRectF a = canvas.lastPlotArea();
        // Rows above value 5 hold the curve only where the spike is.
        const int topRows = static_cast<int>(a.bottom() - (5.0 + 1.0) / 12.0 * a.height());
        const QRect upper(a.toRect().left() + 1, a.toRect().top() + 1, a.toRect().width() - 2,
                          topRows - a.toRect().top());
        QVERIFY(countColor(image, upper, plot_style::seriesColor(0).rgb()) > 5);
    }

    void anEmptyPlotShowsAxesAndSaysNoData() {
        SeriesData empty;
        PlotCanvas canvas;
        canvas.setTitle(QStringLiteral("Tracking error"));
        canvas.setYAxis(QStringLiteral("error"), QStringLiteral("°"), 1);
        canvas.addSeries(QStringLiteral("shoulder"), empty);
        canvas.addMarker(QStringLiteral("delta"), 0.05);
        const QImage image = paintInto(canvas);
        QCOMPARE(canvas.lastDrawnPointCount(0), 0);
        const QRect area = canvas.lastPlotArea().toRect();
        QCOMPARE(countColor(image, area, plot_style::seriesColor(0).rgb()), 0);
        QCOMPARE(countColor(image, area, plot_style::marker().rgb()), 0);
        // The frame is drawn, and the words stand in the middle of it.
        QVERIFY(countColor(image, QRect(area.left(), area.top(), 1, area.height()),
                           plot_style::frame().rgb()) > area.height() / 2);
        const QRect middle(area.center().x() - 60, area.center().y() - 12, 120, 24);
        QVERIFY(countNotBackground(image, middle) > 20);
        // The axes are labelled: pixels left of and under the frame.
        QVERIFY(countNotBackground(image, QRect(0, area.top(), area.left() - 6, area.height())) >
                50);
        QVERIFY(countNotBackground(image, QRect(area.left(), area.bottom() + 6, area.width(),
                                                image.height() - area.bottom() - 6)) > 50);
    }

    void theAutoRangeFollowsTheDataAndKeepsTheMarker() {
        SeriesData s;
        for (int i = 0; i < 1000; ++i) s.append(i * 0.001, 30.0 + i * 0.01);
        PlotCanvas canvas;
        canvas.addSeries(QStringLiteral("q"), s);
        canvas.addMarker(QStringLiteral("zero"), 0.0);
        paintInto(canvas);
        QVERIFY(canvas.lastYRange().contains(0.0));
        QVERIFY(canvas.lastYRange().contains(39.99));
        QCOMPARE(canvas.lastTimeWindow().t0, 0.0);
        QCOMPARE(canvas.lastTimeWindow().t1, 10.0);
    }

    void aStaticSeriesSpansItsFixedRange() {
        std::vector<report::Sample> points;
        for (int i = 0; i <= 3000; ++i) points.push_back({i * 0.01, 40.0 * std::sin(i * 0.01)});
        const SeriesData preview = SeriesData::fromPoints(points);
        PlotCanvas canvas;
        canvas.setFixedTimeRange(0.0, 30.0);
        canvas.addSeries(QStringLiteral("shoulder"), preview, {.dashed = true});
        const QImage image = paintInto(canvas);
        QCOMPARE(canvas.lastTimeWindow().t1, 30.0);
        QVERIFY(canvas.lastDrawnPointCount(0) >= canvas.lastPlotArea().width() - 2);
        QVERIFY(countColor(image, canvas.lastPlotArea().toRect(),
                           plot_style::seriesColor(0).rgb()) > 100);
    }

    void badSettingsAreRefusedWithAReason() {
        PlotCanvas canvas;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, canvas.setYRangeFixed(1.0, 1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, canvas.setYRangeAuto(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, canvas.setScrollingWindow(10.0, 20.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, canvas.setFixedTimeRange(5.0, 5.0));
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, canvas.setMarkerValue(0, 1.0));
    }
};

int runCanvasTests(int argc, char** argv) {
    CanvasTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_canvas.moc"
