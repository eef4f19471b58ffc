#include "ui/app/history/history_log_loader.h"

#include <exception>

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include "db/connection.h"
#include "db/telemetry_log.h"

namespace exo::ui {

HistoryLogLoader::HistoryLogLoader(std::string database_path, QObject* parent)
    : QObject(parent), path_(std::move(database_path)) {}

report::SessionSeries HistoryLogLoader::read(const std::string& database_path,
                                             std::int64_t session_id) {
    try {
        // Its own connection: one connection per thread.
        db::Connection connection(database_path, db::Connection::Mode::ReadOnly);
        report::SessionSeriesDecimator decimator;
        db::TelemetryLogReader(connection)
            .forEachChunk(session_id,
                          [&](std::span<const TelemetrySample> s) { decimator.add(s); });
        return decimator.finish(session_id);
    } catch (const std::exception& e) {
        report::SessionSeries failed;
        failed.session_id = session_id;
        failed.error = e.what();
        return failed;
    }
}

void HistoryLogLoader::load(std::int64_t session_id) {
    const std::uint64_t generation = ++generation_;
    ++pending_;
    using Result = std::shared_ptr<const report::SessionSeries>;
    auto* watcher = new QFutureWatcher<Result>(this);
    connect(watcher, &QFutureWatcher<Result>::finished, this, [this, watcher, generation] {
        --pending_;
        const Result series = watcher->result();
        watcher->deleteLater();
        if (generation == generation_) emit loaded(series);
    });
    // Only values cross to the worker: the page may be gone when it ends.
    watcher->setFuture(QtConcurrent::run([path = path_, session_id]() -> Result {
        return std::make_shared<const report::SessionSeries>(read(path, session_id));
    }));
}

}  // namespace exo::ui
