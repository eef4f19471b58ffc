// The static layer's cache (PlotCanvas::setLayerCache): a cached frame is the same picture as
// one drawn whole; the layer is drawn again only when what it shows changes; a PDF is drawn
// whole, as vectors.
#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QTest>
#include <cmath>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/plot_canvas.h"

namespace exo::ui::test {

namespace {
void setUp(PlotCanvas& canvas, const SeriesData& data, bool cache) {
    canvas.setTitle(QStringLiteral("Shoulder angle"));
    canvas.setYAxis(QStringLiteral("angle"), QStringLiteral("°"), 0);
    canvas.setYRangeAuto(5.0);
    canvas.addSeries(QStringLiteral("measured"), data);
    canvas.addMarker(QStringLiteral("limit"), 20.0);
    canvas.setLayerCache(cache);
}

QImage paintInto(PlotCanvas& canvas, QSize size = QSize(600, 300)) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::magenta);
    QPainter p(&image);
    canvas.paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
    return image;
}

// Appends `seconds` of a 1 kHz sine after the data's last sample.
void feed(SeriesData& data, double seconds, double amplitude = 30.0) {
    const double t0 = data.empty() ? 0.0 : data.lastTime() + 0.001;
    for (int k = 0; k < static_cast<int>(seconds * 1000.0); ++k) {
        const double t = t0 + k * 0.001;
        data.append(t, amplitude * std::sin(t));
    }
}
}  // namespace

class LayerCacheTest : public QObject {
    Q_OBJECT

  private slots:
    void aCachedFrameIsTheSamePictureAsOneDrawnWhole() {
        SeriesData data;
        PlotCanvas cached;
        PlotCanvas whole;
        setUp(cached, data, true);
        setUp(whole, data, false);
        for (int frame = 0; frame < 40; ++frame) {  // 4 s: the time window steps, labels change
            feed(data, 0.1);
            const QImage a = paintInto(cached);
            const QImage b = paintInto(whole);
            QVERIFY2(a == b, qPrintable(QString("frame %1 differs").arg(frame)));
        }
        QVERIFY(cached.layerDraws() >= 1);
        QVERIFY(cached.layerDraws() < 40);  // not every frame
        QCOMPARE(whole.layerDraws(), 0);
    }

    void theLayerIsDrawnAgainOnlyWhenWhatItShowsChanges() {
        SeriesData data;
        PlotCanvas canvas;
        setUp(canvas, data, true);
        feed(data, 2.5);
        paintInto(canvas);
        const int first = canvas.layerDraws();
        QCOMPARE(first, 1);
        feed(data, 0.02);  // new samples in the same window and range: only the data is drawn
        paintInto(canvas);
        QCOMPARE(canvas.layerDraws(), first);
        paintInto(canvas, QSize(640, 300));  // a resize
        QCOMPARE(canvas.layerDraws(), first + 1);
        canvas.setMarkerValue(0, 25.0);  // a marker moves
        paintInto(canvas, QSize(640, 300));
        QCOMPARE(canvas.layerDraws(), first + 2);
        feed(data, 0.01, 300.0);  // the data leaves the y range: new tick labels
        paintInto(canvas, QSize(640, 300));
        QCOMPARE(canvas.layerDraws(), first + 3);
        canvas.setTitle(QStringLiteral("Elbow angle"));
        paintInto(canvas, QSize(640, 300));
        QCOMPARE(canvas.layerDraws(), first + 4);
    }

    void aPdfIsDrawnWholeAsVectors() {
        SeriesData data;
        feed(data, 3.0);
        PlotCanvas canvas;
        setUp(canvas, data, true);
        QBuffer pdf;
        pdf.open(QIODevice::WriteOnly);
        {
            QPdfWriter writer(&pdf);
            QPainter p(&writer);
            canvas.paint(p, QRectF(0, 0, writer.width(), writer.height() / 3.0));
        }
        QCOMPARE(canvas.layerDraws(), 0);
        QVERIFY(pdf.size() > 1000);
    }
};

int runLayerCacheTests(int argc, char** argv) {
    LayerCacheTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_layer_cache.moc"
