#pragma once
// Who is logged in, always in view at the right of the status bar, with Lock and Log out,
// and Accounts... (administrators; WindowAccess gates it by role).
#include <QString>
#include <QWidget>

class QLabel;
class QPushButton;

namespace exo::ui {

class UserBar : public QWidget {
    Q_OBJECT
  public:
    explicit UserBar(QWidget* parent = nullptr);

    // `who`: "Anna Martin (therapist)"; empty: nobody (the buttons wait).
    void setWho(const QString& who);
    QString text() const;
    QPushButton* accountsButton() const { return accounts_; }

  signals:
    void lockRequested();
    void logoutRequested();
    void accountsRequested();

  private:
    QLabel* who_ = nullptr;
    QPushButton* lock_ = nullptr;
    QPushButton* logout_ = nullptr;
    QPushButton* accounts_ = nullptr;
};

}  // namespace exo::ui
