// The Subjects page's joint impedance (issue 21): the trend of each figure with its
// intervals, and the minimal detectable change drawn as a band of the computed width.
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include <cmath>

#include "impedance_history.h"
#include "ui/app/impedance_trend_panel.h"
#include "ui/app/subjects_page.h"
#include "ui/app/translation.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

class ImpedanceTrendTests : public QObject {
    Q_OBJECT
  private slots:
    void init() { fixture_.setUp(); }
    void cleanup() { fixture_.tearDown(); }
    void theBandIsTheSameDaysMdcWide();
    void aSubjectWithoutAssessmentsIsToldSo();

  private:
    ImpedanceTrendPanel* showSubject(const QString& code);
    UiAppFixture fixture_;
};

ImpedanceTrendPanel* ImpedanceTrendTests::showSubject(const QString& code) {
    SubjectsPage* page = fixture_.window().subjectsPage();
    ImpedanceTrendPanel* panel = page->impedanceTrend();
    QSignalSpy shown(panel, &ImpedanceTrendPanel::trendShown);
    page->refresh();
    fixture_.settle();
    page->selectSubject(code);
    fixture_.find<QTabWidget>(QStringLiteral("subjectHistoryTabs"))->setCurrentWidget(panel);
    [&] { QTRY_VERIFY(!shown.isEmpty()); }();
    return panel;
}

// The same-day SD by hand: the test does not call the code under test for its expectation.
double sampleSd(const std::vector<double>& v) {
    double mean = 0.0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    double s = 0.0;
    for (double x : v) s += (x - mean) * (x - mean);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

void ImpedanceTrendTests::theBandIsTheSameDaysMdcWide() {
    addSubjectWithElbowRange(fixture_.database(), "P-0007");
    seedImpedanceHistory(fixture_.database(), "P-0007");
    ImpedanceTrendPanel* panel = showSubject(QStringLiteral("P-0007"));
    const QString summary =
        panel->findChild<QLabel*>(QStringLiteral("impedanceTrendSummary"))->text();
    QVERIFY2(summary.contains(QStringLiteral("Assessments: 4 ")), qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("Ordinary sessions: 1 ")), qPrintable(summary));

    ImpedanceTrendView* view = panel->view();
    QVERIFY(view->isVisible());
    const QImage image = view->grab().toImage();  // paints it
    const auto& geometry = view->lastGeometry();
    // Shoulder stiffness: 3.0, 3.2, 3.4 on the first day (SD 0.2), the ordinary session and
    // the later assessment left out.
    std::vector<double> first_day;
    for (const SeededFit& f : seededFits())
        if (f.assessment && std::string(f.started_at).starts_with("2026-12-01"))
            first_day.push_back(f.shoulder_k);
    QCOMPARE(first_day.size(), std::size_t{3});
    const double mdc = 1.96 * std::sqrt(2.0) * sampleSd(first_day);
    QVERIFY(std::abs(mdc - 0.5543717) < 1e-6);
    const auto& k = geometry[0][0];
    QVERIFY(k.band.has_value());
    const double per_unit = k.plotArea.height() / k.y.span();
    QVERIFY2(std::abs(k.band->height() - 2.0 * mdc * per_unit) < 1e-6,
             qPrintable(QStringLiteral("band %1 px, expected %2 px")
                            .arg(k.band->height())
                            .arg(2.0 * mdc * per_unit)));
    // Centred on the first day's mean (3.2).
    const double centre = k.plotArea.bottom() - (3.2 - k.y.lo) * per_unit;
    QVERIFY(std::abs(k.band->center().y() - centre) < 1e-6);
    // It is drawn: tinted inside, white outside (left of the first point, away from the line).
    const QPoint inside(static_cast<int>(k.band->left() + 3), static_cast<int>(centre + 2));
    const QPoint outside(
        static_cast<int>(k.band->left() + 3),
        static_cast<int>(k.band->top() - 0.25 * (k.band->top() - k.plotArea.top())));
    const qreal dpr = image.devicePixelRatio();
    QVERIFY(image.pixelColor(inside * dpr) != QColor(Qt::white));
    QCOMPARE(image.pixelColor(outside * dpr), QColor(Qt::white));
    // Each of the six plots has its band (every figure has a same-day spread here).
    for (const auto& row : geometry)
        for (const auto& plot : row) QVERIFY(plot.band.has_value());
}

void ImpedanceTrendTests::aSubjectWithoutAssessmentsIsToldSo() {
    addSubjectWithElbowRange(fixture_.database(), "P-0008");
    ImpedanceTrendPanel* panel = showSubject(QStringLiteral("P-0008"));
    const QString summary =
        panel->findChild<QLabel*>(QStringLiteral("impedanceTrendSummary"))->text();
    QVERIFY2(summary.contains(QStringLiteral("No joint impedance measured yet")),
             qPrintable(summary));
    QVERIFY(summary.contains(QStringLiteral("passive stretch assessment")));
    QVERIFY(!panel->view()->isVisible());
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::ImpedanceTrendTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_impedance_trend.moc"
