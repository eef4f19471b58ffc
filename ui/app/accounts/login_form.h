#pragma once
// The user name and password fields with their button and the answer under them: one form
// for the login dialog and the lock screen. It only asks; whoever owns it checks the
// password (off the GUI thread: Argon2id takes a noticeable time) and words the answer.
#include <QString>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;

namespace exo::ui {

class LoginForm : public QWidget {
    Q_OBJECT
  public:
    // `prefix` starts the children's objectNames (loginUserEdit, lockPasswordEdit, ...).
    LoginForm(const QString& prefix, const QString& button_text, QWidget* parent = nullptr);

    QString userName() const;
    void setUserName(const QString& name);
    // The answer under the fields, in red; empty hides it.
    void setMessage(const QString& text);
    QString message() const;
    // While the password is being checked: the fields and the button wait.
    void setBusy(bool busy);
    void clearPassword();
    void focusFirstEmpty();

    QLineEdit* userEdit() const { return user_; }
    QLineEdit* passwordEdit() const { return password_; }
    QPushButton* button() const { return button_; }

  signals:
    void submitted(const QString& user_name, const QString& password);

  private:
    void submit();

    QLineEdit* user_ = nullptr;
    QLineEdit* password_ = nullptr;
    QPushButton* button_ = nullptr;
    QLabel* message_ = nullptr;
};

}  // namespace exo::ui
