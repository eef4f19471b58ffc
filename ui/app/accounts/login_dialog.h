#pragma once
// The login before the window opens: user name and password, checked through the database
// worker; the answer (wrong password, locked until 14:05, disabled) in plain words. On
// success the user is logged in (AppContext::user) and the dialog is accepted.
#include <QDialog>

#include "ui/app/common/app_context.h"

namespace exo::ui {

class LoginForm;

class LoginDialog : public QDialog {
    Q_OBJECT
  public:
    explicit LoginDialog(AppContext& context, QWidget* parent = nullptr);

    LoginForm* form() const { return form_; }

  private:
    void tryLogin(const QString& user_name, const QString& password);

    AppContext& context_;
    LoginForm* form_ = nullptr;
};

}  // namespace exo::ui
