// Qt Test tests of the lock screen over a running session and of the session in the audit
// trail: real paced sessions on the simulator (seconds each), the real database file.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include "db/audit_actions.h"
#include "db/session_repository.h"
#include "ui/app/accounts/lock_screen.h"
#include "ui/app/accounts/login_form.h"
#include "ui/app/audit/audit_page.h"
#include "ui/app/audit/audit_table_model.h"
#include "ui/app/history/history_page.h"
#include "ui/app/session/session_banner.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/window/main_window.h"
#include "ui/app/window/translation.h"
#include "ui/app/window/window_access.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

// Real time on a loaded machine: generous, never a speed assertion.
constexpr int kSessionTimeoutMs = 60'000;

class SessionLockTests : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup() { fixture_.tearDown(); }
    void idleLockLeavesTheSessionRunningAndItsEmergencyStopWorks();
    void onlyTheRunningUserOrAnAdministratorUnlocksDuringASession();
    void aShortSessionsStartAndEndAreInTheAuditPage();
    void fromAnotherPageTheBannerAndTheKeysStopTheSession();

  private:
    void startSession();
    UiAppFixture fixture_;
    SessionPage* page_ = nullptr;
};

void SessionLockTests::init() {
    fixture_.setUp();
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    addFiveSecondExercise(fixture_.database(), fixture_.context().device_limits);
    page_ = fixture_.window().sessionPage();
    // These tests check the lock, not the machine's latency.
    page_->setConfigPath(tolerantTimingConfig(fixture_.dir()));
    fixture_.window().pages()->setCurrentWidget(page_);
    page_->refresh();
    for (const auto& [picker, text] : {std::pair{"sessionSubjectPicker", "P-0042"},
                                       std::pair{"sessionExercisePicker", "five-seconds"}}) {
        auto* box = page_->findChild<QComboBox*>(QString::fromLatin1(picker));
        QVERIFY(box != nullptr);
        box->setCurrentIndex(box->findText(QString::fromLatin1(text)));
    }
}

void SessionLockTests::startSession() {
    auto* start = page_->findChild<QPushButton*>(QStringLiteral("sessionStartButton"));
    QVERIFY(start != nullptr && start->isEnabled());
    QTest::mouseClick(start, Qt::LeftButton);
    QVERIFY(page_->sessionRunning());
}

// verifies: RC-37 RC-9
void SessionLockTests::idleLockLeavesTheSessionRunningAndItsEmergencyStopWorks() {
    WindowAccess* access = fixture_.window().access();
    // The user goes away from a running session: no input, and the window locks.
    access->setIdleTimeout(std::chrono::milliseconds(300));
    startSession();
    if (QTest::currentTestFailed()) return;
    LockScreen* lock = access->lockScreen();
    QTRY_VERIFY_WITH_TIMEOUT(lock->isVisible(), 10000);
    QVERIFY(page_->sessionRunning());  // the lock did not touch it
    QTRY_COMPARE_WITH_TIMEOUT(page_->stateBar()->stateKey(), QStringLiteral("running"),
                              kSessionTimeoutMs);
    QVERIFY(page_->sessionRunning());
    QTRY_VERIFY2(lock->sessionLine().contains(QStringLiteral("RUNNING")),
                 qPrintable(lock->sessionLine()));
    QPushButton* estop = lock->emergencyStopButton();
    QVERIFY(estop->isVisible() && estop->isEnabled());
    QTest::mouseClick(estop, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
    QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("aborted"));
    QVERIFY2(page_->stateBar()->stateText().contains(QStringLiteral("emergency stop"),
                                                     Qt::CaseInsensitive),
             qPrintable(page_->stateBar()->stateText()));
    QVERIFY(lock->isVisible());  // still locked: the stop did not open the window
    // and it says how the session ended.
    QTRY_VERIFY2(lock->sessionLine().contains(QStringLiteral("ABORTED")),
                 qPrintable(lock->sessionLine()));
    const auto sessions = db::SessionRepository(fixture_.database().connection()).list();
    QCOMPARE(sessions.size(), std::size_t{1});
    QCOMPARE(sessions.front().status, db::SessionStatus::Aborted);
}

// verifies: RC-37
void SessionLockTests::onlyTheRunningUserOrAnAdministratorUnlocksDuringASession() {
    fixture_.addTherapist("bnoel", "Bruno Noël");
    fixture_.addTherapist("cdupont", "Claire Dupont");
    fixture_.logIn("bnoel", kTherapistPassword);
    startSession();
    if (QTest::currentTestFailed()) return;
    WindowAccess* access = fixture_.window().access();
    access->lock();
    LockScreen* lock = access->lockScreen();
    QVERIFY(lock->isVisible());
    LoginForm* form = lock->form();
    const auto attempt = [&](const char* name, const char* password) {
        form->userEdit()->setText(QString::fromLatin1(name));
        form->passwordEdit()->setText(QString::fromLatin1(password));
        QTest::mouseClick(form->button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return form->button()->isEnabled(); }, 10000));
    };
    attempt("cdupont", kTherapistPassword);
    QVERIFY(lock->isVisible());
    QVERIFY2(form->message().contains(QStringLiteral("only Bruno Noël (therapist) or an "
                                                     "administrator")),
             qPrintable(form->message()));
    QCOMPARE(fixture_.user().actor().user_name, std::string("bnoel"));
    attempt(kAdminName, kAdminPassword);
    QTRY_VERIFY(!lock->isVisible());
    QCOMPARE(fixture_.user().actor().user_name, std::string(kAdminName));
    QVERIFY(page_->sessionRunning());
    page_->stopThen([] {});
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
}

// verifies: RC-34
void SessionLockTests::aShortSessionsStartAndEndAreInTheAuditPage() {
    startSession();
    if (QTest::currentTestFailed()) return;
    QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
    QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("completed"));
    fixture_.settle();
    AuditPage* audit = fixture_.window().access()->auditPage();
    QSignalSpy refreshed(audit, &AuditPage::refreshed);
    fixture_.window().pages()->setCurrentWidget(audit);
    QTRY_VERIFY(refreshed.count() > 0);
    fixture_.settle();
    const auto rows = db::SessionRepository(fixture_.database().connection()).list();
    QCOMPARE(rows.size(), std::size_t{1});
    const QString session = QStringLiteral("session #%1").arg(rows.front().id);
    QStringList found;
    for (int r = 0; r < audit->model()->rowCount(); ++r) {
        const QModelIndex object = audit->model()->index(r, AuditTableModel::Object);
        if (!object.data().toString().startsWith(session)) continue;
        found << object.data(AuditTableModel::ActionRole).toString();
        QCOMPARE(audit->model()->index(r, AuditTableModel::User).data().toString(),
                 QString::fromLatin1(kAdminName));
    }
    QVERIFY2(found.contains(QString::fromLatin1(db::audit_action::kSessionStart)),
             qPrintable(found.join(',')));
    QVERIFY2(found.contains(QString::fromLatin1(db::audit_action::kSessionEnd)),
             qPrintable(found.join(',')));
}

// The therapist looks at the History page while the session runs: the banner over the pages
// names the session's state and holds the emergency stop, and Escape still stops it.
// verifies: RC-9
void SessionLockTests::fromAnotherPageTheBannerAndTheKeysStopTheSession() {
    MainWindow& window = fixture_.window();
    SessionBanner* banner = window.sessionBanner();
    QVERIFY(!banner->isVisible());
    auto* estop = banner->findChild<QPushButton*>(QStringLiteral("bannerEmergencyStopButton"));
    QVERIFY(estop != nullptr);
    const auto runOnHistoryPage = [&] {
        startSession();
        if (QTest::currentTestFailed()) return;
        QVERIFY(!banner->isVisible());  // the Session page shows the session itself
        window.pages()->setCurrentWidget(window.historyPage());
        QTRY_VERIFY(banner->isVisible());
        QTRY_VERIFY2(banner->line().contains(QStringLiteral("RUNNING")) ||
                         banner->line().contains(QStringLiteral("MOVING TO THE START")),
                     qPrintable(banner->line()));
    };
    const auto expectAborted = [&] {
        QTRY_VERIFY_WITH_TIMEOUT(!page_->sessionRunning(), kSessionTimeoutMs);
        QCOMPARE(page_->stateBar()->stateKey(), QStringLiteral("aborted"));
        QTRY_VERIFY(!banner->isVisible());
    };

    runOnHistoryPage();
    if (QTest::currentTestFailed()) return;
    QVERIFY(estop->isEnabled());
    QTest::mouseClick(estop, Qt::LeftButton);
    expectAborted();

    window.pages()->setCurrentWidget(page_);
    page_->findChild<QPushButton*>(QStringLiteral("sessionNewButton"))->click();
    runOnHistoryPage();
    if (QTest::currentTestFailed()) return;
    QWidget* focused = QApplication::focusWidget() ? QApplication::focusWidget()
                                                   : static_cast<QWidget*>(window.historyPage());
    QTest::keyClick(focused, Qt::Key_Escape);
    expectAborted();
    const auto sessions = db::SessionRepository(fixture_.database().connection()).list();
    QCOMPARE(sessions.size(), std::size_t{2});
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-session-lock-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::SessionLockTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_session_lock.moc"
