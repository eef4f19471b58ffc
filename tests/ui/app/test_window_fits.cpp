// The window fits the commonest laptop screens, and the emergency stop is always on it (issue
// 30). The guard later work on the Session page keeps green: at 1366x768 and at 1280x800, in
// every state of a session (idle, running, paused, stopped with its summary) and of an
// assessment with its result card, the window's minimum size leaves room for a title bar on
// that screen, the window stays the size it was given (it never grows by itself), and the
// state bar and the EMERGENCY STOP lie inside it, unclipped. The banner over the other pages
// moves nothing. Real paced sessions: every wait is on a state, never on a duration.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include "ui/app/history/history_page.h"
#include "ui/app/impedance/impedance_result_card.h"
#include "ui/app/session/assessment_choice.h"
#include "ui/app/session/session_banner.h"
#include "ui/app/session/session_controls.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/session/session_summary_card.h"
#include "ui/app/window/translation.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

// Real time on a loaded machine: generous, never a speed assertion.
constexpr int kSessionTimeoutMs = 60'000;
constexpr int kAssessmentTimeoutMs = 300'000;
// A window manager's title bar and a panel take this much of the screen's height.
constexpr int kScreenChrome = 40;

class WindowFitsTests : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup() { fixture_.tearDown(); }
    void everyStateOfASessionFitsA1366x768And1280x800Screen();
    void anAssessmentAndItsResultCardFitA1366x768And1280x800Screen();
    void theBannerOverTheOtherPagesMovesNothing();

  private:
    template <typename T>
    T* find(const char* name) {
        T* w = fixture_.window().findChild<T*>(QString::fromLatin1(name));
        if (w == nullptr) qFatal("no widget named %s", name);
        return w;
    }
    void choose(const char* picker, const QString& text);
    // At each screen size: the window fits, keeps its size, shows the state and the stop.
    void fitsBothScreens(const char* state);
    void fits(const QSize& screen, const char* state);

    UiAppFixture fixture_;
    SessionPage* page_ = nullptr;
};

void WindowFitsTests::init() {
    fixture_.setUp();
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    page_ = fixture_.window().sessionPage();
    page_->setConfigPath(tolerantTimingConfig(fixture_.dir()));
    fixture_.window().pages()->setCurrentWidget(page_);
    page_->refresh();
    choose("sessionSubjectPicker", QStringLiteral("P-0042"));
}

void WindowFitsTests::choose(const char* picker, const QString& text) {
    auto* box = find<QComboBox>(picker);
    const int i = box->findText(text);
    QVERIFY2(i >= 0, qPrintable(QStringLiteral("%1 has no item %2").arg(picker, text)));
    box->setCurrentIndex(i);
}

void WindowFitsTests::fits(const QSize& screen, const char* state) {
    MainWindow& w = fixture_.window();
    w.resize(screen);
    QApplication::processEvents();  // the layouts settle (no timer, no wait)
    const QString where = QStringLiteral("%1 at %2x%3")
                              .arg(QLatin1String(state))
                              .arg(screen.width())
                              .arg(screen.height());
    const QSize least = w.minimumSizeHint().expandedTo(w.minimumSize());
    QVERIFY2(least.width() <= screen.width() && least.height() <= screen.height() - kScreenChrome,
             qPrintable(QStringLiteral("%1: the window needs at least %2x%3")
                            .arg(where)
                            .arg(least.width())
                            .arg(least.height())));
    QVERIFY2(w.size() == screen, qPrintable(QStringLiteral("%1: the window grew to %2x%3")
                                                .arg(where)
                                                .arg(w.width())
                                                .arg(w.height())));
    const QRect window(QPoint(0, 0), w.size());
    for (const char* name : {"sessionEmergencyStopButton", "sessionStateBar"}) {
        auto* widget = find<QWidget>(name);
        const QRect at(widget->mapTo(&w, QPoint(0, 0)), widget->size());
        QVERIFY2(widget->isVisible() && window.contains(at),
                 qPrintable(QStringLiteral("%1: %2 at %3,%4 %5x%6 is not inside the window")
                                .arg(where, QLatin1String(name))
                                .arg(at.x())
                                .arg(at.y())
                                .arg(at.width())
                                .arg(at.height())));
        // Whole: nothing (a scroll area, a neighbour) clips it.
        QVERIFY2(widget->visibleRegion().boundingRect().size() == widget->size(),
                 qPrintable(QStringLiteral("%1: %2 is clipped").arg(where, QLatin1String(name))));
    }
}

void WindowFitsTests::fitsBothScreens(const char* state) {
    for (const QSize screen : {QSize(1366, 768), QSize(1280, 800)}) {
        fits(screen, state);
        if (QTest::currentTestFailed()) return;
    }
}

void WindowFitsTests::everyStateOfASessionFitsA1366x768And1280x800Screen() {
    choose("sessionExercisePicker", QStringLiteral("paper"));  // 40 s: stopped before its end
    fitsBothScreens("idle");
    if (QTest::currentTestFailed()) return;
    QTest::mouseClick(find<QPushButton>("sessionStartButton"), Qt::LeftButton);
    QVERIFY(page_->sessionRunning());
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    fitsBothScreens("running");
    if (QTest::currentTestFailed()) return;
    // Past the approach, its time is no longer shown beside the exercise's.
    QTRY_VERIFY_WITH_TIMEOUT(
        !page_->stateBar()->timesShown().contains(QStringLiteral("to the start position")),
        kSessionTimeoutMs);
    auto* pause = find<QPushButton>("sessionPauseButton");
    QTest::mouseClick(pause, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("paused"),
                              kSessionTimeoutMs);
    fitsBothScreens("paused");
    if (QTest::currentTestFailed()) return;
    QTest::mouseClick(find<QPushButton>("sessionStopButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
    QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("stopped"));
    QVERIFY(find<SessionSummaryCard>("sessionSummaryCard")->isVisible());
    // Ended: the exercise given of the planned, nothing "left" to count down.
    const QString times = page_->stateBar()->timesShown();
    QVERIFY2(QRegularExpression(QStringLiteral("^[0-9]{2}:[0-9]{2} of 00:40(\n|$)"))
                 .match(times)
                 .hasMatch(),
             qPrintable(times));
    QVERIFY2(!times.contains(QStringLiteral("left")), qPrintable(times));
    fitsBothScreens("stopped, its summary shown");
}

void WindowFitsTests::anAssessmentAndItsResultCardFitA1366x768And1280x800Screen() {
    auto* exercises = find<QComboBox>("sessionExercisePicker");
    exercises->setCurrentIndex(exercises->count() - 1);  // the assessment: the list's last
    QVERIFY(AssessmentChoice::isChosen(exercises));
    // Its own face: its fixed-gain controller, locked; no learned weights offered.
    auto* controller = find<QComboBox>("sessionControllerPicker");
    QCOMPARE(controller->currentData().toString(), QStringLiteral("assessment-pd"));
    QVERIFY(!controller->isEnabled());
    QVERIFY(!find<QWidget>("sessionWeightsCheck")->isVisible());
    fitsBothScreens("an assessment chosen");
    if (QTest::currentTestFailed()) return;
    QTest::mouseClick(find<QPushButton>("sessionStartButton"), Qt::LeftButton);
    QVERIFY(page_->sessionRunning());
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    fitsBothScreens("an assessment running");
    if (QTest::currentTestFailed()) return;
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kAssessmentTimeoutMs);
    QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("completed"));
    QVERIFY(page_->impedanceCard()->isVisible());
    fitsBothScreens("an assessment's result card");
    if (QTest::currentTestFailed()) return;
    // New session: the page empties, the window stays as it was given.
    QTest::mouseClick(find<QPushButton>("sessionNewButton"), Qt::LeftButton);
    QVERIFY(!page_->impedanceCard()->isVisible());
    fitsBothScreens("after New session");
    // Back to an exercise: the chosen controller returns, unlocked.
    choose("sessionExercisePicker", QStringLiteral("paper"));
    QCOMPARE(controller->currentData().toString(), QStringLiteral("nn-itsm"));
    QVERIFY(controller->isEnabled());
}

void WindowFitsTests::theBannerOverTheOtherPagesMovesNothing() {
    choose("sessionExercisePicker", QStringLiteral("paper"));
    MainWindow& w = fixture_.window();
    w.resize(1366, 768);
    auto* history = w.findChild<HistoryPage*>();
    w.pages()->setCurrentWidget(history);
    QApplication::processEvents();
    const QRect pages = w.pages()->geometry();
    const QRect page = history->geometry();
    w.pages()->setCurrentWidget(page_);
    QTest::mouseClick(find<QPushButton>("sessionStartButton"), Qt::LeftButton);
    QVERIFY(page_->sessionRunning());
    w.pages()->setCurrentWidget(history);
    SessionBanner* banner = w.sessionBanner();
    QTRY_VERIFY_WITH_TIMEOUT(banner->isVisible(), kSessionTimeoutMs);
    QApplication::processEvents();
    QCOMPARE(w.pages()->geometry(), pages);
    QCOMPARE(history->geometry(), page);
    // Over no tab and no part of the page.
    const QTabBar* tabs = w.pages()->tabBar();
    const QRect on_window(banner->mapTo(&w, QPoint(0, 0)), banner->size());
    for (int i = 0; i < tabs->count(); ++i) {
        const QRect tab(tabs->mapTo(&w, tabs->tabRect(i).topLeft()), tabs->tabRect(i).size());
        QVERIFY2(!on_window.intersects(tab), qPrintable(QString::number(i)));
    }
    QVERIFY(!on_window.intersects(QRect(history->mapTo(&w, QPoint(0, 0)), history->size())));
    auto* stop = banner->findChild<QPushButton*>(QStringLiteral("bannerEmergencyStopButton"));
    QVERIFY(stop != nullptr && stop->isVisible());
    QVERIFY(
        QRect(QPoint(0, 0), w.size()).contains(QRect(stop->mapTo(&w, QPoint(0, 0)), stop->size())));
    QTest::mouseClick(stop, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-window-fits-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::WindowFitsTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_window_fits.moc"
