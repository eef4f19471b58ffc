#include "ui/app/device/device_page.h"

#include <stdexcept>

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/runtime/realtime_grant.h"
#include "db/station_name.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/background_task.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/device/device_homing_panel.h"
#include "ui/app/device/device_tasks.h"
#include "ui/app/device/station_check_text.h"
#include "ui/report/session_text.h"

namespace exo::ui {
namespace {

QString serial(std::uint32_t s) {
    return s == 0 ? DevicePage::tr("unknown")
                  : QStringLiteral("0x%1")
                        .arg(s, 8, 16, QLatin1Char('0'))
                        .toUpper()
                        .replace(QStringLiteral("0X"), QStringLiteral("0x"));
}

QString number(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

// The backend as a clinical engineer names it.
QString backendWords(const std::string& backend) {
    if (backend == "can-emulated") return DevicePage::tr("the emulated CAN bench");
    if (backend.rfind("can:", 0) == 0)
        return DevicePage::tr("the CAN interface %1")
            .arg(QString::fromStdString(backend.substr(4)));
    return QString::fromStdString(backend);
}

// How nobody in the device was confirmed (db::CommissioningRow::no_patient_confirmed).
QString confirmedWords(const std::string& how) {
    if (how == "dialog") return DevicePage::tr("in the application's dialog");
    if (how == "prompt") return DevicePage::tr("at the command line's question");
    if (how == "--no-patient") return DevicePage::tr("on the command line (--no-patient)");
    if (how == "--home") return DevicePage::tr("when a session was started with --home");
    return QString::fromStdString(how);
}

QLabel* wrapped(QWidget* parent, const char* name) {
    auto* l = new QLabel(parent);
    l->setObjectName(QString::fromLatin1(name));
    l->setWordWrap(true);
    l->setTextFormat(Qt::PlainText);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

}  // namespace

DevicePage::DevicePage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context), task_(new BackgroundTask(this)) {
    setObjectName(QStringLiteral("devicePage"));
    station_ = wrapped(this, "deviceStationName");
    station_->setText(tr("Station: %1").arg(QString::fromStdString(db::stationName())));

    auto* commissioning = new QGroupBox(tr("Commissioning"), this);
    record_ = wrapped(commissioning, "deviceCommissioningRecord");
    homing_ = new DeviceHomingPanel(context_, commissioning);
    homing_->setBlocker([this]() -> QString {
        if (session_running_ && session_running_())
            return tr(
                "A session is running: home the device once it has ended, with the "
                "patient out.");
        if (checking()) return tr("The station check is running: home the device once it is done.");
        return {};
    });
    connect(homing_, &DeviceHomingPanel::homed, this, [this](bool ok) {
        refresh();
        emit deviceHomed(ok);
    });
    auto* c_layout = new QVBoxLayout(commissioning);
    c_layout->addWidget(record_);
    c_layout->addWidget(homing_);

    auto* check = new QGroupBox(tr("Station check"), this);
    auto* intro = wrapped(check, "deviceCheckIntro");
    intro->setText(
        tr("Before the patient is strapped in: a 10 s check of this computer's "
           "timing and real-time set-up and, with a CAN interface, of the interface "
           "and the drives (nothing is moved). It runs at login, and here on "
           "demand. What it finds never prevents a session."));
    backend_ = new QComboBox(check);
    backend_->setObjectName(QStringLiteral("deviceCheckBackend"));
    backend_->addItem(tr("This computer only (no CAN)"), QString());
    backend_->addItem(tr("Emulated CAN bench"), QStringLiteral("can-emulated"));
    backend_->addItem(tr("CAN interface can0"), QStringLiteral("can:can0"));
    check_button_ = new QPushButton(tr("Check the station"), check);
    check_button_->setObjectName(QStringLiteral("deviceCheckButton"));
    check_progress_ = wrapped(check, "deviceCheckProgress");
    check_ = wrapped(check, "deviceCheckResult");
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Check with:"), check));
    row->addWidget(backend_);
    row->addWidget(check_button_);
    row->addStretch(1);
    auto* k_layout = new QVBoxLayout(check);
    k_layout->addWidget(intro);
    k_layout->addLayout(row);
    k_layout->addWidget(check_progress_);
    k_layout->addWidget(check_);
    connect(check_button_, &QPushButton::clicked, this, &DevicePage::checkStation);

    auto* page = new QVBoxLayout(this);
    page->addWidget(station_);
    page->addWidget(commissioning);
    page->addWidget(check);
    page->addStretch(1);
}

DevicePage::~DevicePage() {
    if (cancel_) cancel_->store(true);  // the check's loop ends at its next wake-up
}

void DevicePage::setCheckInjection(const std::string& text) {
    services::parseStationInjection(text, injection_);
}

void DevicePage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refresh();
}

void DevicePage::setConfigPath(const QString& path) {
    config_path_ = path;
    homing_->setConfigPath(path);
}

bool DevicePage::checking() const { return task_->running(); }
bool DevicePage::homing() const { return homing_->homing(); }

QString DevicePage::busyReason() const {
    if (homing())
        return tr(
            "The device is being homed (Device page): a session may start once it is "
            "done, with the patient attached at rest.");
    return checking() ? tr("The station check is running (Device page, about %1 s): a session "
                           "may start once it is done.")
                            .arg(number(check_seconds_, 0))
                      : QString();
}

QString DevicePage::recordText() const { return record_->text(); }
QString DevicePage::checkText() const { return check_->text(); }

void DevicePage::refresh() {
    const std::string station = db::stationName();
    context_.worker.request<Records>(
        this,
        [station](db::Connection& c) {
            Records r;
            const auto list = db::CommissioningRepository(c).list(station);
            if (!list.empty()) r.commissioning = list.front();
            r.check = services::latestStationCheck(c, station);
            return r;
        },
        [this](DbResult<Records> r) {
            if (!r.ok()) {
                record_->setText(tr("The station's records cannot be read: %1").arg(r.error));
                check_->clear();
            } else {
                showRecords(*r.value);
            }
            emit recordsShown();
        });
}

void DevicePage::showRecords(const Records& r) {
    if (!r.commissioning) {
        record_->setText(
            tr("This station has no commissioning record: commission the device, "
               "with no patient attached, before its first session."));
    } else {
        const db::CommissioningRow& c = *r.commissioning;
        QStringList lines;
        lines << tr("Last commissioning: %1, on %2")
                     .arg(SessionText::localTimeInWords(c.created_at), backendWords(c.backend));
        lines << (c.ok ? tr("Result: homed, both drives ready")
                       : tr("Result: NOT completed: %1").arg(QString::fromStdString(c.outcome)));
        lines << tr("Drives: shoulder serial %1, elbow serial %2")
                     .arg(serial(c.shoulder_serial), serial(c.elbow_serial));
        lines << tr("Nobody was in the device: confirmed %1")
                     .arg(confirmedWords(c.no_patient_confirmed));
        record_->setText(lines.join(QLatin1Char('\n')));
    }
    if (checking()) return;  // the running check's result comes next
    if (!r.check) {
        check_->setText(tr("This station has not been checked yet."));
        return;
    }
    const db::StationCheckRow& k = r.check->row;
    QStringList lines;
    lines << tr("Last check: %1%2")
                 .arg(SessionText::localTimeInWords(k.checked_at),
                      k.backend.empty() ? QString() : tr(", with %1").arg(backendWords(k.backend)));
    lines << tr("Timing: wake-up latency %1 µs (99th percentile); the longest hold-up of the "
                "loop %2 ms")
                 .arg(number(k.wakeup_p99_us, 0), number(k.longest_gap_ms, 0));
    lines << (k.realtime
                  ? tr("Real-time scheduling: in effect (priority %1)").arg(r.check->priority)
                  : tr("Real-time scheduling: NOT in effect"));
    lines << (k.memory_locked ? tr("The control loop's memory: locked")
                              : tr("The control loop's memory: NOT locked"));
    const QStringList found = StationCheckText::findings(r.check->findings);
    if (found.isEmpty()) {
        lines << tr("Nothing found: the station is ready for a session.");
    } else {
        lines << tr("Found (a session may still start):");
        for (const QString& f : found) lines << QStringLiteral("  • ") + f;
        // What to do, for this login now, in the words of the Session page.
        const RealtimeGrant grant = queryRealtimeGrant();
        if (!k.realtime && grant.advice != RealtimeAdvice::None)
            lines << tr("To get real-time scheduling, %1").arg(StationCheckText::advice(grant));
    }
    check_->setText(lines.join(QLatin1Char('\n')));
    check_->setStyleSheet(found.isEmpty() ? QString() : QStringLiteral("color: #8a5a00;"));
}

void DevicePage::checkStation() {
    if (checking()) return;
    if (homing()) {
        check_progress_->setText(
            tr("The device is being homed: check the station once it is "
               "done."));
        return;
    }
    if (session_running_ && session_running_()) {
        check_progress_->setText(tr("A session is running: check the station once it has ended."));
        return;
    }
    services::StationCheckOptions options = injection_;
    options.duration = check_seconds_;
    options.backend = backend_->currentData().toString().toStdString();
    options.config_path = config_path_.toStdString();
    // The emulated bench powered with the application: its drives are the ones asked.
    if (options.backend == "can-emulated") options.station_backend = context_.bench->backend();
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    options.cancel = cancel_.get();
    check_button_->setEnabled(false);
    backend_->setEnabled(false);
    check_progress_->setText(tr("Checking the station (about %1 s): no session starts meanwhile…")
                                 .arg(number(check_seconds_, 0)));
    task_->start<StationCheckOutcome>(
        [options, cancel = cancel_] { return ui::checkStation(options); },
        [this](StationCheckOutcome o) { onChecked(o.result, QString::fromStdString(o.error)); },
        [cancel = cancel_] { cancel->store(true); });
}

void DevicePage::onChecked(const std::optional<services::StationCheckResult>& result,
                           const QString& error) {
    check_button_->setEnabled(true);
    backend_->setEnabled(true);
    if (!result) {
        check_progress_->setText(tr("The station check could not run: %1").arg(error));
        emit stationChecked(false);
        return;
    }
    check_progress_->clear();
    const bool ok = result->ok();
    std::optional<std::int64_t> user;
    if (context_.user.signedIn()) user = context_.user.actor().user_id;
    context_.worker.request<std::int64_t>(
        this,
        [r = *result, user](db::Connection& c) { return services::storeStationCheck(c, r, user); },
        [this, ok](DbResult<std::int64_t> r) {
            if (!r.ok()) {
                check_progress_->setText(
                    tr("The check ran but could not be kept in the database: %1").arg(r.error));
            }
            refresh();
            emit stationChecked(ok);
        });
}

}  // namespace exo::ui
