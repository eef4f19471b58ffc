#pragma once
// Who may use the window: the logged-in user in the status bar with Lock and Log out, the
// lock screen over the pages after the idle time (or on Lock), unlocking, logging out and
// in, the Audit page for administrators. A running session is never touched: the lock only
// covers the window, the session's state stays in view on it and its emergency stop works
// there. Unlock takes the locked user's password or an administrator's; another therapist
// may log in instead only while no session runs.
#include <chrono>

#include <QObject>
#include <QPointer>
#include <QString>
#include <QWidget>

#include "services/accounts/actor.h"
#include "ui/app/common/app_context.h"

class QTimer;

namespace exo::ui {

class AccountsDialog;
class AuditPage;
class IdleWatcher;
class LockScreen;
class MainWindow;
class UserBar;

class WindowAccess : public QObject {
    Q_OBJECT
  public:
    WindowAccess(MainWindow& window, AppContext& context);
    ~WindowAccess() override;

    void setIdleTimeout(std::chrono::milliseconds timeout);
    std::chrono::milliseconds idleTimeout() const;
    // Covers the window (idle, Lock); records the lock. Nothing when nobody is logged in.
    void lock();
    // Refused while a session runs (the status bar says so); else covers the window with
    // the login.
    void logOut();
    bool locked() const;

    LockScreen* lockScreen() const { return lock_; }
    UserBar* userBar() const { return bar_; }
    AuditPage* auditPage() const { return audit_; }
    // The open Accounts dialog, if any (administrators open it from the user bar).
    AccountsDialog* accountsDialog() const;
    void openAccounts();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void cover(const QString& why);
    void uncover();
    void tryUnlock(const QString& user_name, const QString& password);
    void accept(const accounts::Actor& actor);
    void applyRole();
    void showSessionLine();
    void blockPages(bool blocked);

    MainWindow& window_;
    AppContext& context_;
    UserBar* bar_ = nullptr;
    LockScreen* lock_ = nullptr;
    IdleWatcher* idle_ = nullptr;
    AuditPage* audit_ = nullptr;
    QTimer* session_line_ = nullptr;
    QPointer<AccountsDialog> accounts_;
    QString locked_user_;  // whose lock it is; empty: logged out
};

}  // namespace exo::ui
