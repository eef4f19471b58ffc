#pragma once
// What covers the window when it locks (idle, or Lock pressed): an opaque overlay over the
// central area, not a modal dialog, so the event loop and a running session go on under it.
// It shows who locked it, the running session's state in plain words, the emergency stop
// (always enabled), and the form to unlock. It decides nothing: WindowAccess checks who may
// unlock and calls the session's e-stop.
#include <QString>
#include <QWidget>

class QLabel;
class QPushButton;

namespace exo::ui {

class LoginForm;

class LockScreen : public QWidget {
    Q_OBJECT
  public:
    // Covers `area` (it follows its size); hidden until lock().
    explicit LockScreen(QWidget* area);

    // `why`: who locked it, or that nobody is logged in; `user_name` prefills the form.
    void lock(const QString& why, const QString& user_name);
    void unlock();
    bool isLocked() const { return isVisible(); }
    // The session line: empty text when no session runs.
    void setSessionLine(const QString& state, const QString& times);

    LoginForm* form() const { return form_; }
    QPushButton* emergencyStopButton() const { return estop_; }
    QString sessionLine() const;

  signals:
    void emergencyStopRequested();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    // Tab stays on the lock screen: the widgets under it are not reachable.
    bool focusNextPrevChild(bool next) override;

  private:
    QLabel* title_ = nullptr;
    QLabel* who_ = nullptr;
    QLabel* session_ = nullptr;
    QPushButton* estop_ = nullptr;
    LoginForm* form_ = nullptr;
};

}  // namespace exo::ui
