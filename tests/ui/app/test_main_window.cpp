#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QGuiApplication>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QTabWidget>
#include <QTableView>
#include <QTest>
#include <QTextBrowser>

#include <stdexcept>

#include "db/commissioning_repository.h"
#include "db/station_name.h"
#include "services/station/station_check_record.h"
#include "ui/app/device/device_page.h"
#include "ui/app/exercises/exercises_page.h"
#include "ui/app/history/history_page.h"
#include "ui/app/session/session_page.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/about_box.h"
#include "ui/app/window/main_window.h"
#include "ui/app/window/manual_dialog.h"
#include "ui/app/window/translation.h"
#include "ui_app_tests.h"

namespace exo::ui::test {

void UiAppTests::sessionAndHistoryPagesExist() {
    QTabWidget* tabs = fixture_.window().pages();
    QCOMPARE(tabs->count(), 6);  // the fixture logs in an administrator: Audit too
    QCOMPARE(tabs->tabText(0), QStringLiteral("Subjects"));
    QCOMPARE(tabs->tabText(1), QStringLiteral("Exercises"));
    QCOMPARE(tabs->tabText(2), QStringLiteral("Session"));
    QCOMPARE(tabs->tabText(3), QStringLiteral("History"));
    QCOMPARE(tabs->tabText(4), QStringLiteral("Device"));
    QCOMPARE(tabs->tabText(5), QStringLiteral("Audit"));
    QCOMPARE(tabs->widget(4), static_cast<QWidget*>(fixture_.window().devicePage()));
    QCOMPARE(tabs->widget(2)->objectName(), QStringLiteral("sessionPage"));
    QCOMPARE(tabs->widget(3)->objectName(), QStringLiteral("historyPage"));
    // Built once with the window: the real pages, no placeholder replaced later.
    QCOMPARE(tabs->widget(2), static_cast<QWidget*>(fixture_.window().sessionPage()));
    QCOMPARE(tabs->widget(3), static_cast<QWidget*>(fixture_.window().historyPage()));
    QVERIFY(fixture_.find<QLabel>(QStringLiteral("sessionPageText")) == nullptr);
}

// verifies: RC-44
void UiAppTests::headerNamesSubjectAndExercise() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    fixture_.window().subjectsPage()->refresh();
    fixture_.settle();
    fixture_.window().subjectsPage()->selectSubject(QStringLiteral("P-0042"));
    fixture_.window().setBackend(QStringLiteral("simulator"));
    const QString header = fixture_.find<QLabel>(QStringLiteral("headerLabel"))->text();
    QVERIFY2(header.contains(QStringLiteral("Subject: P-0042")), qPrintable(header));
    QVERIFY2(header.contains(QStringLiteral("Exercise: paper")), qPrintable(header));
    QVERIFY2(header.contains(QStringLiteral("Backend: simulator")), qPrintable(header));
}

void UiAppTests::lastChoicesAreKeptInSettings() {
    addSubjectWithElbowRange(fixture_.database(), "A-1");
    addSubjectWithElbowRange(fixture_.database(), "B-2");
    fixture_.window().subjectsPage()->refresh();
    fixture_.settle();
    fixture_.window().subjectsPage()->selectSubject(QStringLiteral("B-2"));
    fixture_.window().pages()->setCurrentIndex(1);
    // Not the default 1400 x 900, and above the pages' minimum height (the Session page's).
    const QSize size(1234, 977);
    fixture_.window().resize(size);
    QVERIFY(fixture_.window().close());
    fixture_.reopenWindow();
    QCOMPARE(fixture_.window().subjectsPage()->currentSubjectCode(), QStringLiteral("B-2"));
    QCOMPARE(fixture_.window().pages()->currentIndex(), 1);
    // The size comes back fitted to the screen it opens on (issue 30: never larger than the
    // screen, however large it was saved; never below its minimum, 944 wide here, which the
    // test platform's 800x800 screen is narrower than).
    MainWindow& w = fixture_.window();
    const QScreen* screen = QGuiApplication::primaryScreen();
    QVERIFY(screen != nullptr);
    const QSize room = screen->availableGeometry().size();
    const QSize least = w.minimumSizeHint().expandedTo(w.minimumSize());
    const QString what =
        QStringLiteral("restored %1x%2, saved %3x%4 on a %5x%6 screen, least %7x%8")
            .arg(w.width())
            .arg(w.height())
            .arg(size.width())
            .arg(size.height())
            .arg(room.width())
            .arg(room.height())
            .arg(least.width())
            .arg(least.height());
    QVERIFY2(size.height() > room.height(), qPrintable(what));  // the case this checks
    QVERIFY2(w.height() <= room.height() && w.height() >= least.height(), qPrintable(what));
    QVERIFY2(w.width() <= std::max(room.width(), least.width()) && w.width() >= least.width(),
             qPrintable(what));
}

// verifies: RC-11
void UiAppTests::closingDuringASessionAsksFirst() {
    MainWindow& w = fixture_.window();
    bool running = true;
    std::function<void()> when_stopped;
    w.setCloseGuard([&] { return running; },
                    [&](std::function<void()> stopped) { when_stopped = std::move(stopped); });
    QVERIFY(!w.close());
    QVERIFY(w.isVisible());
    QMessageBox* question = w.closeQuestion();
    QVERIFY(question != nullptr);
    QTRY_VERIFY(question->isVisible());

    // "Keep the session running": nothing happens.
    QTest::mouseClick(question->findChild<QPushButton*>(QStringLiteral("keepRunningButton")),
                      Qt::LeftButton);
    QTRY_VERIFY(w.closeQuestion() == nullptr);
    QVERIFY(!when_stopped);
    QVERIFY(w.isVisible());

    // "Stop and close": the session is asked to stop; the window closes once it has.
    QVERIFY(!w.close());
    question = w.closeQuestion();
    QVERIFY(question != nullptr);
    QTest::mouseClick(question->findChild<QPushButton*>(QStringLiteral("stopAndCloseButton")),
                      Qt::LeftButton);
    QTRY_VERIFY(static_cast<bool>(when_stopped));
    QVERIFY(w.isVisible());  // still there while the arm returns to rest
    running = false;
    when_stopped();
    QTRY_VERIFY(!w.isVisible());
}

// verifies: RC-11
void UiAppTests::quitIsCtrlQAndAsksDuringASession() {
    MainWindow& w = fixture_.window();
    auto* quit = w.findChild<QAction*>(QStringLiteral("quitAction"));
    QVERIFY(quit != nullptr);
    QCOMPARE(quit->shortcut(), QKeySequence(QStringLiteral("Ctrl+Q")));
    QVERIFY(w.findChild<QMenu*>(QStringLiteral("fileMenu"))->actions().contains(quit));
    bool running = true;
    bool stop_asked = false;
    w.setCloseGuard([&] { return running; }, [&](std::function<void()>) { stop_asked = true; });
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QTest::keyClick(&w, Qt::Key_Q, Qt::ControlModifier);
    // A session runs: Quit asks first, like the window's close, and stops nothing yet.
    QTRY_VERIFY(w.closeQuestion() != nullptr);
    QVERIFY(w.isVisible());
    QVERIFY(!stop_asked);
    QTest::mouseClick(
        w.closeQuestion()->findChild<QPushButton*>(QStringLiteral("stopAndCloseButton")),
        Qt::LeftButton);
    QTRY_VERIFY(stop_asked);
    QVERIFY(w.isVisible());  // until the session has stopped
    running = false;
    quit->trigger();  // nothing runs now: Quit closes at once
    QTRY_VERIFY(!w.isVisible());
}

void UiAppTests::aboutGivesTheVersionTheLicencesAndTheSoup() {
    QCoreApplication::setApplicationVersion(QStringLiteral("exorehab 9.8.7 (commit 0123456789ab)"));
    const QString text = aboutText();
    QVERIFY2(text.contains(QStringLiteral("exorehab 9.8.7 (commit 0123456789ab)")),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("LGPL-3.0")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("not decided yet")), qPrintable(text));
    // The SOUP list compiled in from docs/safety/soup.yaml: its first entry and Eigen.
    QVERIFY2(text.contains(QStringLiteral("<li>Qt 6 (Core, Gui, Widgets, Concurrent, Test)</li>")),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Eigen")), qPrintable(text));
    MainWindow& w = fixture_.window();
    w.findChild<QAction*>(QStringLiteral("aboutAction"))->trigger();
    QMessageBox* box = nullptr;
    QTRY_VERIFY((box = w.findChild<QMessageBox*>(QStringLiteral("aboutBox"))) != nullptr);
    QTRY_VERIFY(box->isVisible());
    QVERIFY(box->text().contains(QStringLiteral("9.8.7")));
    box->close();
}

void UiAppTests::theManualOpensFromHelp() {
    // The build tree's copy (build/share/doc/exorehab), where an installed one has its own.
    const QString path = manualPath();
    QVERIFY2(path.endsWith(QStringLiteral("share/doc/exorehab/therapist-manual.md")),
             qPrintable(path));
    MainWindow& w = fixture_.window();
    w.findChild<QAction*>(QStringLiteral("manualAction"))->trigger();
    QDialog* dialog = nullptr;
    QTRY_VERIFY((dialog = w.findChild<QDialog*>(QStringLiteral("manualDialog"))) != nullptr);
    const QString text =
        dialog->findChild<QTextBrowser*>(QStringLiteral("manualText"))->toPlainText();
    QVERIFY2(text.contains(QStringLiteral("EMERGENCY STOP")), qPrintable(text.left(300)));
    QVERIFY(!text.contains(QStringLiteral("not installed")));
    dialog->close();
}

void UiAppTests::frenchLocaleShowsFrenchLabels() {
    struct BackToEnglish {
        ~BackToEnglish() {
            installTranslation(*QCoreApplication::instance(), QStringLiteral("en"));
        }
    } restore;
    QVERIFY(installTranslation(*QCoreApplication::instance(), QStringLiteral("fr")));  // --lang fr
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    fixture_.reopenWindow();
    QTabWidget* tabs = fixture_.window().pages();
    QCOMPARE(tabs->tabText(0), QStringLiteral("Sujets"));
    QCOMPARE(tabs->tabText(1), QStringLiteral("Exercices"));
    QCOMPARE(tabs->tabText(2), QStringLiteral("Séance"));
    QCOMPARE(tabs->tabText(3), QStringLiteral("Historique"));
    QCOMPARE(fixture_.find<QPushButton>(QStringLiteral("addSubjectButton"))->text(),
             QStringLiteral("Ajouter un sujet…"));
    auto* table = fixture_.find<QTableView>(QStringLiteral("subjectTable"));
    QCOMPARE(table->model()->headerData(4, Qt::Horizontal).toString(), QStringLiteral("Taille"));
    QCOMPARE(table->model()->index(0, 4).data().toString(),
             QStringLiteral("1,65 m"));  // decimal comma
    const QString summary = fixture_.find<QLabel>(QStringLiteral("exerciseCheckSummary"))->text();
    QVERIFY2(summary.startsWith(QStringLiteral("Compatible avec")), qPrintable(summary));
}

// The Device page: this station's last commissioning record with its date and serial
// numbers, and the station check on demand, whose result (a stall injected, not waited for)
// is told with its figure and kept; no session starts while it runs.
// verifies: RC-58
void UiAppTests::devicePageShowsTheRecordAndChecksTheStation() {
    {
        db::CommissioningRow row;
        row.station = db::stationName();
        row.backend = "can:can0";
        row.created_at = "2026-12-24T07:42:10.000Z";
        row.user_id = fixture_.user().actor().user_id;
        row.ok = true;
        row.outcome = "homed";
        row.no_patient_confirmed = "prompt";
        row.shoulder_serial = 0x3A6B1201;
        row.elbow_serial = 0x3A6B1202;
        row.record_json = "{}";
        db::CommissioningRepository(fixture_.database().connection()).insert(row);
    }
    DevicePage* page = fixture_.window().devicePage();
    fixture_.window().pages()->setCurrentWidget(page);
    QTRY_VERIFY(page->recordText().contains(QStringLiteral("Last commissioning")));
    QVERIFY2(page->recordText().contains(QStringLiteral("0x3A6B1201")),
             qPrintable(page->recordText()));
    QVERIFY2(page->recordText().contains(QStringLiteral("homed")), qPrintable(page->recordText()));
    QVERIFY2(page->checkText().contains(QStringLiteral("not been checked yet")),
             qPrintable(page->checkText()));

    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, page->setCheckInjection("stall:60"));
    page->setCheckSeconds(0.5);
    page->setCheckInjection("stall:60@0.1");
    auto* button = page->findChild<QPushButton*>(QStringLiteral("deviceCheckButton"));
    QVERIFY(button != nullptr);
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(page->checking());
    QVERIFY(!button->isEnabled());
    QVERIFY(!fixture_.window().sessionPage()->sessionRunning());
    QVERIFY(page->busyReason().contains(QStringLiteral("station check is running")));
    QTRY_VERIFY_WITH_TIMEOUT(page->checkText().contains(QStringLiteral("Last check")), 30'000);
    QVERIFY(!page->checking());
    QVERIFY(button->isEnabled());
    const QString text = page->checkText();
    QVERIFY2(text.contains(QStringLiteral("held the control loop for")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("a session may end early")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Real-time scheduling:")), qPrintable(text));
    const auto kept =
        services::latestStationCheck(fixture_.database().connection(), db::stationName());
    QVERIFY(kept.has_value());
    QVERIFY(kept->row.longest_gap_ms >= 60.0);
}

}  // namespace exo::ui::test
