#pragma once
// The Device page's homing (issue 26): "Home the device…" on the emulated CAN bench or the
// CAN interface, once per power-on of the drives, with no patient attached. The user's role
// is checked first (a therapist re-homes the commissioned drives; other drives need the
// administrator), then a question that nobody is in the device, then the homing off the GUI
// thread (services/device/device_homing.h, as `exorehab-cli device home`), its Stop always
// enabled while it runs; the record is kept with how the user confirmed ("dialog"). Refused
// while a session or the station check runs.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QString>
#include <QWidget>

#include "core/runtime/command_mailbox.h"
#include "services/accounts/actor.h"
#include "ui/app/common/app_context.h"
#include "ui/app/device/device_tasks.h"

class QComboBox;
class QLabel;
class QMessageBox;
class QPushButton;

namespace exo::ui {

class BackgroundTask;

class DeviceHomingPanel : public QWidget {
    Q_OBJECT
  public:
    explicit DeviceHomingPanel(AppContext& context, QWidget* parent = nullptr);
    ~DeviceHomingPanel() override;

    // Whether something else that must not overlap a homing runs now: its reason, or empty.
    void setBlocker(std::function<QString()> blocker) { blocker_ = std::move(blocker); }
    // --config FILE: the limits the move to rest runs under (as the sessions' own).
    void setConfigPath(const QString& path) { config_path_ = path.toStdString(); }

    void home();  // the button: role check, question, homing
    void stop();  // the Stop button: the homing ends at once, the drives to zero current
    bool homing() const;
    QString progressText() const;
    QMessageBox* question() const { return question_; }  // while asking (tests)

  signals:
    void homed(bool ok);  // after its record was kept (or could not be)

  private:
    void ask(const std::string& backend);
    void run(const std::string& backend);
    void onHomed(const std::string& backend, HomingOutcome outcome);
    void setBusy(bool busy);

    AppContext& context_;
    QComboBox* backend_ = nullptr;
    QPushButton* home_button_ = nullptr;
    QPushButton* stop_button_ = nullptr;
    QLabel* progress_ = nullptr;
    QMessageBox* question_ = nullptr;
    BackgroundTask* task_ = nullptr;
    std::shared_ptr<CommandMailbox> commands_;
    std::optional<accounts::Actor> actor_;  // who started the homing: its record names them
    std::function<QString()> blocker_;
    std::string config_path_;
};

}  // namespace exo::ui
