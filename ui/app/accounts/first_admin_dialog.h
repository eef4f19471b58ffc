#pragma once
// First start on a database without an account: the first administrator (user name, display
// name, the password twice), before anything else. The policy's problems are shown at the
// password field as they are typed; the account is created through the database worker.
#include <QDialog>
#include <QString>

#include "ui/app/common/app_context.h"

class QLabel;
class QLineEdit;
class QPushButton;

namespace exo::ui {

class FirstAdminDialog : public QDialog {
    Q_OBJECT
  public:
    explicit FirstAdminDialog(AppContext& context, QWidget* parent = nullptr);

    // Checks the fields, then creates the account; accepted once it is stored.
    void create();
    QString userName() const;

  private:
    void showPasswordProblems();
    bool check();

    AppContext& context_;
    QLineEdit* user_ = nullptr;
    QLineEdit* display_ = nullptr;
    QLineEdit* password_ = nullptr;
    QLineEdit* repeat_ = nullptr;
    QLabel* user_error_ = nullptr;
    QLabel* display_error_ = nullptr;
    QLabel* password_error_ = nullptr;
    QLabel* repeat_error_ = nullptr;
    QLabel* result_ = nullptr;
    QPushButton* create_ = nullptr;
};

}  // namespace exo::ui
