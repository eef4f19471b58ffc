#pragma once
// Device: the station's device and the station itself, before the patient. The last
// commissioning record of this station (services/device, db/commissioning_repository.h: its
// date, the drives' serial numbers, what it found) and the homing that makes a new one, with
// no patient attached (DeviceHomingPanel, as `exorehab-cli device home`). The station check
// (services/station, issue 27): its last result with its date, and "Check the station", a
// 10 s bare loop off the GUI thread with, on a CAN backend, the interface and the drives'
// presence (read-only). The application runs it at login, before any session; a session does
// not start while either runs (busyReason()), and neither starts during a session.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QString>
#include <QWidget>

#include "db/commissioning_repository.h"
#include "services/station/station_check.h"
#include "services/station/station_check_record.h"
#include "ui/app/common/app_context.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace exo::ui {

class BackgroundTask;
class DeviceHomingPanel;

class DevicePage : public QWidget {
    Q_OBJECT
  public:
    explicit DevicePage(AppContext& context, QWidget* parent = nullptr);
    ~DevicePage() override;

    // --inject stall:MS@S for the station checks started here (tests); throws
    // std::invalid_argument for a malformed one.
    void setCheckInjection(const std::string& text);
    // --config FILE for the station check and the homing.
    void setConfigPath(const QString& path);
    // Seconds of the check's bare loop (tests shorten it); 10 by default.
    void setCheckSeconds(double seconds) { check_seconds_ = seconds; }
    // Whether a session runs now (the Session page's): the check then waits for its end.
    void setSessionRunning(std::function<bool()> running) { session_running_ = std::move(running); }

    void refresh();       // the records from the database
    void checkStation();  // the button; at login the application calls it too
    bool checking() const;
    bool homing() const;
    DeviceHomingPanel* homingPanel() const { return homing_; }
    // Why a session may not start now (empty: it may).
    QString busyReason() const;

    // What it shows, for tests.
    QString recordText() const;
    QString checkText() const;

  signals:
    void stationChecked(bool ok);
    void deviceHomed(bool ok);  // a homing ended and its record was kept (or refused)
    void recordsShown();

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    struct Records {
        std::optional<db::CommissioningRow> commissioning;
        std::optional<services::StoredStationCheck> check;
    };
    void onChecked(const std::optional<services::StationCheckResult>& result, const QString& error);
    void showRecords(const Records& records);

    AppContext& context_;
    QLabel* station_ = nullptr;
    QLabel* record_ = nullptr;
    DeviceHomingPanel* homing_ = nullptr;
    QComboBox* backend_ = nullptr;
    QLabel* check_ = nullptr;
    QPushButton* check_button_ = nullptr;
    QLabel* check_progress_ = nullptr;
    BackgroundTask* task_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancel_;
    services::StationCheckOptions injection_;  // stall_at_s / stall_hold_s only
    QString config_path_;
    std::function<bool()> session_running_;
    double check_seconds_ = services::kStationCheckSeconds;
};

}  // namespace exo::ui
