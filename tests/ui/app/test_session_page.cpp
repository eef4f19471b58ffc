// Qt Test tests of the Session page: real widgets (found by objectName), real sessions
// on the simulator through the session service (paced: they take their real time), the
// real database file. Its own executable: each test runs seconds of real time.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTableView>
#include <QTest>

#include <nlohmann/json.hpp>

#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "db/weights_repository.h"
#include "ui/app/history/history_page.h"
#include "ui/app/history/history_table_model.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_plots.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/session/session_summary_card.h"
#include "ui/app/window/translation.h"
#include "ui/plot/plot_widget.h"
#include "ui/report/session_text.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

// Real time on a loaded machine: generous, never a speed assertion.
constexpr int kSessionTimeoutMs = 60'000;

class SessionPageTests : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup() { fixture_.tearDown(); }
    void fiveSecondSessionCompletesWithPlotsAndNote();
    void newSessionShowsAnEmptyPageAndTheNextPlan();
    void secondSessionOffersAndUsesTheFirstsWeights();
    void anAbortedSessionsWeightsAreUsedOnlyOnPurpose();
    void escapeKeyAbortsWithZeroTorqueFromTheNextCycle();
    void aFrozenWindowEndsTheSessionEarlyWithTheSmoothStop();
    void theRealtimeNoticeSaysWhetherItIsInEffect();
    void repeatedStallWarningsAreOneLine();
    void eventsAndEndReasonsInTheTherapistsWordsInEnglishAndFrench();
    void closingDuringASessionStopsItSmoothlyThenCloses();

  private:
    template <typename T>
    T* find(const char* name) {
        T* w = page_->findChild<T*>(QString::fromLatin1(name));
        if (w == nullptr) qFatal("no widget named %s", name);
        return w;
    }
    void choose(const char* picker, const QString& text);
    // Starts a session of P-0042 on the 5 s exercise; returns once it runs.
    void startSession();
    // Waits for the end (state `expected_state`); *id: the session's row.
    void runToEnd(const QString& expected_state, std::int64_t* id);

    UiAppFixture fixture_;
    SessionPage* page_ = nullptr;
};

void SessionPageTests::init() {
    fixture_.setUp();
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    addFiveSecondExercise(fixture_.database(), fixture_.context().device_limits);
    page_ = fixture_.window().sessionPage();
    page_->setConfigPath(tolerantTimingConfig(fixture_.dir()));
    fixture_.window().pages()->setCurrentWidget(page_);
    page_->refresh();
    choose("sessionSubjectPicker", QStringLiteral("P-0042"));
    choose("sessionExercisePicker", QStringLiteral("five-seconds"));
}

void SessionPageTests::choose(const char* picker, const QString& text) {
    auto* box = find<QComboBox>(picker);
    const int i = box->findText(text);
    QVERIFY2(i >= 0, qPrintable(QStringLiteral("%1 has no item %2").arg(picker, text)));
    box->setCurrentIndex(i);
}

void SessionPageTests::startSession() {
    auto* start = find<QPushButton>("sessionStartButton");
    QVERIFY2(start->isEnabled(), qPrintable(find<QLabel>("sessionStartReason")->text()));
    QTest::mouseClick(start, Qt::LeftButton);
    QVERIFY(page_->sessionRunning());
    QVERIFY(!find<QComboBox>("sessionSubjectPicker")->isEnabled());  // locked while it runs
    QVERIFY(find<QPushButton>("sessionEmergencyStopButton")->isEnabled());
}

void SessionPageTests::runToEnd(const QString& expected_state, std::int64_t* id) {
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
    QVERIFY2(page_->stateBar()->stateKey() == expected_state,
             qPrintable(page_->stateBar()->stateText()));
    auto* card = find<SessionSummaryCard>("sessionSummaryCard");
    QVERIFY(card->isVisible());
    *id = card->sessionId();
    QVERIFY(*id > 0);
}

void SessionPageTests::fiveSecondSessionCompletesWithPlotsAndNote() {
    startSession();
    if (QTest::currentTestFailed()) return;
    // The plots draw while it runs (points, not only axes).
    PlotWidget* plots = page_->plots()->plotWidget();
    QTRY_VERIFY_WITH_TIMEOUT(plots->lastDrawnPointCount(0, 1) > 0, kSessionTimeoutMs);
    std::int64_t id = 0;
    runToEnd(QStringLiteral("completed"), &id);
    if (QTest::currentTestFailed()) return;
    QVERIFY(id > 0);
    QTRY_VERIFY(plots->lastDrawnPointCount(0, 1) > 0);
    QVERIFY(plots->lastDrawnPointCount(ShoulderTorque, 0) > 0);  // u
    QVERIFY(page_->stateBar()->stateText().contains(QStringLiteral("COMPLETED")));

    auto* note = find<QPlainTextEdit>("sessionNoteEdit");
    QTest::keyClicks(note, QStringLiteral("tolerated well"));
    QTest::mouseClick(find<QPushButton>("sessionSaveNoteButton"), Qt::LeftButton);
    fixture_.settle();  // saved through the database worker
    QCOMPARE(db::SessionRepository(fixture_.database().connection()).get(id).note,
             std::string("tolerated well"));

    // The History page lists it, with its status, metrics and note.
    auto* history = fixture_.window().findChild<HistoryPage*>();
    QVERIFY(history != nullptr);
    fixture_.window().pages()->setCurrentWidget(history);
    history->refresh();
    auto* table = history->findChild<QTableView*>(QStringLiteral("historyTable"));
    QVERIFY(table != nullptr);
    QAbstractItemModel* rows = table->model();
    QCOMPARE(rows->rowCount(), 1);
    const auto cell = [&](int column) { return rows->index(0, column).data().toString(); };
    QCOMPARE(cell(HistoryTableModel::Id), QString::number(id));
    QCOMPARE(cell(HistoryTableModel::Status), QStringLiteral("completed"));
    QVERIFY2(cell(HistoryTableModel::PeakTorqueShoulder).contains(QStringLiteral("N m")),
             qPrintable(cell(HistoryTableModel::PeakTorqueShoulder)));
    QCOMPARE(cell(HistoryTableModel::Note), QStringLiteral("tolerated well"));
}

void SessionPageTests::newSessionShowsAnEmptyPageAndTheNextPlan() {
    auto* time = find<QLabel>("sessionTimeLabel");
    auto* readout = find<QLabel>("sessionReadout");
    auto* events = find<QListWidget>("sessionEventList");
    auto* drives = find<QLabel>("sessionDrivesLabel");
    auto* session = find<QLabel>("sessionIdLabel");
    auto* card = find<SessionSummaryCard>("sessionSummaryCard");
    // Before any session: what Start would run (paper's start: 18 degrees to move at
    // 0.2 rad/s peak), not "00:00 / 00:00".
    const QString plan =
        QStringLiteral("Ready: about 3 s to the start position,\nthen 00:05 of exercise");
    QCOMPARE(time->text(), plan);
    const QString no_numbers = readout->text();

    startSession();
    if (QTest::currentTestFailed()) return;
    // The move to the start position is counted apart from the exercise's clock.
    QTRY_VERIFY2_WITH_TIMEOUT(time->text().contains(QStringLiteral("\nto the start position 00:0")),
                              qPrintable(time->text()), kSessionTimeoutMs);
    QVERIFY2(time->text().startsWith(QStringLiteral("00:00 / 00:05")), qPrintable(time->text()));
    std::int64_t id = 0;
    runToEnd(QStringLiteral("completed"), &id);
    if (QTest::currentTestFailed()) return;
    // What the session left on the page.
    QVERIFY(readout->text() != no_numbers);
    QVERIFY(!page_->plots()->isEmpty());
    QVERIFY(events->count() > 0);
    QVERIFY(!drives->text().isEmpty());
    QCOMPARE(session->text(), QStringLiteral("session #%1").arg(id));
    // Ended: the exercise given of the planned, nothing left to count down.
    QVERIFY2(time->text().startsWith(QStringLiteral("00:05 of 00:05")), qPrintable(time->text()));

    QTest::mouseClick(find<QPushButton>("sessionNewButton"), Qt::LeftButton);
    QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("idle"));
    QCOMPARE(page_->stateBar()->stateText(), QStringLiteral("IDLE"));
    // Not "no session yet" after one: the part says what Start makes.
    QCOMPARE(session->text(), QStringLiteral("new session"));
    QCOMPARE(drives->text(), QString());
    QCOMPARE(time->text(), plan);
    QCOMPARE(readout->text(), no_numbers);
    QVERIFY(page_->plots()->isEmpty());
    QCOMPARE(events->count(), 0);
    QVERIFY(!card->isVisible());
    QCOMPARE(card->sessionId(), std::int64_t{0});
    QVERIFY(find<QLabel>("sessionSummaryTitle")->text().isEmpty());
    QVERIFY(find<QPushButton>("sessionStartButton")->isVisible());
    QVERIFY(find<QPushButton>("sessionStartButton")->isEnabled());

    // Another exercise, another plan: paper's 40 s.
    choose("sessionExercisePicker", QStringLiteral("paper"));
    QVERIFY2(time->text().endsWith(QStringLiteral("then 00:40 of exercise")),
             qPrintable(time->text()));
}

void SessionPageTests::secondSessionOffersAndUsesTheFirstsWeights() {
    auto* weights = find<QCheckBox>("sessionWeightsCheck");
    QVERIFY(!weights->isChecked());  // nothing learned yet
    QVERIFY(!weights->isEnabled());
    startSession();
    if (QTest::currentTestFailed()) return;
    std::int64_t first = 0;
    runToEnd(QStringLiteral("completed"), &first);
    if (QTest::currentTestFailed()) return;
    QTest::mouseClick(find<QPushButton>("sessionNewButton"), Qt::LeftButton);
    QVERIFY(weights->isEnabled());
    QVERIFY(weights->isChecked());
    QVERIFY2(weights->text().contains(QStringLiteral("session #%1").arg(first)),
             qPrintable(weights->text()));
    // When it was learned: local, in the locale's words, not the stored UTC text.
    const auto saved =
        db::WeightsRepository(fixture_.database().connection())
            .list(db::SubjectRepository(fixture_.database().connection()).getByCode("P-0042").id);
    QVERIFY(!saved.empty());
    const QString info = find<QLabel>("sessionWeightsInfo")->text();
    QCOMPARE(info, QStringLiteral("Learned in session #%1 on %2.")
                       .arg(first)
                       .arg(SessionText::localTimeInWords(saved.back().created_at)));
    QVERIFY2(!info.contains(QLatin1Char('Z')), qPrintable(info));
    // Idle, the bar's warm start is the box's: ticked, the set it names; unticked, none.
    auto* warm = find<QLabel>("sessionWarmStartLabel");
    const QString offered = QStringLiteral("warm start: v1 of session #%1").arg(first);
    QCOMPARE(warm->text(), offered);
    weights->click();
    QCOMPARE(warm->text(), QStringLiteral("warm start: no"));
    weights->click();
    QCOMPARE(warm->text(), offered);

    startSession();
    if (QTest::currentTestFailed()) return;
    std::int64_t second = 0;
    runToEnd(QStringLiteral("completed"), &second);
    if (QTest::currentTestFailed()) return;
    QVERIFY(second != first);
    QCOMPARE(warm->text(), offered);  // ended, the same words for the same set
    db::Connection& c = fixture_.database().connection();
    const auto initial = db::SessionRepository(c).get(second).initial_weights_id;
    QVERIFY(initial.has_value());
    const auto learned = c.queryInt(
        "SELECT count(*) FROM learned_weights WHERE session_id = " + std::to_string(first) +
        " AND id = " + std::to_string(*initial));
    QCOMPARE(learned, 1);
}

// verifies: RC-29
void SessionPageTests::anAbortedSessionsWeightsAreUsedOnlyOnPurpose() {
    auto* weights = find<QCheckBox>("sessionWeightsCheck");
    auto* pick = find<QComboBox>("sessionWeightsPicker");
    auto* estop = find<QPushButton>("sessionEmergencyStopButton");
    QVERIFY(!pick->isVisible());  // nothing learned yet
    startSession();
    if (QTest::currentTestFailed()) return;
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    QTest::mouseClick(estop, Qt::LeftButton);
    std::int64_t first = 0;
    runToEnd(QStringLiteral("aborted"), &first);
    if (QTest::currentTestFailed()) return;
    QTest::mouseClick(find<QPushButton>("sessionNewButton"), Qt::LeftButton);

    // Kept and listed, marked, but not taken by default.
    QVERIFY(weights->isEnabled());
    QVERIFY(!weights->isChecked());
    QVERIFY(pick->isVisible());
    QVERIFY(!pick->isEnabled());
    QCOMPARE(pick->count(), 1);
    QVERIFY2(pick->itemText(0).contains(
                 QStringLiteral("session #%1 (aborted, did not complete").arg(first)),
             qPrintable(pick->itemText(0)));
    weights->click();
    QVERIFY(weights->isChecked());
    QVERIFY(pick->isEnabled());
    auto* info = find<QLabel>("sessionWeightsInfo");
    QVERIFY2(info->text().contains(QStringLiteral("only on purpose")), qPrintable(info->text()));

    startSession();
    if (QTest::currentTestFailed()) return;
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    QTest::mouseClick(estop, Qt::LeftButton);
    std::int64_t second = 0;
    runToEnd(QStringLiteral("aborted"), &second);
    if (QTest::currentTestFailed()) return;
    db::Connection& c = fixture_.database().connection();
    const auto initial = db::SessionRepository(c).get(second).initial_weights_id;
    QVERIFY(initial.has_value());
    QCOMPARE(c.queryInt("SELECT count(*) FROM learned_weights WHERE session_id = " +
                        std::to_string(first) + " AND id = " + std::to_string(*initial)),
             std::int64_t{1});
    const QString body = find<QLabel>("sessionSummaryBody")->text();
    QVERIFY2(body.contains(QStringLiteral("chosen on purpose: that session was aborted")),
             qPrintable(body));
    QVERIFY2(find<QLabel>("sessionWarmStartLabel")
                 ->text()
                 .contains(QStringLiteral("of session #%1 (did not complete)").arg(first)),
             qPrintable(find<QLabel>("sessionWarmStartLabel")->text()));
}

// verifies: RC-9 RC-8
void SessionPageTests::escapeKeyAbortsWithZeroTorqueFromTheNextCycle() {
    startSession();
    if (QTest::currentTestFailed()) return;
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    // Whatever has focus: here the whole-session toggle of the plots.
    auto* toggle = find<QCheckBox>("sessionWholeSessionCheck");
    toggle->setFocus();
    QTRY_VERIFY(toggle->hasFocus() || QApplication::focusWidget() != nullptr);
    QWidget* focused = QApplication::focusWidget() ? QApplication::focusWidget() : toggle;
    QTest::keyClick(focused, Qt::Key_Escape);
    std::int64_t id = 0;
    runToEnd(QStringLiteral("aborted"), &id);
    if (QTest::currentTestFailed()) return;
    QVERIFY2(page_->stateBar()->stateText().contains(QStringLiteral("emergency stop"),
                                                     Qt::CaseInsensitive),
             qPrintable(page_->stateBar()->stateText()));

    const auto log = db::TelemetryLogReader(fixture_.database().connection()).readAll(id);
    QVERIFY(!log.empty());
    bool aborted = false;
    int after = 0;
    for (const TelemetrySample& s : log) {
        if (s.state == SessionState::Aborted) aborted = true;
        if (!aborted) continue;
        ++after;
        QVERIFY2(s.u == Vec2::Zero(), qPrintable(QStringLiteral("u != 0 at t = %1").arg(s.t)));
    }
    QVERIFY(aborted);
    QVERIFY(after > 0);
}

// The GUI thread blocked 2 s mid-session on purpose (--inject window-freeze:2000@1): the loop
// hears no beat for over safety.window_silence (1 s) and makes the smooth stop, ending early
// with the window's silence in the therapist's words; the row says so too.
// verifies: RC-57
void SessionPageTests::aFrozenWindowEndsTheSessionEarlyWithTheSmoothStop() {
    page_->setInjections({"window-freeze:2000@1"});
    startSession();
    if (QTest::currentTestFailed()) return;
    std::int64_t id = 0;
    runToEnd(QStringLiteral("ended_early"), &id);
    if (QTest::currentTestFailed()) return;
    const QString reason = page_->stateBar()->stateText();
    QVERIFY2(reason.contains(QStringLiteral("The application window stopped responding for")),
             qPrintable(reason));
    QVERIFY2(reason.count(QStringLiteral("returned to rest")) == 1, qPrintable(reason));
    const db::SessionRecord row = db::SessionRepository(fixture_.database().connection()).get(id);
    QCOMPARE(row.status, db::SessionStatus::EndedEarly);
    QVERIFY2(row.end_reason && row.end_reason->find("window_silent") != std::string::npos,
             row.end_reason ? row.end_reason->c_str() : "no end reason");
}

// Before Start the page says whether real-time scheduling is in effect for this login and,
// if not, what to do; a session's row keeps what it got.
void SessionPageTests::theRealtimeNoticeSaysWhetherItIsInEffect() {
    auto* notice = find<QLabel>("sessionRealtimeNotice");
    QVERIFY(notice->isVisible());
    const QString text = notice->text();
    QVERIFY2(text.startsWith(QStringLiteral("Real-time scheduling is in effect")) ||
                 (text.startsWith(QStringLiteral("Real-time scheduling is NOT in effect")) &&
                  text.contains(QStringLiteral("To fix it"))),
             qPrintable(text));
    startSession();
    if (QTest::currentTestFailed()) return;
    std::int64_t id = 0;
    runToEnd(QStringLiteral("completed"), &id);
    if (QTest::currentTestFailed()) return;
    const db::SessionRecord row = db::SessionRepository(fixture_.database().connection()).get(id);
    const auto timing = nlohmann::json::parse(row.timing_json.value_or("{}"));
    QVERIFY2(timing.contains("realtime_scheduling") && timing.contains("memory_locked"),
             row.timing_json.value_or("").c_str());
    QCOMPARE(timing["realtime_scheduling"].get<bool>(),
             text.startsWith(QStringLiteral("Real-time scheduling is in effect")));
}

// Two held control loops in a row (80 ms each: warnings under the tolerant config) are one
// line of the event list with the count and the longest, not one line each.
// verifies: RC-43
void SessionPageTests::repeatedStallWarningsAreOneLine() {
    page_->setInjections({"stall:80@1", "stall:80@1.5"});
    startSession();
    if (QTest::currentTestFailed()) return;
    std::int64_t id = 0;
    runToEnd(QStringLiteral("completed"), &id);
    if (QTest::currentTestFailed()) return;
    auto* events = find<QListWidget>("sessionEventList");
    QStringList lines;
    for (int i = 0; i < events->count(); ++i) lines << events->item(i)->text();
    // The two held at 1 s and 1.5 s are one line; a loaded machine may add stalls of its
    // own elsewhere (seen: 61 ms at 1.78 s, with two builds running), in that line or others.
    const QStringList groups = lines.filter(
        QRegularExpression(QStringLiteral("^00:0[01]\\.[0-9]   .*stalls of the control loop")));
    QVERIFY2(groups.size() == 1, qPrintable(lines.join(QLatin1Char('\n'))));
    QVERIFY2(lines.filter(QStringLiteral("held for"))
                 .filter(QRegularExpression(QStringLiteral("^00:0[01]\\.[05]")))
                 .isEmpty(),
             qPrintable(lines.join(QLatin1Char('\n'))));
    const QRegularExpression group(QStringLiteral(
        "^00:0[01]\\.[0-9]   ([0-9]+) stalls of the control loop from 00:0[01]\\.[0-9] to "
        "[0-9:.]+, the longest ([0-9]+) ms: the computer was busy; close other programs"));
    const QRegularExpressionMatch m = group.match(groups.front());
    QVERIFY2(m.hasMatch(), qPrintable(groups.front()));
    QVERIFY(m.captured(1).toInt() >= 2);
    QVERIFY(m.captured(2).toInt() >= 80);
}

// A session with a pause and its resume, two stall warnings and an emergency stop: the event
// list and History's end reason read as a therapist speaks, in English and in French (from
// the stored codes); an older row, with its end as text only, is shown as stored.
// verifies: RC-43
void SessionPageTests::eventsAndEndReasonsInTheTherapistsWordsInEnglishAndFrench() {
    page_->setInjections({"stall:80@1", "stall:80@1.5"});
    startSession();
    if (QTest::currentTestFailed()) return;
    auto* events = find<QListWidget>("sessionEventList");
    const auto lines = [events] {
        QStringList out;
        for (int i = 0; i < events->count(); ++i) out << events->item(i)->text();
        return out;
    };
    const auto has = [&](const QString& text) { return !lines().filter(text).isEmpty(); };
    QTRY_VERIFY_WITH_TIMEOUT(has(QStringLiteral("stalls of the control loop")), kSessionTimeoutMs);
    auto* pause = find<QPushButton>("sessionPauseButton");
    QTest::mouseClick(pause, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("paused"),
                              kSessionTimeoutMs);
    QTest::mouseClick(pause, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    QTest::mouseClick(find<QPushButton>("sessionEmergencyStopButton"), Qt::LeftButton);
    std::int64_t id = 0;
    runToEnd(QStringLiteral("aborted"), &id);
    if (QTest::currentTestFailed()) return;
    const QStringList all = lines();
    const QString shown = all.join(QLatin1Char('\n'));
    int at = -1;
    for (const char* expected :
         {"Moving the arm to the start position", "Exercise started", "stalls of the control loop",
          "Paused", "Resumed", "Emergency stop", "Safe state: no current"}) {
        int found = -1;
        for (int i = at + 1; i < all.size() && found < 0; ++i) {
            if (all[i].contains(QLatin1String(expected))) found = i;
        }
        QVERIFY2(
            found > at,
            qPrintable(
                QStringLiteral("no \"%1\" in order in:\n%2").arg(QLatin1String(expected), shown)));
        at = found;
    }
    QVERIFY2(!shown.contains(QStringLiteral("->")), qPrintable(shown));

    // An older row: its end is English text, with no code.
    db::Connection& c = fixture_.database().connection();
    c.exec(
        "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, controller_kind, "
        "config_snapshot, backend, realtime, status, ended_at, end_reason) SELECT subject_id, "
        "exercise_name, '', controller_kind, '', backend, 1, 'aborted', ended_at, "
        "'overruns at t = 7.091 s: 14 consecutive cycle overruns' FROM session WHERE id = " +
        std::to_string(id));
    const std::int64_t old = c.lastInsertId();

    auto* history = fixture_.window().findChild<HistoryPage*>();
    QVERIFY(history != nullptr);
    fixture_.window().pages()->setCurrentWidget(history);
    const auto endReason = [&](std::int64_t session) {
        history->refresh();
        fixture_.settle();  // History reads through the database worker
        QAbstractItemModel* rows =
            history->findChild<QTableView*>(QStringLiteral("historyTable"))->model();
        for (int r = 0; r < rows->rowCount(); ++r) {
            if (rows->index(r, HistoryTableModel::Id).data().toLongLong() == session)
                return rows->index(r, HistoryTableModel::EndReason).data().toString();
        }
        return QStringLiteral("(no row %1)").arg(session);
    };
    const QRegularExpression english(
        QStringLiteral("^Emergency stop \\(at [0-9]{2}:[0-9]{2}\\.[0-9]\\): safe state$"));
    QVERIFY2(english.match(endReason(id)).hasMatch(), qPrintable(endReason(id)));
    QCOMPARE(endReason(old),
             QStringLiteral("overruns at t = 7.091 s: 14 consecutive cycle overruns"));

    QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
    const QRegularExpression french(
        QStringLiteral("^Arrêt d'urgence \\(à [0-9]{2}:[0-9]{2},[0-9]\\) : état sûr$"));
    const QString in_french = endReason(id);
    const QString old_in_french = endReason(old);
    installTranslation(*qApp, QStringLiteral("en"));
    QVERIFY2(french.match(in_french).hasMatch(), qPrintable(in_french));
    QCOMPARE(old_in_french,
             QStringLiteral("overruns at t = 7.091 s: 14 consecutive cycle overruns"));
}

// verifies: RC-11
void SessionPageTests::closingDuringASessionStopsItSmoothlyThenCloses() {
    startSession();
    if (QTest::currentTestFailed()) return;
    MainWindow& w = fixture_.window();
    QVERIFY(!w.close());  // it asks first
    QMessageBox* question = w.closeQuestion();
    QVERIFY(question != nullptr);
    QTRY_VERIFY(question->isVisible());
    QTest::mouseClick(question->findChild<QPushButton*>(QStringLiteral("stopAndCloseButton")),
                      Qt::LeftButton);
    // The smooth stop (the arm returned to rest), then the window goes. The application
    // stopped it, not the therapist: ended early, for closing.
    QTRY_VERIFY_WITH_TIMEOUT(!w.isVisible(), kSessionTimeoutMs);
    QVERIFY(!page_->sessionRunning());
    QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("ended_early"));
    QVERIFY2(page_->stateBar()->stateText().contains(QStringLiteral("closed during the session")),
             qPrintable(page_->stateBar()->stateText()));
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-session-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::SessionPageTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_session_page.moc"
