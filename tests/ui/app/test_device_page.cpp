// Qt Test tests of the Device page's homing (issue 26): the emulated CAN bench stays powered
// while the application runs, so it is homed once there, with nobody in it, and the sessions
// after run on it. Real paced homings and sessions (tens of seconds each): its own executable.
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include "ui/app/device/device_homing_panel.h"
#include "ui/app/device/device_page.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_state_bar.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

// Real time on a loaded machine: generous, never a speed assertion.
constexpr int kHomingTimeoutMs = 180'000;
constexpr int kSessionTimeoutMs = 120'000;

class DevicePageTests : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup() { fixture_.tearDown(); }
    void anEmulatedSessionIsRefusedUntilTheBenchIsHomed();
    void homingAsksFirstAndCancelMovesNothing();
    void homingIsRefusedWhileASessionRuns();
    void aTherapistMayNotCommissionAStationFirst();
    void theBenchHomedOnceRunsSessionsWithoutHomingAgain();
    void aStopDuringTheHomingLeavesTheBenchNotHomed();

  private:
    template <typename T>
    T* find(const char* name) {
        T* w = fixture_.window().findChild<T*>(QString::fromLatin1(name));
        if (w == nullptr) qFatal("no widget named %s", name);
        return w;
    }
    void choose(const char* picker, const QString& text);
    // Clicks "Home the device…" for the emulated bench; returns once the question shows.
    void askToHome();
    void answer(const char* button);
    int commissioningRows(const char* where = "1");
    // Starts a session of P-0042 on the 5 s exercise with `backend`; false: refused.
    bool startSession(const QString& backend);

    UiAppFixture fixture_;
    DevicePage* device_ = nullptr;
    SessionPage* session_ = nullptr;
};

void DevicePageTests::init() {
    fixture_.setUp();
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    addFiveSecondExercise(fixture_.database(), fixture_.context().device_limits);
    device_ = fixture_.window().findChild<DevicePage*>();
    QVERIFY(device_ != nullptr);
    session_ = fixture_.window().sessionPage();
    // The drives watch the master within 50 ms: a control gap allowed below that (35 ms).
    const QString config = fixture_.dir() + QStringLiteral("/can-timing.yaml");
    QFile out(config);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(
        "safety:\n  stall_warning: 0.02\n  max_control_gap: 0.035\n"
        "  max_missed_share: 0.9\n  watchdog_timeout: 5.0\n");
    out.close();
    session_->setConfigPath(config);
    device_->setConfigPath(config);  // the homing's move to rest too
    session_->refresh();
    choose("sessionSubjectPicker", QStringLiteral("P-0042"));
    choose("sessionExercisePicker", QStringLiteral("five-seconds"));
    fixture_.window().pages()->setCurrentWidget(device_);
}

void DevicePageTests::choose(const char* picker, const QString& text) {
    auto* box = find<QComboBox>(picker);
    QTRY_VERIFY2(box->findText(text) >= 0,
                 qPrintable(QStringLiteral("%1 has no item %2").arg(picker, text)));
    box->setCurrentIndex(box->findText(text));
}

void DevicePageTests::askToHome() {
    choose("deviceHomeBackend", QStringLiteral("Emulated CAN bench"));
    QTest::mouseClick(find<QPushButton>("deviceHomeButton"), Qt::LeftButton);
    // The role is checked on the database worker first, then the question.
    QTRY_VERIFY2(device_->homingPanel()->question() != nullptr,
                 qPrintable(device_->homingPanel()->progressText()));
    QTRY_VERIFY(device_->homingPanel()->question()->isVisible());
    QVERIFY(!device_->homing());  // nothing moves before the answer
}

void DevicePageTests::answer(const char* button) {
    QMessageBox* question = device_->homingPanel()->question();
    QVERIFY(question != nullptr);
    auto* b = question->findChild<QPushButton*>(QString::fromLatin1(button));
    QVERIFY(b != nullptr);
    QTest::mouseClick(b, Qt::LeftButton);
    QTRY_VERIFY(device_->homingPanel()->question() == nullptr);
}

int DevicePageTests::commissioningRows(const char* where) {
    fixture_.settle();
    return static_cast<int>(fixture_.database().connection().queryInt(
        std::string("SELECT count(*) FROM commissioning WHERE ") + where));
}

bool DevicePageTests::startSession(const QString& backend) {
    fixture_.window().pages()->setCurrentWidget(session_);
    choose("sessionBackendPicker", backend);
    QTest::mouseClick(find<QPushButton>("sessionStartButton"), Qt::LeftButton);
    return session_->sessionRunning();
}

// Before: an Emulated CAN session homed the bench inside each session (its drives powered up
// with it). Now the bench is powered with the application and a session on it waits for its
// homing on the Device page, saying so.
// verifies: RC-45
void DevicePageTests::anEmulatedSessionIsRefusedUntilTheBenchIsHomed() {
    QVERIFY(!startSession(QStringLiteral("Emulated CAN")));
    const QString reason = find<QLabel>("sessionStartReason")->text();
    QVERIFY2(reason.contains(QStringLiteral("has not been homed")) &&
                 reason.contains(QStringLiteral("Device page")),
             qPrintable(reason));
    QVERIFY(!fixture_.context().bench->poweredUp() || !fixture_.context().bench->homed());
}

// verifies: RC-63
void DevicePageTests::homingAsksFirstAndCancelMovesNothing() {
    askToHome();
    if (QTest::currentTestFailed()) return;
    QMessageBox* question = device_->homingPanel()->question();
    QVERIFY(question->text().contains(QStringLiteral("no patient attached")));
    // Enter answers Cancel: the default never moves a device with someone in it.
    QCOMPARE(question->defaultButton()->objectName(), QStringLiteral("deviceCancelHomingButton"));
    answer("deviceCancelHomingButton");
    QVERIFY(!device_->homing());
    QVERIFY(device_->homingPanel()->progressText().contains(QStringLiteral("nothing moved")));
    QCOMPARE(commissioningRows(), 0);
    QVERIFY(!fixture_.context().bench->homed());
}

// verifies: RC-63
void DevicePageTests::homingIsRefusedWhileASessionRuns() {
    QVERIFY(startSession(QStringLiteral("Simulator")));
    fixture_.window().pages()->setCurrentWidget(device_);
    QTest::mouseClick(find<QPushButton>("deviceHomeButton"), Qt::LeftButton);
    QVERIFY(device_->homingPanel()->question() == nullptr);
    QVERIFY(!device_->homing());
    QVERIFY2(device_->homingPanel()->progressText().contains(QStringLiteral("session is running")),
             qPrintable(device_->homingPanel()->progressText()));
    session_->stopThen([] {});
    QTRY_VERIFY_WITH_TIMEOUT(!session_->sessionRunning(), kSessionTimeoutMs);
    QCOMPARE(commissioningRows(), 0);
}

// The first commissioning decides which drives a station accepts: the administrator's.
void DevicePageTests::aTherapistMayNotCommissionAStationFirst() {
    fixture_.addTherapist("bnoel", "Bruno Noël");
    fixture_.logIn("bnoel", kTherapistPassword);
    QTest::mouseClick(find<QPushButton>("deviceHomeButton"), Qt::LeftButton);
    QTRY_VERIFY(device_->homingPanel()->progressText().startsWith(QStringLiteral("Not homed")));
    QVERIFY2(device_->homingPanel()->progressText().contains(QStringLiteral("administrator")),
             qPrintable(device_->homingPanel()->progressText()));
    QVERIFY(device_->homingPanel()->question() == nullptr);
    QCOMPARE(commissioningRows(), 0);
}

// verifies: RC-45 RC-63
void DevicePageTests::theBenchHomedOnceRunsSessionsWithoutHomingAgain() {
    QSignalSpy homed(device_, &DevicePage::deviceHomed);
    askToHome();
    if (QTest::currentTestFailed()) return;
    answer("deviceConfirmEmptyButton");
    QVERIFY(device_->homing());
    // Meanwhile the Stop stays reachable and no session starts.
    QVERIFY(find<QPushButton>("deviceHomeStopButton")->isEnabled());
    QVERIFY(!find<QPushButton>("deviceHomeButton")->isEnabled());
    QVERIFY(!device_->busyReason().isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(homed.count() == 1, kHomingTimeoutMs);
    QVERIFY2(homed.at(0).at(0).toBool(), qPrintable(device_->homingPanel()->progressText()));
    QVERIFY(fixture_.context().bench->homed());
    QCOMPARE(commissioningRows("ok = 1 AND backend = 'can-emulated' AND "
                               "no_patient_confirmed = 'dialog'"),
             1);
    QTRY_VERIFY(device_->recordText().contains(QStringLiteral("in the application's dialog")));

    // The station check asks the same bench's drives, and leaves them homed.
    QSignalSpy checked(device_, &DevicePage::stationChecked);
    device_->setCheckSeconds(0.5);
    choose("deviceCheckBackend", QStringLiteral("Emulated CAN bench"));
    device_->checkStation();
    QTRY_VERIFY_WITH_TIMEOUT(checked.count() == 1, kSessionTimeoutMs);
    QTRY_VERIFY2(device_->checkText().contains(QStringLiteral("the emulated CAN bench")),
                 qPrintable(device_->checkText()));

    // Two sessions on the same bench, homed once: each ends as a session ends on a loaded
    // machine (completed, or ended early smoothly), never refused as not homed.
    for (int n = 1; n <= 2; ++n) {
        QVERIFY2(startSession(QStringLiteral("Emulated CAN")),
                 qPrintable(find<QLabel>("sessionStartReason")->text()));
        QTRY_VERIFY_WITH_TIMEOUT(!session_->sessionRunning(), kSessionTimeoutMs);
        const QString state = session_->stateBar()->stateKey();
        QVERIFY2(state == QStringLiteral("completed") || state == QStringLiteral("ended_early"),
                 qPrintable(session_->stateBar()->stateText() + QStringLiteral(": ") +
                            find<QLabel>("sessionSummaryBody")->text()));
    }
    fixture_.settle();
    QCOMPARE(fixture_.database().connection().queryInt(
                 "SELECT count(*) FROM session WHERE backend = 'can-emulated' AND status IN "
                 "('completed', 'ended_early')"),
             2);
    QCOMPARE(commissioningRows(), 1);  // homed once
}

// verifies: RC-63
void DevicePageTests::aStopDuringTheHomingLeavesTheBenchNotHomed() {
    QSignalSpy homed(device_, &DevicePage::deviceHomed);
    askToHome();
    if (QTest::currentTestFailed()) return;
    answer("deviceConfirmEmptyButton");
    QVERIFY(device_->homing());
    QTest::qWait(500);
    QTest::mouseClick(find<QPushButton>("deviceHomeStopButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(homed.count() == 1, kHomingTimeoutMs);
    QVERIFY(!homed.at(0).at(0).toBool());
    QVERIFY2(device_->homingPanel()->progressText().startsWith(QStringLiteral("NOT homed")),
             qPrintable(device_->homingPanel()->progressText()));
    QVERIFY(!fixture_.context().bench->homed());
    QCOMPARE(commissioningRows("ok = 0"), 1);  // the stopped homing is on record too
    QVERIFY(!startSession(QStringLiteral("Emulated CAN")));
}

}  // namespace exo::ui::test

QTEST_MAIN(exo::ui::test::DevicePageTests)
#include "test_device_page.moc"
