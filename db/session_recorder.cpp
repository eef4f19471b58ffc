#include "db/session_recorder.h"

#include <exception>
#include <optional>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/telemetry_log.h"
#include "db/transaction.h"

namespace exo::db {

SessionRecorder::SessionRecorder(Connection connection, std::int64_t session_id,
                                 RecorderOptions options)
    : connection_(std::move(connection)), session_id_(session_id), options_(std::move(options)) {
    if (options_.samples_per_chunk == 0) options_.samples_per_chunk = 1;
    if (options_.max_pending_chunks == 0) options_.max_pending_chunks = 1;
    filling_.samples.reserve(options_.samples_per_chunk);
}

SessionRecorder::~SessionRecorder() {
    if (thread_.joinable()) stop();
}

void SessionRecorder::start() {
    if (thread_.joinable()) return;
    {
        std::lock_guard lock(queue_mutex_);
        stop_requested_ = false;
    }
    thread_ = std::thread([this] { run(); });
}

void SessionRecorder::append(const SessionEvent& event) {
    clock_.onEvent(event);
    takeTimedEvents();
}

void SessionRecorder::append(const TelemetrySample& sample) {
    clock_.onSample(sample);
    takeTimedEvents();
    filling_.samples.push_back(sample);
    if (filling_.samples.size() >= options_.samples_per_chunk) handOver();
}

void SessionRecorder::takeTimedEvents() {
    for (TimedEvent& e : clock_.take()) filling_.events.push_back(std::move(e));
}

void SessionRecorder::handOver() {
    std::unique_lock lock(queue_mutex_);
    // Before start() nothing commits: the batches wait (a test's way to fill the queue).
    if (thread_.joinable() && queue_.size() >= options_.max_pending_chunks) {
        if (options_.wait_when_behind) {
            queue_changed_.wait(lock,
                                [this] { return queue_.size() < options_.max_pending_chunks; });
        } else {
            // The disk is that far behind a paced session: this second of log is lost, the
            // session is not held up. Its events still go with the next chunk.
            samples_lost_.fetch_add(filling_.samples.size(), std::memory_order_relaxed);
            filling_.samples.clear();
            return;
        }
    }
    queue_.push_back(std::move(filling_));
    lock.unlock();
    queue_changed_.notify_all();
    filling_ = Batch{};
    filling_.samples.reserve(options_.samples_per_chunk);
}

RecorderStats SessionRecorder::stop() {
    clock_.flush();  // what waits for a sample that will not come
    takeTimedEvents();
    if (!filling_.empty()) {
        // The last, partial second (into the rescue file after a move).
        std::lock_guard lock(queue_mutex_);
        queue_.push_back(std::move(filling_));
        filling_ = Batch{};
    }
    {
        std::lock_guard lock(queue_mutex_);
        stop_requested_ = true;
    }
    queue_changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    return stats();
}

std::string SessionRecorder::failureReason() const {
    std::lock_guard lock(failure_mutex_);
    return failure_reason_;
}

int SessionRecorder::failureSqliteCode() const {
    std::lock_guard lock(failure_mutex_);
    return failure_code_;
}

RecorderStats SessionRecorder::stats() const {
    RecorderStats s;
    s.samples_written = samples_written_.load();
    s.chunks_written = chunks_written_.load();
    s.events_written = events_written_.load();
    s.samples_lost = samples_lost_.load();
    if (rescue_ && !thread_.joinable()) {
        s.samples_rescued = static_cast<std::uint64_t>(rescue_->samples());
        s.chunks_rescued = static_cast<std::uint64_t>(rescue_->chunks());
    }
    return s;
}

void SessionRecorder::fail(const std::string& reason, int sqlite_code) {
    {
        std::lock_guard lock(failure_mutex_);
        failure_reason_ = reason;
        failure_code_ = sqlite_code;
    }
    failed_.store(true, std::memory_order_release);
}

void SessionRecorder::onFileMoved(Connection& from) {
    file_moved_.store(true, std::memory_order_release);
    const std::string moved = fmt::format("{} ('{}')", kDatabaseFileMovedReason, from.path());
    if (!options_.rescue) {
        fail(moved + "; what this session recorded is lost with it", 0);
        return;
    }
    const std::string path = rescuePathFor(from.path(), session_id_);
    try {
        auto rescue = std::make_unique<RescueFile>(path, *options_.rescue, moved);
        rescue->copyCommitted(from, session_id_);
        rescue_ = std::move(rescue);
    } catch (const std::exception& e) {
        fail(fmt::format("{}; the session could not be kept in a rescue file either: {}", moved,
                         e.what()),
             0);
        return;
    }
    fail(fmt::format("{}; the session is kept in the rescue file '{}' (bring it back with "
                     "`exorehab-cli db import-rescue {} --db {}`)",
                     moved, path, path, from.path()),
         0);
}

bool SessionRecorder::onServerLost(const Batch& batch, const std::string& libpq_message) {
    const std::string why = oneLine(libpq_message);
    const double at_t = batch.samples.empty() ? 0.0 : batch.samples.front().t;
    const std::string reason = fmt::format(
        "the clinic server went away at t = {:.3f} s ({}); the session went on, recorded on this "
        "station",
        at_t, why);
    const std::string path = rescuePathFor(connection_.path(), session_id_);
    try {
        // Nothing is read from the lost server: what it committed stays there.
        rescue_ = std::make_unique<RescueFile>(path, *options_.rescue, reason);
    } catch (const std::exception& e) {
        fail(fmt::format("recording stopped at t = {:.3f} s: the clinic server went away ({}), "
                         "and the session could not go on in a rescue file: {}",
                         at_t, why, e.what()),
             0);
        return false;
    }
    {
        std::lock_guard lock(failure_mutex_);
        server_loss_.lost = true;
        server_loss_.at_t = at_t;
        server_loss_.reason = why;
        server_loss_.rescue_path = path;
    }
    server_lost_.store(true, std::memory_order_release);
    next_server_try_ = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    return true;
}

void SessionRecorder::tryServerAgain(double t) {
    if (relock_connection_ || std::chrono::steady_clock::now() < next_server_try_) return;
    std::unique_ptr<Connection> again;
    try {
        again = std::make_unique<Connection>(connection_.path(), Connection::Mode::ReadWrite);
    } catch (const DbError&) {
        // Still away. The next try 2 s after this one returned: a host that does not answer
        // holds each try for the connect timeout, and the chunks that came meanwhile go into
        // the rescue file first.
        next_server_try_ = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        return;
    }
    std::string refused;
    bool relocked = false;
    try {
        if (options_.relock) relocks_.emplace(SessionLocks::take(*again, *options_.relock));
        relocked = options_.relock.has_value();
    } catch (const DbError& e) {
        refused = e.what();  // e.g. another station took the subject meanwhile
    }
    relock_connection_ = std::move(again);
    std::lock_guard lock(failure_mutex_);
    server_loss_.back = true;
    server_loss_.back_at_t = t;
    server_loss_.relocked = relocked;
    server_loss_.relock_refused = refused;
}

ServerLoss SessionRecorder::serverLoss() const {
    std::lock_guard lock(failure_mutex_);
    return server_loss_;
}

RescueFile* SessionRecorder::rescueAfterStop(Connection& from) {
    if (thread_.joinable() || rescue_ || failed()) return rescue_.get();
    onFileMoved(from);
    return rescue_.get();
}

void SessionRecorder::run() {
    std::optional<TelemetryLogWriter> writer;
    try {
        writer.emplace(connection_, session_id_);
    } catch (const DbError& e) {
        fail(fmt::format("recording stopped: {}", e.what()), e.sqliteCode());
    }
    log_ = writer ? &*writer : nullptr;
    for (;;) {
        Batch batch;
        {
            std::unique_lock lock(queue_mutex_);
            queue_changed_.wait(lock, [this] { return stop_requested_ || !queue_.empty(); });
            if (queue_.empty()) break;  // stopping, and everything handed over is stored
            batch = std::move(queue_.front());
            queue_.pop_front();
        }
        queue_changed_.notify_all();  // room for a waiting append()
        commit(batch);
    }
    log_ = nullptr;
}

void SessionRecorder::commitToRescue(Batch& batch) {
    if (rescue_failed_) {
        samples_lost_.fetch_add(batch.samples.size(), std::memory_order_relaxed);
        return;
    }
    try {
        std::vector<SessionEvent> events;  // a rescue file keeps no clock: told by t
        for (const TimedEvent& e : batch.events) events.push_back(e.event);
        rescue_->append(batch.samples, events);
    } catch (const std::exception& e) {
        // What the rescue file holds so far stays in it; the rest of the log is lost.
        rescue_failed_ = true;
        samples_lost_.fetch_add(batch.samples.size(), std::memory_order_relaxed);
        std::lock_guard lock(failure_mutex_);
        failure_reason_ += fmt::format("; writing to the rescue file failed: {}", e.what());
    }
}

void SessionRecorder::commit(Batch& batch) {
    if (rescue_) {
        commitToRescue(batch);
        if (server_lost_.load(std::memory_order_relaxed) && !batch.samples.empty())
            tryServerAgain(batch.samples.back().t);
        return;
    }
    if (failed() || log_ == nullptr) {
        samples_lost_.fetch_add(batch.samples.size(), std::memory_order_relaxed);
        return;
    }
    if (batch.empty()) return;
    try {
        Transaction tx(connection_);
        log_->appendChunk(batch.samples);
        for (const TimedEvent& e : batch.events) {
            log_->appendEvent(e.event, e.time);
            if (options_.audit)
                auditSessionEvent(connection_, *options_.audit, session_id_, e.event, &e.time);
        }
        tx.commit();
        samples_written_.fetch_add(batch.samples.size(), std::memory_order_relaxed);
        if (!batch.samples.empty()) chunks_written_.fetch_add(1, std::memory_order_relaxed);
        events_written_.fetch_add(batch.events.size(), std::memory_order_relaxed);
        if (connection_.fileHasMoved()) onFileMoved(connection_);
    } catch (const DbError& e) {
        // A server gone: this chunk (whether or not its commit reached the server before the
        // connection broke: the import skips what the server has) and all after into a rescue
        // file, and the session goes on.
        if (options_.go_on_when_server_lost && options_.rescue && connection_.isServer() &&
            connection_.isLost() && onServerLost(batch, e.what())) {
            commitToRescue(batch);
            return;
        }
        samples_lost_.fetch_add(batch.samples.size(), std::memory_order_relaxed);
        fail(fmt::format("recording stopped at t = {:.3f} s: {} ({} samples committed before "
                         "stay readable)",
                         batch.samples.empty() ? 0.0 : batch.samples.front().t, e.what(),
                         samples_written_.load()),
             e.sqliteCode());
    } catch (const std::exception& e) {
        samples_lost_.fetch_add(batch.samples.size(), std::memory_order_relaxed);
        fail(fmt::format("recording stopped: {}", e.what()), 0);
    }
}

}  // namespace exo::db
