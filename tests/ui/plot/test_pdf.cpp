// The same canvases on QPdfWriter pages (the report's path): a real, non-empty PDF.
#include <QFile>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "tests/ui/plot/plot_tests.h"
#include "ui/plot/plot_canvas.h"

namespace exo::ui::test {

class PdfTest : public QObject {
    Q_OBJECT

  private slots:
    void twoPagesOfVectorPlots() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("plots.pdf"));

        SeriesData q;
        for (int i = 0; i < 10000; ++i) q.append(i * 0.001, 20.0 * std::sin(i * 0.002));
        SeriesData empty;
        PlotCanvas angles;
        angles.setTitle(QStringLiteral("Shoulder angle"));
        angles.setYAxis(QStringLiteral("angle"), QStringLiteral("deg"), 0);
        angles.addSeries(QStringLiteral("measured"), q);
        angles.setAntialiasing(true);
        PlotCanvas nothing;
        nothing.setTitle(QStringLiteral("Elbow torque"));
        nothing.addSeries(QStringLiteral("u"), empty);

        {
            QPdfWriter writer(path);
            writer.setPageSize(QPageSize(QPageSize::A4));
            writer.setResolution(300);
            QPainter p(&writer);
            const QRectF page(0, 0, writer.width(), writer.height() / 2.0);
            angles.paint(p, page);
            QVERIFY(writer.newPage());
            nothing.paint(p, page);
        }
        QVERIFY(angles.lastDrawnPointCount(0) > 500);
        // Laid out in 1/96 inch and scaled: the plot area covers most of the page's width.
        QVERIFY(angles.lastPlotArea().width() > 0.8 * 2480);

        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        QVERIFY(bytes.size() > 1000);
        QVERIFY(bytes.startsWith("%PDF-"));
        QCOMPARE(bytes.count("/Type /Page\n") + bytes.count("/Type /Page\r"), 2);

        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (pdftotext.isEmpty()) QSKIP("pdftotext is not installed: the text is not checked");
        QProcess proc;
        proc.start(pdftotext, {path, QStringLiteral("-")});
        QVERIFY(proc.waitForFinished(30000));
        const QString text = QString::fromUtf8(proc.readAllStandardOutput());
        QVERIFY2(text.contains(QStringLiteral("Shoulder angle")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("angle (deg)")));
        QVERIFY(text.contains(QStringLiteral("No data")));
        QCOMPARE(text.count(QChar('\f')), 2);  // pdftotext ends each page with a form feed
    }
};

int runPdfTests(int argc, char** argv) {
    PdfTest t;
    return QTest::qExec(&t, argc, argv);
}

}  // namespace exo::ui::test

#include "test_pdf.moc"
