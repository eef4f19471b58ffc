#pragma once
// What comes before the window: on a database without an account, the first administrator;
// then the login. signedIn() once someone is logged in (AppContext::user), cancelled() when
// they quit instead. Dialogs are opened with open(), so tests can drive them.
#include <QObject>
#include <QPointer>

#include "ui/app/common/app_context.h"

namespace exo::ui {

class FirstAdminDialog;
class LoginDialog;

class SignInFlow : public QObject {
    Q_OBJECT
  public:
    explicit SignInFlow(AppContext& context, QObject* parent = nullptr);
    ~SignInFlow() override;

    void start();  // asks the database (through the worker) whether an account exists
    FirstAdminDialog* firstAdminDialog() const;  // while it is open
    LoginDialog* loginDialog() const;

  signals:
    void signedIn();
    void cancelled();

  private:
    void askFirstAdmin();
    void askLogin(const QString& user_name);

    AppContext& context_;
    QPointer<FirstAdminDialog> first_admin_;
    QPointer<LoginDialog> login_;
};

}  // namespace exo::ui
