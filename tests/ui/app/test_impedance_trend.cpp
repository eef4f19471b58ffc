// The joint impedance in the GUI (issue 21): the Subjects page's trend of each figure with its
// intervals and the minimal detectable change drawn as a band of the computed width; the
// Session page's "Passive stretch assessment" and its result card.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include <cmath>

#include "db/impedance_repository.h"
#include "impedance_history.h"
#include "ui/app/impedance/impedance_result_card.h"
#include "ui/app/impedance/impedance_trend_panel.h"
#include "ui/app/session/session_page.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/translation.h"
#include "ui/report/impedance_text.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

class ImpedanceTrendTests : public QObject {
    Q_OBJECT
  private slots:
    void init() { fixture_.setUp(); }
    void cleanup() { fixture_.tearDown(); }
    void theBandIsTheSameDaysMdcWide();
    void aSubjectWithoutAssessmentsIsToldSo();
    void theResultCardGivesEachFigureInBothUnits();
    void anAssessmentTooShortToFitSaysSoOnTheCard();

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
    QVERIFY2(summary.contains(QStringLiteral("Ordinary sessions: 2 ")), qPrintable(summary));
    // The last ordinary session's elbow was not fitted: counted, with its reason, not drawn.
    QVERIFY2(summary.contains(QStringLiteral(
                 "Elbow: sessions not fitted: 1 of 6, not drawn; the latest: too short: the "
                 "elbow moved for 4.2 s (a fit needs at least 10 s of motion).")),
             qPrintable(summary));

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
    // Each of the eight plots has its band (every figure has a same-day spread here).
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

void ImpedanceTrendTests::theResultCardGivesEachFigureInBothUnits() {
    ImpedanceResultCard* card = fixture_.window().sessionPage()->impedanceCard();
    QVERIFY(!card->isVisible());  // until an assessment has ended
    db::StoredImpedance fit;
    fit.session_id = 5;
    fit.from_assessment = true;
    fit.joints[0] = seededJoint(3.2, true);
    fit.joints[1].reason = {db::NotFittedCode::TooSlow, 1, 0.031, 0.05};
    fit.joints[1].why_not = "the estimator's English words";
    fixture_.window().pages()->setCurrentWidget(fixture_.window().sessionPage());
    card->showResult(5, fit);
    QVERIFY(card->isVisible());
    const QString shoulder = card->jointText(0);
    // 3.2 N·m/rad is 0.0559 N·m/°; the interval [3.05, 3.35] N·m/rad.
    QVERIFY2(shoulder.contains(QStringLiteral("3.20 [3.05, 3.35] N·m/rad")), qPrintable(shoulder));
    QVERIFY2(shoulder.contains(QStringLiteral("0.056 [0.053, 0.058] N·m/°")), qPrintable(shoulder));
    QVERIFY(shoulder.contains(QStringLiteral("R² 0.960")));
    QVERIFY(shoulder.contains(QStringLiteral("catch angle 60.2°")));
    const QString elbow = card->jointText(1);
    QVERIFY2(elbow.contains(QStringLiteral("Could not be fitted: too slow: the elbow never moved "
                                           "faster than 0.031 rad/s (a fit needs more than "
                                           "0.05 rad/s)")),
             qPrintable(elbow));
    QVERIFY(!elbow.contains(QStringLiteral("N·m/rad")));  // no number for a joint not fitted
}

// The whole path: the exercise list's assessment, a paced session e-stopped after 2 s, its
// fit stored as not fitted, the card saying why instead of a number.
// verifies: RC-42
void ImpedanceTrendTests::anAssessmentTooShortToFitSaysSoOnTheCard() {
    addSubjectWithElbowRange(fixture_.database(), "P-0009");
    SessionPage* page = fixture_.window().sessionPage();
    page->setConfigPath(tolerantTimingConfig(fixture_.dir()));
    page->setInjections({"estop@2"});
    fixture_.window().pages()->setCurrentWidget(page);
    page->refresh();
    auto* subject = fixture_.find<QComboBox>(QStringLiteral("sessionSubjectPicker"));
    subject->setCurrentIndex(subject->findText(QStringLiteral("P-0009")));
    auto* exercise = fixture_.find<QComboBox>(QStringLiteral("sessionExercisePicker"));
    const int item = exercise->findText(QStringLiteral("Passive stretch assessment"));
    QVERIFY(item >= 0);
    exercise->setCurrentIndex(item);
    auto* start = fixture_.find<QPushButton>(QStringLiteral("sessionStartButton"));
    QVERIFY(start->isEnabled());
    QTest::mouseClick(start, Qt::LeftButton);
    QVERIFY(page->sessionRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!page->sessionRunning(), 60000);
    ImpedanceResultCard* card = page->impedanceCard();
    QVERIFY(card->isVisible());
    const auto sessions = db::SessionRepository(fixture_.database().connection()).list();
    QCOMPARE(sessions.size(), std::size_t{1});
    QCOMPARE(sessions[0].kind, db::SessionKind::Assessment);
    const auto fit = db::ImpedanceRepository(fixture_.database().connection()).find(sessions[0].id);
    QVERIFY(fit.has_value());
    for (int j = 0; j < kJoints; ++j) {
        const auto& joint = fit->joints[static_cast<std::size_t>(j)];
        QVERIFY(!joint.fitted);
        const QString text = card->jointText(j);
        // Worded from the stored code (an e-stop after 2 s leaves a joint no or too little
        // motion), naming the joint; not the estimator's English text.
        QVERIFY(joint.reason.code == db::NotFittedCode::NoSamples ||
                joint.reason.code == db::NotFittedCode::TooShort);
        QVERIFY2(
            text.contains(QStringLiteral("Could not be fitted: ") + ImpedanceText::reason(joint)),
            qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("the ") + QString::fromLatin1(kJointNames[j])),
                 qPrintable(text));
    }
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
