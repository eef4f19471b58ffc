// The reports' joint impedance pages (issue 21): the progress report's trend page with its
// MDC, and the session report's page of an assessment (fitted against measured torque, the
// figures), or the plain reason when a session was too short to fit. Read back with pdftotext.
#include <QGuiApplication>
#include <QTest>

#include <cmath>

#include "db/impedance_repository.h"
#include "db/subject_repository.h"
#include "impedance_history.h"
#include "report_fixture.h"
#include "services/impedance/session_impedance.h"
#include "ui/report/impedance_text.h"
#include "ui/report/progress_report.h"
#include "ui/report/report_document.h"
#include "ui/report/session_report.h"

namespace exo::ui::test {
namespace {

// pdftotext keeps the fonts' ligatures (the "ff" of stiffness, the "fi" of fitted).
QString plainText(const QString& pdf) {
    return pdfText(pdf)
        .replace(QChar(0xFB00), QStringLiteral("ff"))
        .replace(QChar(0xFB01), QStringLiteral("fi"))
        .replace(QChar(0xFB02), QStringLiteral("fl"))
        .simplified();
}

}  // namespace

class ImpedanceReportTests : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        if (!havePoppler()) QSKIP("poppler-utils (pdftotext, pdftoppm) are not installed");
    }

    void progressReportHasTheTrendPageWithItsMdc() {
        ReportFixture f;
        f.addSubject("P-0300");
        seedImpedanceHistory(f.database(), "P-0300");
        const auto data = report::loadProgressReportData(f.database(), "P-0300");
        QCOMPARE(data.impedance.sessions.size(), seededFits().size());
        const QString pdf = f.path(QStringLiteral("progress.pdf"));
        const ProgressReportLayout layout = writeProgressReport(data, pdf);
        QVERIFY(layout.impedance_page > 0);
        const QString text = plainText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Joint impedance over the sessions")),
                 qPrintable(text.left(400)));
        QVERIFY2(text.contains(QStringLiteral("Shoulder stiffness K")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("Elbow reflex gain R")));
        QVERIFY(text.contains(QStringLiteral("Minimal detectable change")));
        // The shoulder's stiffness: 3.0, 3.2, 3.4 on one day: SD 0.2, MDC95 0.554 N·m/rad.
        QVERIFY2(text.contains(QStringLiteral("0.554 N·m/rad")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("0.200 N·m/rad")));
        QVERIFY(text.contains(QStringLiteral("3.200 N·m/rad")));  // the baseline
        // The six plots are drawn, each with its band.
        constexpr int kDpi = 100;
        const QImage page = pdfPage(pdf, layout.impedance_page, kDpi);
        const double k = kDpi / static_cast<double>(ReportDocument::kResolution);
        for (const auto& row : layout.impedance) {
            for (const auto& plot : row) {
                QVERIFY(plot.band.has_value());
                const QRectF r(plot.plotArea.topLeft() * k, plot.plotArea.size() * k);
                QVERIFY(colouredPixels(page, r.toAlignedRect().adjusted(2, 2, -2, -2)) > 20);
            }
        }
    }

    void aSubjectWithoutAssessmentIsToldSoInTheProgressReport() {
        ReportFixture f;
        f.addSubject("P-0301");
        const auto data = report::loadProgressReportData(f.database(), "P-0301");
        const QString pdf = f.path(QStringLiteral("progress.pdf"));
        const ProgressReportLayout layout = writeProgressReport(data, pdf);
        QCOMPARE(layout.impedance_page, 0);
        QVERIFY(plainText(pdf).contains(QStringLiteral("No joint impedance measured yet")));
    }

    void anAssessmentsReportHasItsFittedTorquePage() {
        ReportFixture f;
        f.addSubject("P-0400");
        const auto id = f.recordAssessment("P-0400");
        const auto stored = db::ImpedanceRepository(f.database().connection()).find(id);
        QVERIFY(stored.has_value());
        QVERIFY(stored->from_assessment);
        QVERIFY(stored->joints[0].fitted);
        auto data = report::loadSessionReportData(f.database(), id);
        QVERIFY(data.impedance.has_value());
        QVERIFY(data.impedance->fit.has_value());
        const QString pdf = f.path(QStringLiteral("assessment.pdf"));
        const SessionReportLayout layout = writeSessionReport(data, pdf);
        QVERIFY(layout.assessment_page > 0);
        const QString text = plainText(pdf);
        QVERIFY(
            text.contains(QStringLiteral("Passive stretch assessment: the arm's joint impedance")));
        QVERIFY(text.contains(QStringLiteral("Shoulder: the arm's torque, measured and fitted")));
        QVERIFY(text.contains(QStringLiteral("fitted model")));
        // The figures as stored, in both units.
        const db::StoredJointImpedance& s = stored->joints[0];
        const QString k = QLocale().toString(s.stiffness.value, 'f', 2);
        QVERIFY2(text.contains(k + QStringLiteral(" [")), qPrintable(k));
        QVERIFY(text.contains(QStringLiteral("N·m/°")));
        QVERIFY(text.contains(QStringLiteral("R² ")));
        // Both torque plots are drawn.
        constexpr int kDpi = 100;
        const QImage page = pdfPage(pdf, layout.assessment_page, kDpi);
        const double sc = kDpi / static_cast<double>(ReportDocument::kResolution);
        for (const QRectF& frame : layout.torque_frames) {
            QVERIFY(!frame.isEmpty());
            const QRectF r(frame.topLeft() * sc, frame.size() * sc);
            QVERIFY(colouredPixels(page, r.toAlignedRect().adjusted(2, 2, -2, -2)) > 30);
        }
    }

    void anAssessmentTooShortToFitSaysSo() {
        ReportFixture f;
        f.addSubject("P-0401");
        const auto id = f.recordAssessment("P-0401", {"estop@3"});
        const auto stored = db::ImpedanceRepository(f.database().connection()).find(id);
        QVERIFY(stored.has_value());
        for (const auto& j : stored->joints) {
            QVERIFY(!j.fitted);
            QVERIFY(!j.why_not.empty());
            QVERIFY(j.reason.code != db::NotFittedCode::None);
        }
        const auto data = report::loadSessionReportData(f.database(), id);
        QVERIFY(data.impedance.has_value());
        const QString pdf = f.path(QStringLiteral("short.pdf"));
        writeSessionReport(data, pdf);
        const QString text = plainText(pdf);
        QVERIFY(text.contains(QStringLiteral("Could not be fitted: ") +
                              ImpedanceText::reason(stored->joints[0]).simplified()));
        QVERIFY(text.contains(QStringLiteral("Shoulder: no fitted torque to plot.")));
    }
};

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    exo::ui::test::ImpedanceReportTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_impedance_reports.moc"
