// Qt Test tests of the accounts in the GUI: the first start, the login's answers, what a
// therapist may not do, the lock screen without a session, the Audit page and its chain.
// Real widgets found by objectName, a real database file, offscreen.
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>

#include "db/audit_actions.h"
#include "ui/app/accounts/accounts_dialog.h"
#include "ui/app/accounts/first_admin_dialog.h"
#include "ui/app/accounts/lock_screen.h"
#include "ui/app/accounts/login_dialog.h"
#include "ui/app/accounts/login_form.h"
#include "ui/app/accounts/sign_in_flow.h"
#include "ui/app/accounts/user_bar.h"
#include "ui/app/audit/audit_page.h"
#include "ui/app/audit/audit_table_model.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/main_window.h"
#include "ui/app/window/translation.h"
#include "ui/app/window/window_access.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

namespace {

template <typename T>
T* child(QWidget* parent, const char* name) {
    T* w = parent->findChild<T*>(QString::fromLatin1(name));
    if (w == nullptr) qFatal("no widget named %s", name);
    return w;
}

void fill(QWidget* parent, const char* name, const QString& text) {
    child<QLineEdit>(parent, name)->setText(text);  // keyClicks types ASCII only
}

bool anyMainWindow() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (qobject_cast<MainWindow*>(w) != nullptr) return true;
    return false;
}

// The audit rows' stored action names, newest first.
QStringList actions(AuditPage* page) {
    QStringList out;
    for (int r = 0; r < page->model()->rowCount(); ++r)
        out << page->model()->index(r, 0).data(AuditTableModel::ActionRole).toString();
    return out;
}

}  // namespace

class AccountTests : public QObject {
    Q_OBJECT
  private slots:
    void cleanup() {
        fixture_.tearDown();
        installTranslation(*qApp, QStringLiteral("en"));  // after a French check that failed
    }
    void firstStartAsksForTheAdministratorBeforeAnythingElse();
    void loginAnswersInPlainWordsAndLocksOut();
    void therapistSeesAdministratorActionsDisabledWithTheReason();
    void lockNeedsThePasswordAndAnotherTherapistMayLogInWhenIdle();
    void auditPageListsTheLoginAndTheChainVerifies();
    void administratorAddsResetsAndDisablesAnAccount();

  private:
    UiAppFixture fixture_;
};

// verifies: RC-36
void AccountTests::firstStartAsksForTheAdministratorBeforeAnythingElse() {
    fixture_.setUp(UiAppFixture::Start::NoAccount);
    SignInFlow flow(fixture_.context());
    QSignalSpy signed_in(&flow, &SignInFlow::signedIn);
    flow.start();
    QTRY_VERIFY(flow.firstAdminDialog() != nullptr && flow.firstAdminDialog()->isVisible());
    QVERIFY(!anyMainWindow());  // nothing else before it
    QVERIFY(flow.loginDialog() == nullptr);

    FirstAdminDialog* d = flow.firstAdminDialog();
    fill(d, "firstAdminUserEdit", QStringLiteral("amartin"));
    fill(d, "firstAdminDisplayEdit", QStringLiteral("Anna Martin"));
    fill(d, "firstAdminPasswordEdit", QStringLiteral("short"));
    // The policy's problem at the field, as it is typed.
    auto* problem = child<QLabel>(d, "firstAdminPasswordError");
    QVERIFY(problem->isVisible());
    QVERIFY2(problem->text().contains(QStringLiteral("at least 10 characters (it has 5)")),
             qPrintable(problem->text()));
    fill(d, "firstAdminPasswordEdit", QStringLiteral("amartin"));
    QVERIFY2(problem->text().contains(QStringLiteral("not be the user name")),
             qPrintable(problem->text()));
    fill(d, "firstAdminPasswordEdit", QStringLiteral("physio-2026-ok"));
    QVERIFY(!problem->isVisible());
    fill(d, "firstAdminRepeatEdit", QStringLiteral("physio-2026-no"));
    QTest::mouseClick(child<QPushButton>(d, "firstAdminCreateButton"), Qt::LeftButton);
    QVERIFY(child<QLabel>(d, "firstAdminRepeatError")->isVisible());
    QVERIFY(d->isVisible());
    fill(d, "firstAdminRepeatEdit", QStringLiteral("physio-2026-ok"));
    QTest::mouseClick(child<QPushButton>(d, "firstAdminCreateButton"), Qt::LeftButton);

    // Then the login, with the new name filled in.
    QTRY_VERIFY_WITH_TIMEOUT(flow.loginDialog() != nullptr && flow.loginDialog()->isVisible(),
                             10000);
    LoginForm* form = flow.loginDialog()->form();
    QCOMPARE(form->userName(), QStringLiteral("amartin"));
    QVERIFY(!anyMainWindow());
    QTest::keyClicks(form->passwordEdit(), QStringLiteral("physio-2026-ok"));
    QTest::mouseClick(form->button(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(signed_in.count(), 1, 10000);
    QVERIFY(fixture_.user().signedIn());
    QCOMPARE(fixture_.user().actor().user_name, std::string("amartin"));
    QCOMPARE(fixture_.user().who(), QStringLiteral("Anna Martin (administrator)"));
}

// verifies: RC-35 RC-43
void AccountTests::loginAnswersInPlainWordsAndLocksOut() {
    fixture_.setUp();
    fixture_.addTherapist("bnoel", "Bruno Noël");
    LoginDialog dialog(fixture_.context());
    dialog.open();
    LoginForm* form = dialog.form();
    const auto attempt = [&](const QString& name, const QString& password) {
        form->userEdit()->setText(name);
        form->passwordEdit()->setText(password);
        QTest::mouseClick(form->button(), Qt::LeftButton);
        // The answer comes from the database worker.
        if (!QTest::qWaitFor([&] { return form->button()->isEnabled(); }, 10000))
            return QStringLiteral("(no answer)");
        fixture_.settle();
        return form->message();
    };
    // A wrong password and an unknown name get the same answer: which one is not said.
    const QString wrong = attempt(QStringLiteral("bnoel"), QStringLiteral("not-the-password"));
    QVERIFY2(wrong.contains(QStringLiteral("user name or the password is not right")),
             qPrintable(wrong));
    QCOMPARE(attempt(QStringLiteral("nobody"), QStringLiteral("whatever-it-is")), wrong);
    QVERIFY(dialog.isVisible());
    QString answer;
    for (int i = 0; i < 5 && !answer.contains(QStringLiteral("locked")); ++i)
        answer = attempt(QStringLiteral("bnoel"), QStringLiteral("still-not-it"));
    QVERIFY2(answer.contains(QStringLiteral("locked for 5 more minutes, until")),
             qPrintable(answer));
    // Even the right password waits for the lock-out's end.
    QVERIFY(attempt(QStringLiteral("bnoel"), QString::fromLatin1(kTherapistPassword))
                .contains(QStringLiteral("more minute")));
    QVERIFY(dialog.isVisible());
}

// verifies: RC-36
void AccountTests::therapistSeesAdministratorActionsDisabledWithTheReason() {
    fixture_.setUp();
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    fixture_.addTherapist("bnoel", "Bruno Noël");
    fixture_.logIn("bnoel", kTherapistPassword);
    fixture_.reopenWindow();
    MainWindow& w = fixture_.window();
    QCOMPARE(w.access()->userBar()->text(), QStringLiteral("Logged in: Bruno Noël (therapist)"));
    w.subjectsPage()->selectSubject(QStringLiteral("P-0042"));
    fixture_.settle();
    QCOMPARE(w.subjectsPage()->currentSubjectCode(), QStringLiteral("P-0042"));
    auto* archive = fixture_.find<QPushButton>(QStringLiteral("archiveSubjectButton"));
    auto* edit = fixture_.find<QPushButton>(QStringLiteral("editSubjectButton"));
    QVERIFY(edit->isEnabled());  // what a therapist may do stays
    QVERIFY(!archive->isEnabled());
    QCOMPARE(archive->toolTip(), QStringLiteral("Needs the administrator role"));
    const int audit = w.pages()->indexOf(w.access()->auditPage());
    QVERIFY(audit >= 0);
    QVERIFY(!w.pages()->isTabVisible(audit));
    auto* accounts = fixture_.find<QPushButton>(QStringLiteral("userAccountsButton"));
    QVERIFY(!accounts->isEnabled());
    QCOMPARE(accounts->toolTip(), QStringLiteral("Needs the administrator role"));

    // The administrator sees both.
    fixture_.logIn(kAdminName, kAdminPassword);
    QVERIFY(archive->isEnabled());
    QVERIFY(archive->toolTip().isEmpty());
    QVERIFY(w.pages()->isTabVisible(audit));
    QVERIFY(accounts->isEnabled());
}

// verifies: RC-37
void AccountTests::lockNeedsThePasswordAndAnotherTherapistMayLogInWhenIdle() {
    fixture_.setUp();
    fixture_.addTherapist("bnoel", "Bruno Noël");
    MainWindow& w = fixture_.window();
    LockScreen* lock = w.access()->lockScreen();
    QVERIFY(!lock->isVisible());
    // The default idle time before the lock (the setting security/idle_lock_minutes).
    QCOMPARE(w.access()->idleTimeout(), std::chrono::milliseconds(std::chrono::minutes(15)));
    auto* lock_button = fixture_.find<QPushButton>(QStringLiteral("userLockButton"));
    QVERIFY(lock_button->isVisible() && lock_button->isEnabled());
    QTest::mouseClick(lock_button, Qt::LeftButton);
    QVERIFY(lock->isVisible());
    QCOMPARE(lock->geometry(), w.centralWidget()->rect());  // it covers the pages
    QVERIFY(!w.pages()->tabBar()->isEnabled());
    QCOMPARE(lock->form()->userName(), QString::fromLatin1(kAdminName));
    QCOMPARE(lock->sessionLine(), QStringLiteral("No session is running."));
    QVERIFY(lock->emergencyStopButton()->isVisible());
    QVERIFY(lock->emergencyStopButton()->isEnabled());

    lock->form()->passwordEdit()->setText(QStringLiteral("wrong-password"));
    QTest::mouseClick(lock->form()->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!lock->form()->message().isEmpty(), 10000);
    QVERIFY(lock->isVisible());

    // No session runs: another therapist may log in instead.
    lock->form()->userEdit()->setText(QStringLiteral("bnoel"));
    lock->form()->passwordEdit()->setText(QString::fromLatin1(kTherapistPassword));
    QTest::mouseClick(lock->form()->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!lock->isVisible(), 10000);
    QCOMPARE(fixture_.user().actor().user_name, std::string("bnoel"));
    QVERIFY(w.pages()->tabBar()->isEnabled());
    QCOMPARE(w.access()->userBar()->text(), QStringLiteral("Logged in: Bruno Noël (therapist)"));

    // Log out: the window is covered until someone logs in.
    QTest::mouseClick(fixture_.find<QPushButton>(QStringLiteral("userLogoutButton")),
                      Qt::LeftButton);
    QVERIFY(!fixture_.user().signedIn());
    QVERIFY(lock->isVisible());
    QCOMPARE(lock->form()->userName(), QString());
    // Nobody to unlock for: the button says what it does.
    QCOMPARE(lock->form()->button()->text(), QStringLiteral("Log in"));
    w.access()->lockScreen()->lock(QStringLiteral("Locked."), QStringLiteral("bnoel"));
    QCOMPARE(lock->form()->button()->text(), QStringLiteral("Unlock"));
}

// verifies: RC-34
void AccountTests::auditPageListsTheLoginAndTheChainVerifies() {
    fixture_.setUp();
    MainWindow& w = fixture_.window();
    w.access()->lock();
    LockScreen* lock = w.access()->lockScreen();
    lock->form()->passwordEdit()->setText(QString::fromLatin1(kAdminPassword));
    QTest::mouseClick(lock->form()->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!lock->isVisible(), 10000);
    fixture_.settle();

    AuditPage* page = w.access()->auditPage();
    QSignalSpy refreshed(page, &AuditPage::refreshed);
    w.pages()->setCurrentWidget(page);
    QTRY_VERIFY(refreshed.count() > 0);
    fixture_.settle();
    const QStringList seen = actions(page);
    QVERIFY2(seen.contains(QString::fromLatin1(db::audit_action::kLock)),
             qPrintable(seen.join(',')));
    QVERIFY(seen.contains(QString::fromLatin1(db::audit_action::kLogin)));
    QVERIFY(seen.contains(QString::fromLatin1(db::audit_action::kAccountCreate)));
    // In words, with the user.
    auto* table = child<QTableView>(page, "auditTable");
    const QModelIndex newest = table->model()->index(0, AuditTableModel::Action);
    QCOMPARE(newest.data().toString(), QStringLiteral("Logged in"));
    QCOMPARE(table->model()->index(0, AuditTableModel::User).data().toString(),
             QString::fromLatin1(kAdminName));

    // Filtered by another user: nothing.
    fill(page, "auditUserFilter", QStringLiteral("nobody"));
    refreshed.clear();
    page->refresh();
    QTRY_VERIFY(refreshed.count() > 0);
    QCOMPARE(page->model()->rowCount(), 0);

    QSignalSpy verified(page, &AuditPage::verified);
    QTest::mouseClick(child<QPushButton>(page, "auditVerifyButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(verified.count(), 1, 10000);
    QCOMPARE(verified.at(0).at(0).toBool(), true);
    const QString result = child<QLabel>(page, "auditVerifyResult")->text();
    QVERIFY2(result.startsWith(QStringLiteral("The audit trail is intact")), qPrintable(result));

    // Row 2 edited behind the application's back (its trigger dropped first): named.
    fixture_.database().connection().exec("DROP TRIGGER audit_append_only_update");
    fixture_.database().connection().exec("UPDATE audit SET user_name = 'someone' WHERE id = 2");
    verified.clear();
    QTest::mouseClick(child<QPushButton>(page, "auditVerifyButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(verified.count(), 1, 10000);
    QCOMPARE(verified.at(0).at(0).toBool(), false);
    const QString tampered = child<QLabel>(page, "auditVerifyResult")->text();
    QVERIFY2(tampered.contains(QStringLiteral("row 2 does not match")), qPrintable(tampered));
}

void AccountTests::administratorAddsResetsAndDisablesAnAccount() {
    fixture_.setUp();
    MainWindow& w = fixture_.window();
    QTest::mouseClick(fixture_.find<QPushButton>(QStringLiteral("userAccountsButton")),
                      Qt::LeftButton);
    AccountsDialog* d = w.access()->accountsDialog();
    QVERIFY(d != nullptr);
    QTRY_VERIFY(d->isVisible());
    auto* table = child<QTableWidget>(d, "accountsTable");
    QTRY_COMPARE(table->rowCount(), 1);  // the administrator
    QSignalSpy changed(d, &AccountsDialog::changed);
    fill(d, "accountUserEdit", QStringLiteral("bnoel"));
    fill(d, "accountDisplayEdit", QStringLiteral("Bruno Noël"));
    fill(d, "accountPasswordEdit", QStringLiteral("bnoel"));
    fill(d, "accountRepeatEdit", QStringLiteral("bnoel"));
    QTest::mouseClick(child<QPushButton>(d, "accountAddButton"), Qt::LeftButton);
    QVERIFY(child<QLabel>(d, "accountPasswordError")->isVisible());
    QCOMPARE(changed.count(), 0);  // refused at the field, nothing sent
    fill(d, "accountPasswordEdit", QStringLiteral("first-password-1"));
    fill(d, "accountRepeatEdit", QStringLiteral("first-password-1"));
    QTest::mouseClick(child<QPushButton>(d, "accountAddButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 1, 10000);
    QVERIFY2(changed.at(0).at(0).toBool(), qPrintable(child<QLabel>(d, "accountsMessage")->text()));
    QTRY_COMPARE(table->rowCount(), 2);
    int row = -1;
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0)->text() == QStringLiteral("bnoel")) row = r;
    QVERIFY(row >= 0);
    QCOMPARE(table->item(row, 2)->text(), QStringLiteral("therapist"));
    QCOMPARE(table->item(row, 3)->text(), QStringLiteral("active"));
    // The service's refusals in the dialog's words (from their codes), in French too.
    auto* message = child<QLabel>(d, "accountsMessage");
    QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
    fill(d, "accountPasswordEdit", QStringLiteral("first-password-1"));
    fill(d, "accountRepeatEdit", QStringLiteral("first-password-1"));
    QTest::mouseClick(child<QPushButton>(d, "accountAddButton"), Qt::LeftButton);  // again
    QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 2, 10000);
    QVERIFY(!changed.at(1).at(0).toBool());
    QCOMPARE(message->text(),
             QStringLiteral("Non effectué : Un compte nommé « bnoel » existe déjà : "
                            "choisissez un autre nom d'utilisateur."));
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0)->text() == QString::fromLatin1(kAdminName)) table->selectRow(r);
    QTest::mouseClick(child<QPushButton>(d, "accountDisableButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 3, 10000);
    QCOMPARE(message->text(),
             QStringLiteral("Non effectué : Vous ne pouvez pas désactiver votre propre compte : un "
                            "autre administrateur le peut."));
    installTranslation(*qApp, QStringLiteral("en"));

    // A new password for them, then disabled: they can no longer log in.
    table->selectRow(row);
    fill(d, "accountPasswordEdit", QStringLiteral("second-password-2"));
    fill(d, "accountRepeatEdit", QStringLiteral("second-password-2"));
    QTest::mouseClick(child<QPushButton>(d, "accountSetPasswordButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 4, 10000);
    QVERIFY(changed.at(3).at(0).toBool());
    fixture_.settle();  // the table read again
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0)->text() == QStringLiteral("bnoel")) table->selectRow(r);
    QTest::mouseClick(child<QPushButton>(d, "accountDisableButton"), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(changed.count(), 5, 10000);
    QVERIFY(changed.at(4).at(0).toBool());
    fixture_.settle();
    bool disabled = false;
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0)->text() == QStringLiteral("bnoel"))
            disabled = table->item(r, 3)->text() == QStringLiteral("disabled");
    QVERIFY(disabled);
    LoginDialog login(fixture_.context());
    login.open();
    login.form()->setUserName(QStringLiteral("bnoel"));
    login.form()->passwordEdit()->setText(QStringLiteral("second-password-2"));
    QTest::mouseClick(login.form()->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!login.form()->message().isEmpty(), 10000);
    QVERIFY2(login.form()->message().contains(QStringLiteral("disabled")),
             qPrintable(login.form()->message()));
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-account-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::AccountTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_accounts.moc"
