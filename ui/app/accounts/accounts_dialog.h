#pragma once
// Accounts (administrators): the station's accounts with their role and state (active,
// disabled, locked until), and below them adding one, setting a new password for the
// selected one, or disabling it. Every change goes through the database worker as the
// logged-in administrator (the service checks the role and writes the audit row).
#include <QDialog>

#include "ui/app/common/app_context.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace exo::ui {

class AccountsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit AccountsDialog(AppContext& context, QWidget* parent = nullptr);

    void refresh();
    void addAccount();
    void setPassword();
    void disableSelected();

  signals:
    void refreshed();
    void changed(bool ok);  // a change answered (the message says what happened)

  private:
    QString selectedUser() const;
    // The new password's problems (policy, repeat) at the field; true when none.
    bool checkPassword(const QString& user_name);
    void change(const QString& done_text, std::function<void(db::Connection&)> job);

    AppContext& context_;
    QTableWidget* table_ = nullptr;
    QLineEdit* user_ = nullptr;
    QLineEdit* display_ = nullptr;
    QComboBox* role_ = nullptr;
    QLineEdit* password_ = nullptr;
    QLineEdit* repeat_ = nullptr;
    QLabel* password_error_ = nullptr;
    QLabel* message_ = nullptr;
    QPushButton* add_ = nullptr;
    QPushButton* set_password_ = nullptr;
    QPushButton* disable_ = nullptr;
};

}  // namespace exo::ui
