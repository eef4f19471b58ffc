#pragma once
// Runs one recorded session off the GUI thread: a std::thread calls
// services::runRecordedSession (the same code as `exorehab-cli session run`) on its own
// db::Database connection to the same file. The GUI follows it through control() and
// feed() and learns of its end from the queued signal finished(); it joins the thread
// only after that signal, so it never waits on a running session. While it runs the GUI
// thread beats it every 100 ms (SessionControl::beat): the loop stops the session smoothly
// when the window falls silent for safety.window_silence.
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include "db/audit_user.h"
#include "db/weights_choice.h"
#include "hal/hardware_backend.h"
#include "services/session/live_feed.h"
#include "services/session/session_control.h"
#include "services/session/stored_run.h"

class QTimer;

namespace exo::services {
struct RecordedReport;
}

namespace exo::ui {

struct SessionOutcome {
    bool started = false;  // false: it could not start (error says why)
    QString error;
    // Set when started; shared: the type stays out of Qt headers (see session_worker.cpp).
    std::shared_ptr<services::RecordedReport> report;
};

inline constexpr int kWindowBeatMs = 100;

class SessionWorker : public QObject {
    Q_OBJECT
  public:
    explicit SessionWorker(QObject* parent = nullptr);
    ~SessionWorker() override;  // stops a running session smoothly and waits for it

    // Starts the session; false (and nothing started) while another one runs.
    // `user`: who runs it (the session's row and its audit rows name them). `bench`: the
    // held backend it runs on (the emulated bench, homed on the Device page), or none: the
    // backend's own drives, opened for the session.
    bool start(const std::string& database_path, services::StoredRun stored,
               db::WeightsChoice weights, const std::string& backend, db::AuditUser user,
               std::shared_ptr<hal::HardwareBackend> bench = nullptr);
    // --inject NAME@S for every session this worker starts (tests of the timing faults).
    void setInjections(std::vector<std::string> injections) { injections_ = std::move(injections); }
    bool running() const { return thread_.joinable() && !outcome_; }
    bool outcomeReady() const { return outcome_.has_value(); }
    bool hasFeed() const { return feed_ != nullptr; }

    services::SessionControl& control() { return *control_; }
    services::LiveFeed& feed() { return *feed_; }
    // After finished(): what the session ended with.
    const SessionOutcome& outcome() const { return *outcome_; }

  signals:
    void finished();

  private:
    void deliver(std::shared_ptr<SessionOutcome> outcome);

    std::unique_ptr<services::SessionControl> control_;
    std::unique_ptr<services::LiveFeed> feed_;
    std::optional<SessionOutcome> outcome_;
    std::thread thread_;
    std::vector<std::string> injections_;
    QTimer* beat_ = nullptr;  // the window's beat, on the GUI thread
};

}  // namespace exo::ui
