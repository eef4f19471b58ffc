// The screenshot tool's real sessions (issue 30): the Session page running, paused and stopped
// by the therapist, History with the stopped session, the first page of its PDF report, and
// a whole passive stretch assessment with its result card, each at the screen's size.
#include "screenshot_sessions.h"

#include <cstdio>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QProcess>
#include <QPushButton>
#include <QTableView>
#include <QTest>

#include "services/report/session_report_data.h"
#include "ui/app/history/history_page.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/session/session_summary_card.h"
#include "ui/report/session_report.h"

namespace exo::ui::test {
namespace {

void saveWindow(QWidget* w, const QString& path) {
    QCoreApplication::processEvents();
    if (!w->grab().save(path)) std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
    std::printf("%s\n", qPrintable(path));
}

bool waitFor(const std::function<bool()>& done, int ms, const char* what) {
    if (QTest::qWaitFor(done, ms)) return true;
    std::fprintf(stderr, "gave up waiting for %s\n", what);
    return false;
}

void pick(QComboBox* box, int index) {
    if (index >= 0) box->setCurrentIndex(index);
}

}  // namespace

void sessionStateScreens(UiAppFixture& f, const QString& prefix) {
    MainWindow& w = f.window();
    SessionPage* page = w.sessionPage();
    page->setConfigPath(tolerantTimingConfig(f.dir()));  // a loaded machine's stalls are no fault
    w.pages()->setCurrentWidget(page);
    page->refresh();
    auto* subject = page->findChild<QComboBox*>(QStringLiteral("sessionSubjectPicker"));
    auto* exercise = page->findChild<QComboBox*>(QStringLiteral("sessionExercisePicker"));
    pick(subject, subject->findText(QStringLiteral("P-0003")));
    pick(exercise, exercise->findText(QStringLiteral("paper")));
    saveWindow(&w, prefix + "-session-idle.png");
    page->findChild<QPushButton*>(QStringLiteral("sessionStartButton"))->click();
    const auto state = [page](const char* key) {
        return page->stateBar()->stateKey() == QLatin1String(key);
    };
    waitFor([&] { return state("running"); }, 60000, "running");
    QTest::qWait(4000);  // some exercise drawn
    saveWindow(&w, prefix + "-session-running.png");
    // The same moment in the engineer's view (View > Engineering view), then back.
    auto* engineering = w.findChild<QAction*>(QStringLiteral("engineeringViewAction"));
    engineering->setChecked(true);
    QTest::qWait(1000);
    saveWindow(&w, prefix + "-session-running-engineering.png");
    engineering->setChecked(false);
    auto* pause = page->findChild<QPushButton*>(QStringLiteral("sessionPauseButton"));
    pause->click();
    waitFor([&] { return state("paused"); }, 60000, "paused");
    QTest::qWait(2500);
    saveWindow(&w, prefix + "-session-paused.png");
    pause->click();
    waitFor([&] { return state("running"); }, 60000, "running again");
    QTest::qWait(2000);
    page->findChild<QPushButton*>(QStringLiteral("sessionStopButton"))->click();
    waitFor([&] { return !page->sessionRunning(); }, 60000, "the stop");
    saveWindow(&w, prefix + "-session-stopped.png");
    const std::int64_t stopped =
        page->findChild<SessionSummaryCard*>(QStringLiteral("sessionSummaryCard"))->sessionId();

    // History with it, and its report's first page.
    auto* history = w.findChild<HistoryPage*>();
    w.pages()->setCurrentWidget(history);
    history->refresh();
    f.settle();
    saveWindow(&w, prefix + "-history-stopped.png");
    engineering->setChecked(true);
    f.settle();
    saveWindow(&w, prefix + "-history-stopped-engineering.png");
    engineering->setChecked(false);
    const QString pdf = prefix + "-report-stopped.pdf";
    writeSessionReport(report::loadSessionReportData(f.database(), stopped), pdf);
    QProcess::execute(
        QStringLiteral("pdftoppm"),
        {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("80"), QStringLiteral("-f"),
         QStringLiteral("1"), QStringLiteral("-l"), QStringLiteral("1"),
         QStringLiteral("-singlefile"), pdf, prefix + "-report-stopped-page1"});
    std::printf("%s\n", qPrintable(prefix + "-report-stopped-page1.png"));

    // A whole assessment of P-0042 (elbow 0 to 130 degrees), then its result card.
    w.pages()->setCurrentWidget(page);
    page->findChild<QPushButton*>(QStringLiteral("sessionNewButton"))->click();
    pick(subject, subject->findText(QStringLiteral("P-0042")));
    pick(exercise, exercise->count() - 1);  // the assessment
    saveWindow(&w, prefix + "-session-assessment-chosen.png");
    page->findChild<QPushButton*>(QStringLiteral("sessionStartButton"))->click();
    waitFor([&] { return state("running"); }, 60000, "the assessment");
    QTest::qWait(8000);
    saveWindow(&w, prefix + "-session-assessment-running.png");
    waitFor([&] { return !page->sessionRunning(); }, 400000, "the assessment's end");
    saveWindow(&w, prefix + "-session-assessment-card.png");
    page->findChild<QPushButton*>(QStringLiteral("sessionNewButton"))->click();
}

}  // namespace exo::ui::test
