// PlotWidget: canvases in a grid, repainted on demand, with what each series drew.
#include <QImage>
#include <QPainter>
#include <QTest>
#include <cmath>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/plot_widget.h"

namespace exo::ui::test {

class WidgetTest : public QObject {
    Q_OBJECT

  private slots:
    void theCurvesHoldPointsAfterAPaint() {
        SeriesData desired;
        SeriesData measured;
        SeriesData error;
        PlotWidget widget;
        widget.setObjectName(QStringLiteral("sessionPlots"));
        widget.setAccessibleName(QStringLiteral("Live plots"));
        widget.setGridColumns(2);
        PlotCanvas& angle = widget.addCanvas();
        angle.addSeries(QStringLiteral("desired"), desired, {.dashed = true});
        angle.addSeries(QStringLiteral("measured"), measured);
        widget.addCanvas().addSeries(QStringLiteral("error"), error);
        widget.resize(900, 300);
        QCOMPARE(widget.objectName(), QStringLiteral("sessionPlots"));
        QCOMPARE(widget.accessibleName(), QStringLiteral("Live plots"));
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, widget.canvas(2));

        widget.grab();
        QCOMPARE(widget.lastDrawnPointCount(0, 0), 0);  // axes only so far

        for (int frame = 0; frame < 30; ++frame) {  // 1 s of 33 ms batches at 1 kHz
            for (int k = 0; k < 33; ++k) {
                const double t = (frame * 33 + k) * 0.001;
                desired.append(t, std::sin(t));
                measured.append(t, std::sin(t) - 0.01);
                error.append(t, 0.01);
            }
        }
        widget.grab();
        for (int series = 0; series < 2; ++series) {
            QVERIFY(widget.lastDrawnPointCount(0, series) > 10);
        }
        QVERIFY(widget.lastDrawnPointCount(1, 0) > 10);
        QCOMPARE(widget.lastDrawnPointCount(5, 0), 0);
    }

    void theWholeSessionSwitchesEveryLiveCanvas() {
        SeriesData s;
        for (int i = 0; i < 30000; ++i) s.append(i * 0.001, 1.0);
        PlotWidget widget;
        widget.addCanvas().addSeries(QStringLiteral("a"), s);
        PlotCanvas& preview = widget.addCanvas();
        preview.setFixedTimeRange(0.0, 5.0);
        widget.setWholeSession(true);
        QCOMPARE(widget.canvas(0).timeMode(), TimeMode::WholeSession);
        QCOMPARE(widget.canvas(1).timeMode(), TimeMode::Fixed);  // a preview stays as it is
        widget.resize(400, 400);
        widget.grab();
        QCOMPARE(widget.canvas(0).lastTimeWindow().t0, 0.0);
        QVERIFY(widget.canvas(0).lastTimeWindow().t1 >= 30.0);
        widget.setWholeSession(false);
        widget.grab();
        QCOMPARE(widget.canvas(0).lastTimeWindow().t1 - widget.canvas(0).lastTimeWindow().t0, 10.0);
    }
};

int runWidgetTests(int argc, char** argv) {
    WidgetTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_widget.moc"
