#pragma once
// The Session page: choose subject, exercise, controller and backend, run the session
// through the session service on a worker (SessionWorker), follow it live (state bar,
// large readouts, events, plots fed from the LiveFeed at ~30 Hz), then its summary and
// note. The emergency stop is always visible and enabled; Escape / F12 (the window's keys)
// and the banner other pages show during a session (SessionBanner) trigger it too.
#include <functional>
#include <memory>
#include <optional>

#include <QString>
#include <QWidget>

#include "core/metrics/event_clock.h"
#include "core/runtime/session_types.h"
#include "services/session/stored_run.h"
#include "ui/app/common/app_context.h"
#include "ui/app/session/session_clock.h"
#include "ui/app/session/window_freeze.h"

class QLabel;
class QListWidget;
class QPushButton;
class QStackedWidget;
class QTimer;

namespace exo::ui {

class ImpedanceResultCard;
class RealtimeNotice;
class ServerNotice;
class SessionControls;
class SessionEventList;
class SessionPlots;
class SessionStateBar;
class SessionSummaryCard;
class SessionWorker;

class SessionPage : public QWidget {
    Q_OBJECT
  public:
    explicit SessionPage(AppContext& context, QWidget* parent = nullptr);
    ~SessionPage() override;

    bool sessionRunning() const;
    // Stops the session smoothly for closing the window (the application's own stop: the
    // session ends ended_early, Quit); `stopped` is called on the GUI thread once it ended.
    void stopThen(std::function<void()> stopped);
    void refresh();  // the pickers from the database
    // The run config file (RunRequest::config_path); empty: the built-in defaults.
    void setConfigPath(const QString& path) { config_path_ = path; }
    // --inject NAME@S (e.g. stall:30@5) for the sessions started here.
    void setInjections(std::vector<std::string> injections);
    // The loop's e-stop (the button, Esc, F12 and the lock screen's button all call it).
    void emergencyStop();
    // Why a session may not start now (the Device page's station check runs); empty: it may.
    void setStartBlocker(std::function<QString()> blocker) { start_blocker_ = std::move(blocker); }
    RealtimeNotice* realtimeNotice() const { return realtime_; }

    SessionStateBar* stateBar() const { return bar_; }
    SessionControls* controls() const { return controls_; }
    SessionPlots* plots() const { return plots_; }
    ImpedanceResultCard* impedanceCard() const { return impedance_card_; }

  signals:
    void sessionEnded();

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    void refreshOffer();
    void showWarmOffer();
    std::optional<services::StoredRun> resolveChoices(QString* error) const;
    void start();
    void togglePause();
    void tick();
    void onFinished();
    void onEvent(const TimedEvent& event);
    void showEnd();
    void saveNote(std::int64_t id, const QString& text);
    void backToControls();

    AppContext& context_;
    SessionStateBar* bar_ = nullptr;
    QLabel* readout_ = nullptr;
    QStackedWidget* left_ = nullptr;
    SessionControls* controls_ = nullptr;
    SessionSummaryCard* summary_ = nullptr;
    ImpedanceResultCard* impedance_card_ = nullptr;
    bool assessment_ = false;  // the session running (or last run) is an assessment
    QPushButton* estop_ = nullptr;
    SessionPlots* plots_ = nullptr;
    QListWidget* events_ = nullptr;
    std::unique_ptr<SessionEventList> event_lines_;
    QTimer* timer_ = nullptr;
    SessionWorker* worker_ = nullptr;
    std::function<void()> when_stopped_;
    SessionClock clock_;
    bool paused_ = false;
    bool refreshing_ = false;
    QString backend_;
    QString abort_reason_;
    QString config_path_;
    std::vector<WindowFreeze> freezes_;  // --inject window-freeze:MS@S
    std::function<QString()> start_blocker_;
    RealtimeNotice* realtime_ = nullptr;
    ServerNotice* server_notice_ = nullptr;  // shown while a clinic server is unreachable
};

}  // namespace exo::ui
