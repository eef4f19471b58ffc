#include "ui/app/device/device_homing_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

#include "db/station_name.h"
#include "services/records/device_records.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/background_task.h"
#include "ui/app/common/database_worker.h"

namespace exo::ui {
namespace {

constexpr const char* kEmulatedBench = "can-emulated";

QString outcomeWords(const services::CommissioningRecord& r) {
    if (r.ok)
        return DeviceHomingPanel::tr("Homed: the arm is at its rest posture, sessions may start.");
    return DeviceHomingPanel::tr(
               "NOT homed: %1. Nothing else moves: sessions on these drives "
               "are refused until a homing succeeds.")
        .arg(QString::fromStdString(r.outcome));
}

}  // namespace

DeviceHomingPanel::DeviceHomingPanel(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context), task_(new BackgroundTask(this)) {
    setObjectName(QStringLiteral("deviceHomingPanel"));
    auto* intro = new QLabel(
        tr("After each power-on of the drives, with no patient attached: each joint moves "
           "to its limit switch to find its zero, then the arm to its rest posture. The "
           "emulated bench powers up when ExoRehab starts."),
        this);
    intro->setWordWrap(true);
    intro->setStyleSheet(QStringLiteral("color: #555;"));
    backend_ = new QComboBox(this);
    backend_->setObjectName(QStringLiteral("deviceHomeBackend"));
    backend_->addItem(tr("Emulated CAN bench"), QString::fromLatin1(kEmulatedBench));
    backend_->addItem(tr("CAN interface can0"), QStringLiteral("can:can0"));
    home_button_ = new QPushButton(tr("Home the device…"), this);
    home_button_->setObjectName(QStringLiteral("deviceHomeButton"));
    stop_button_ = new QPushButton(tr("Stop the homing"), this);
    stop_button_->setObjectName(QStringLiteral("deviceHomeStopButton"));
    stop_button_->setEnabled(false);
    progress_ = new QLabel(this);
    progress_->setObjectName(QStringLiteral("deviceHomeProgress"));
    progress_->setWordWrap(true);
    progress_->setTextFormat(Qt::PlainText);
    progress_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Home:"), this));
    row->addWidget(backend_);
    row->addWidget(home_button_);
    row->addWidget(stop_button_);
    row->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(intro);
    layout->addLayout(row);
    layout->addWidget(progress_);
    connect(home_button_, &QPushButton::clicked, this, &DeviceHomingPanel::home);
    connect(stop_button_, &QPushButton::clicked, this, &DeviceHomingPanel::stop);
}

// The task's own stop (an emergency stop) ends a running homing, then it is waited for.
DeviceHomingPanel::~DeviceHomingPanel() = default;

bool DeviceHomingPanel::homing() const { return task_->running(); }
QString DeviceHomingPanel::progressText() const { return progress_->text(); }

void DeviceHomingPanel::home() {
    if (homing() || question_ != nullptr) return;
    if (blocker_) {
        if (const QString busy = blocker_(); !busy.isEmpty()) {
            progress_->setText(busy);
            return;
        }
    }
    if (!context_.user.signedIn()) return;
    const std::string backend = backend_->currentData().toString().toStdString();
    progress_->setText(tr("Checking that you may home this device…"));
    home_button_->setEnabled(false);
    // A therapist re-homes the drives this station was commissioned with; a first
    // commissioning is the administrator's (services/records/device_records.h).
    context_.worker.request<Done>(
        this,
        [actor = context_.user.actor(), station = db::stationName(), backend](db::Connection& c) {
            records::requireCommissioning(c, actor, station, backend);
            return Done{};
        },
        [this, backend](DbResult<Done> r) {
            home_button_->setEnabled(true);
            if (!r.ok()) {
                progress_->setText(tr("Not homed: %1").arg(r.error));
                return;
            }
            progress_->clear();
            ask(backend);
        });
}

void DeviceHomingPanel::ask(const std::string& backend) {
    question_ = new QMessageBox(
        QMessageBox::Warning, tr("Is the device empty?"),
        tr("Homing moves each joint to its limit switch, then the arm to its rest posture.\n\n"
           "Is the device empty, with no patient attached?"),
        QMessageBox::NoButton, this);
    question_->setObjectName(QStringLiteral("deviceNoPatientQuestion"));
    auto* yes = question_->addButton(tr("The device is empty: home it"), QMessageBox::AcceptRole);
    yes->setObjectName(QStringLiteral("deviceConfirmEmptyButton"));
    auto* no = question_->addButton(tr("Cancel"), QMessageBox::RejectRole);
    no->setObjectName(QStringLiteral("deviceCancelHomingButton"));
    question_->setDefaultButton(no);  // Enter never moves a device with someone in it
    question_->setAttribute(Qt::WA_DeleteOnClose);
    connect(question_, &QMessageBox::finished, this, [this, yes, backend] {
        const bool confirmed = question_->clickedButton() == yes;
        question_ = nullptr;
        if (!confirmed) {
            progress_->setText(tr("Not homed: not confirmed, nothing moved."));
            return;
        }
        run(backend);
    });
    question_->open();
}

void DeviceHomingPanel::run(const std::string& backend) {
    if (blocker_) {  // it may have started while the question was open
        if (const QString busy = blocker_(); !busy.isEmpty()) {
            progress_->setText(busy);
            return;
        }
    }
    services::HomingRequest request;
    request.backend = backend;
    request.config_path = config_path_;
    if (backend == kEmulatedBench) {
        request.held = context_.bench->backend();  // powered since the application started
        request.paced = true;                      // it moves as the real one would
        context_.bench->setHomed(false);
    }
    if (!context_.user.signedIn()) return;
    actor_ = context_.user.actor();
    commands_ = std::make_shared<CommandMailbox>();
    setBusy(true);
    progress_->setText(
        tr("Homing: each joint to its limit switch, then the arm to rest. Keep "
           "clear of the device…"));
    task_->start<HomingOutcome>(
        [request, commands = commands_] { return ui::homeDevice(request, *commands); },
        [this, backend](HomingOutcome o) { onHomed(backend, std::move(o)); },
        [commands = commands_] { commands->post(SessionCommand::EmergencyStop); });
}

void DeviceHomingPanel::stop() {
    if (homing() && commands_) commands_->post(SessionCommand::EmergencyStop);
}

void DeviceHomingPanel::onHomed(const std::string& backend, HomingOutcome outcome) {
    setBusy(false);
    commands_.reset();
    if (!outcome.record) {
        progress_->setText(
            tr("The homing could not start: %1").arg(QString::fromStdString(outcome.error)));
        emit homed(false);
        return;
    }
    const services::CommissioningRecord record = std::move(*outcome.record);
    if (backend == kEmulatedBench) context_.bench->setHomed(record.ok);
    const QString words = outcomeWords(record);
    progress_->setText(words);
    context_.worker.request<std::int64_t>(
        this,
        [actor = *actor_, station = db::stationName(), backend, record](db::Connection& c) {
            return records::recordCommissioning(c, actor, station, backend, record, "dialog");
        },
        [this, words, ok = record.ok, backend](DbResult<std::int64_t> r) {
            if (!r.ok()) {
                // A therapist's homing that found other drives is refused here: not accepted.
                if (backend == kEmulatedBench) context_.bench->setHomed(false);
                progress_->setText(tr("%1\nThe record could not be kept: %2").arg(words, r.error));
                emit homed(false);
                return;
            }
            emit homed(ok);
        });
}

void DeviceHomingPanel::setBusy(bool busy) {
    home_button_->setEnabled(!busy);
    backend_->setEnabled(!busy);
    stop_button_->setEnabled(busy);
}

}  // namespace exo::ui
