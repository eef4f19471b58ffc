#pragma once
// Reads a stored session's log on a worker thread (QtConcurrent), over its own read-only
// connection to the database file, and reduces it for the plots (report::SessionSeriesDecimator).
// The result comes back to the GUI thread through QFutureWatcher's queued finished signal: the GUI
// thread never waits on the query. A newer load() makes older results stale; they are dropped.
#include <cstdint>
#include <memory>
#include <string>

#include <QObject>

#include "services/report/session_series.h"

namespace exo::ui {

class HistoryLogLoader : public QObject {
    Q_OBJECT
  public:
    HistoryLogLoader(std::string database_path, QObject* parent = nullptr);

    void load(std::int64_t session_id);
    bool busy() const { return pending_ != 0; }

    // Runs on the calling thread: what the worker does (the tests read it directly too).
    static report::SessionSeries read(const std::string& database_path, std::int64_t session_id);

  signals:
    void loaded(std::shared_ptr<const exo::report::SessionSeries> series);

  private:
    std::string path_;
    std::uint64_t generation_ = 0;
    int pending_ = 0;
};

}  // namespace exo::ui
