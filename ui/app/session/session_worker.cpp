#include "ui/app/session/session_worker.h"

#include <exception>

#include <QMetaObject>
#include <QTimer>

#include "core/config/controller_factory.h"
#include "db/database.h"
#include "services/impedance/session_impedance.h"
#include "services/session/session_service.h"

namespace exo::ui {

SessionWorker::SessionWorker(QObject* parent) : QObject(parent) {
    beat_ = new QTimer(this);
    beat_->setInterval(kWindowBeatMs);
    connect(beat_, &QTimer::timeout, this, [this] {
        if (control_) control_->beat();
    });
}

SessionWorker::~SessionWorker() {
    if (thread_.joinable()) {
        control_->stop(db::StopCause::Quit);  // the arm returns to rest before the window goes
        thread_.join();
    }
}

bool SessionWorker::start(const std::string& database_path, services::StoredRun stored,
                          db::WeightsChoice weights, const std::string& backend, db::AuditUser user,
                          std::shared_ptr<hal::HardwareBackend> bench) {
    if (running()) return false;
    if (thread_.joinable()) thread_.join();  // the previous one has already signalled
    outcome_.reset();
    control_ = std::make_unique<services::SessionControl>();
    feed_ = std::make_unique<services::LiveFeed>();
    services::SessionControl* control = control_.get();
    services::LiveFeed* feed = feed_.get();
    control->watchWindow();  // the loop watches this thread's beat from its first cycle
    beat_->start();
    thread_ = std::thread([this, database_path, stored = std::move(stored), weights, backend,
                           control, feed, injections = injections_, user = std::move(user),
                           bench = std::move(bench)] {
        auto outcome = std::make_shared<SessionOutcome>();
        try {
            // SQLite connections are per thread here: this session's own.
            db::Database database(database_path);
            auto controller = makeController(stored.run.config, stored.run.plant);
            services::SessionOptions options;
            options.command = "exorehab";
            options.backend = backend;
            options.realtime = true;          // sessions from the GUI always run paced
            options.station_backend = bench;  // the emulated bench, homed on the Device page
            options.injections = injections;
            options.user = user;
            outcome->report =
                std::make_shared<services::RecordedReport>(services::runRecordedSessionAndEstimate(
                    database, stored, weights, *controller, options, *control, feed));
            outcome->started = true;
        } catch (const std::exception& e) {
            outcome->error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this, [this, outcome] { deliver(outcome); }, Qt::QueuedConnection);
    });
    return true;
}

void SessionWorker::deliver(std::shared_ptr<SessionOutcome> outcome) {
    beat_->stop();
    outcome_ = std::move(*outcome);
    thread_.join();  // it has returned from its body: this does not wait
    emit finished();
}

}  // namespace exo::ui
