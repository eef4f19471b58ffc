#include "ui/app/window/window_access.h"

#include <QCloseEvent>
#include <QMenuBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>

#include "ui/app/accounts/account_requests.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/accounts/accounts_dialog.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/accounts/idle_watcher.h"
#include "ui/app/accounts/lock_screen.h"
#include "ui/app/accounts/login_form.h"
#include "ui/app/accounts/role_gate.h"
#include "ui/app/accounts/user_bar.h"
#include "ui/app/audit/audit_page.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/window/app_settings.h"
#include "ui/app/window/main_window.h"

namespace exo::ui {
namespace {

std::chrono::milliseconds minutes(double m) {
    return std::chrono::milliseconds(static_cast<long long>(m * 60'000.0));
}

}  // namespace

WindowAccess::WindowAccess(MainWindow& window, AppContext& context)
    : QObject(&window), window_(window), context_(context) {
    bar_ = new UserBar(&window_);
    window_.statusBar()->addPermanentWidget(bar_);
    lock_ = new LockScreen(window_.centralWidget());
    audit_ = new AuditPage(context_, window_.pages());
    window_.pages()->addTab(audit_, tr("Audit"));
    idle_ = new IdleWatcher(minutes(AppSettings().idleLockMinutes()), this);
    session_line_ = new QTimer(this);
    session_line_->setInterval(250);

    connect(bar_, &UserBar::lockRequested, this, &WindowAccess::lock);
    connect(bar_, &UserBar::logoutRequested, this, &WindowAccess::logOut);
    connect(bar_, &UserBar::accountsRequested, this, &WindowAccess::openAccounts);
    connect(idle_, &IdleWatcher::idle, this, &WindowAccess::lock);
    connect(session_line_, &QTimer::timeout, this, &WindowAccess::showSessionLine);
    connect(lock_->form(), &LoginForm::submitted, this, &WindowAccess::tryUnlock);
    // The same session control as the Session page's button, Esc and F12.
    connect(lock_, &LockScreen::emergencyStopRequested, window_.sessionPage(),
            &SessionPage::emergencyStop);
    connect(&context_.user, &CurrentUser::changed, this, &WindowAccess::applyRole);
    // Not even by the remembered last page: the Audit page is for administrators.
    connect(window_.pages(), &QTabWidget::currentChanged, this, [this](int index) {
        if (window_.pages()->widget(index) == audit_ &&
            !context_.user.may(accounts::Permission::ViewAudit))
            window_.pages()->setCurrentIndex(0);
    });
    window_.installEventFilter(this);
    applyRole();
    if (!context_.user.signedIn()) cover(tr("Nobody is logged in. Log in to go on."));
}

WindowAccess::~WindowAccess() = default;

void WindowAccess::setIdleTimeout(std::chrono::milliseconds timeout) { idle_->setTimeout(timeout); }
std::chrono::milliseconds WindowAccess::idleTimeout() const { return idle_->timeout(); }
bool WindowAccess::locked() const { return lock_->isLocked(); }

AccountsDialog* WindowAccess::accountsDialog() const { return accounts_; }

void WindowAccess::openAccounts() {
    if (!context_.user.may(accounts::Permission::ManageAccounts)) return;
    if (accounts_ == nullptr) {
        accounts_ = new AccountsDialog(context_, &window_);
        accounts_->setAttribute(Qt::WA_DeleteOnClose);
    }
    accounts_->open();
}

void WindowAccess::lock() {
    if (!context_.user.signedIn() || locked()) return;
    requestLockRecord(context_, context_.user.actor());
    cover(tr("Locked by %1.").arg(context_.user.who()));
}

void WindowAccess::logOut() {
    if (!context_.user.signedIn()) return;
    if (window_.sessionPage()->sessionRunning()) {
        window_.statusBar()->showMessage(
            tr("A session is running: stop it before logging out, or lock the window."), 10000);
        return;
    }
    requestLogout(context_, context_.user.actor());
    context_.user.signOut();
    cover(tr("Nobody is logged in. Log in to go on."));
}

void WindowAccess::cover(const QString& why) {
    locked_user_ = context_.user.signedIn()
                       ? QString::fromStdString(context_.user.actor().user_name)
                       : QString();
    idle_->pause();
    // A running session stays in front, under the cover: Esc and F12 reach its e-stop.
    if (window_.sessionPage()->sessionRunning())
        window_.pages()->setCurrentWidget(window_.sessionPage());
    blockPages(true);
    bar_->setEnabled(false);  // Lock and Log out wait behind the lock too
    lock_->lock(why, locked_user_);
    showSessionLine();
    session_line_->start();
}

void WindowAccess::uncover() {
    session_line_->stop();
    lock_->unlock();
    blockPages(false);
    bar_->setEnabled(true);
    idle_->resume();
}

void WindowAccess::blockPages(bool blocked) {
    // Covered is not enough: the keyboard and the menu's shortcuts must not reach them.
    window_.menuBar()->setEnabled(!blocked);
    window_.pages()->tabBar()->setEnabled(!blocked);
    for (int i = 0; i < window_.pages()->count(); ++i) {
        QWidget* page = window_.pages()->widget(i);
        // The Session page stays enabled (its Esc / F12 shortcuts); its controls do not.
        if (page != window_.sessionPage()) page->setEnabled(!blocked);
    }
    if (auto* controls =
            window_.sessionPage()->findChild<QWidget*>(QStringLiteral("sessionLeftColumn")))
        controls->setEnabled(!blocked);
}

void WindowAccess::showSessionLine() {
    // Running, or how the last one ended (an e-stop pressed here shows its result).
    SessionPage* page = window_.sessionPage();
    const bool shown =
        page->sessionRunning() || page->stateBar()->stateKey() != QLatin1String("idle");
    if (shown)
        lock_->setSessionLine(page->stateBar()->stateText(), page->stateBar()->timesShown());
    else
        lock_->setSessionLine(QString(), QString());
}

void WindowAccess::tryUnlock(const QString& user_name, const QString& password) {
    lock_->form()->setBusy(true);
    lock_->form()->setMessage(QString());
    requestLogin(context_, this, user_name, password, [this](DbResult<accounts::LoginResult> r) {
        lock_->form()->setBusy(false);
        lock_->form()->clearPassword();
        if (!r.ok()) {
            lock_->form()->setMessage(tr("The login could not be checked: %1").arg(r.error));
            return;
        }
        if (!r.value->ok()) {
            lock_->form()->setMessage(AccountText::login(*r.value));
            return;
        }
        const accounts::Actor& actor = *r.value->actor;
        const bool same = QString::fromStdString(actor.user_name) == locked_user_;
        const bool admin = actor.role == accounts::Role::Admin;
        if (!same && !admin && !locked_user_.isEmpty() && window_.sessionPage()->sessionRunning()) {
            // The running session's therapist stays responsible for it.
            requestLogout(context_, actor);
            lock_->form()->setMessage(
                tr("A session is running: only %1 or an administrator can unlock now.")
                    .arg(context_.user.who()));
            return;
        }
        accept(actor);
    });
}

void WindowAccess::accept(const accounts::Actor& actor) {
    const bool same = context_.user.signedIn() && context_.user.actor().user_id == actor.user_id;
    if (context_.user.signedIn() && !same) requestLogout(context_, context_.user.actor());
    if (!same) context_.user.signIn(actor);
    uncover();
}

void WindowAccess::applyRole() {
    bar_->setWho(context_.user.who());
    gateByRole(bar_->accountsButton(), context_.user, accounts::Permission::ManageAccounts);
    if (accounts_ && !context_.user.may(accounts::Permission::ManageAccounts)) accounts_->close();
    const int audit = window_.pages()->indexOf(audit_);
    const bool may_audit = context_.user.may(accounts::Permission::ViewAudit);
    window_.pages()->setTabVisible(audit, may_audit);
    if (!may_audit && window_.pages()->currentIndex() == audit) window_.pages()->setCurrentIndex(0);
}

bool WindowAccess::eventFilter(QObject* watched, QEvent* event) {
    // Closing would stop a running session: not from a locked window.
    if (watched == &window_ && event->type() == QEvent::Close && locked() &&
        window_.sessionPage()->sessionRunning()) {
        event->ignore();
        lock_->form()->setMessage(tr("Unlock first to close ExoRehab."));
        return true;
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace exo::ui
