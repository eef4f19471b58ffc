#pragma once
// Watches the whole application's input (keys, mouse, wheel, touch) and says when none has
// come for the idle time: the window then locks. A running session sends no input, so it
// never holds the lock off and is never touched by it.
#include <chrono>

#include <QObject>

class QTimer;

namespace exo::ui {

class IdleWatcher : public QObject {
    Q_OBJECT
  public:
    // Installs itself as an event filter on the application; starts counting at once.
    explicit IdleWatcher(std::chrono::milliseconds timeout, QObject* parent = nullptr);
    ~IdleWatcher() override;

    std::chrono::milliseconds timeout() const { return timeout_; }
    void setTimeout(std::chrono::milliseconds timeout);
    // Paused while the window is locked or nobody is logged in; resume() counts afresh.
    void pause();
    void resume();
    bool counting() const;

  signals:
    void idle();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    std::chrono::milliseconds timeout_;
    QTimer* timer_ = nullptr;
    bool paused_ = false;
};

}  // namespace exo::ui
