#include "db/session_recorder.h"

#include <exception>
#include <optional>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/telemetry_log.h"
#include "db/transaction.h"

namespace exo::db {

SessionRecorder::SessionRecorder(Connection connection, std::int64_t session_id,
                                 TelemetryRing& telemetry, EventRing& events,
                                 RecorderOptions options)
    : connection_(std::move(connection)),
      session_id_(session_id),
      telemetry_(telemetry),
      events_(events),
      options_(options) {
    if (options_.samples_per_chunk == 0) options_.samples_per_chunk = 1;
    chunk_.reserve(options_.samples_per_chunk);
}

SessionRecorder::~SessionRecorder() {
    if (thread_.joinable()) stop();
}

void SessionRecorder::start() {
    if (thread_.joinable()) return;
    stop_requested_.store(false);
    thread_ = std::thread([this] { run(); });
}

RecorderStats SessionRecorder::stop() {
    stop_requested_.store(true, std::memory_order_release);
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
    s.telemetry_dropped = telemetry_.dropped();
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

RescueFile* SessionRecorder::rescueAfterStop(Connection& from) {
    if (thread_.joinable() || rescue_ || failed()) return rescue_.get();
    onFileMoved(from);
    return rescue_.get();
}

void SessionRecorder::commitToRescue() {
    if (rescue_failed_) {
        samples_lost_.fetch_add(chunk_.size(), std::memory_order_relaxed);
    } else {
        try {
            std::vector<SessionEvent> events;  // a rescue file keeps no clock: told by t
            for (const TimedEvent& e : pending_events_) events.push_back(e.event);
            rescue_->append(chunk_, events);
        } catch (const std::exception& e) {
            // What the rescue file holds so far stays in it; the rest of the log is lost.
            rescue_failed_ = true;
            samples_lost_.fetch_add(chunk_.size(), std::memory_order_relaxed);
            std::lock_guard lock(failure_mutex_);
            failure_reason_ += fmt::format("; writing to the rescue file failed: {}", e.what());
        }
    }
    chunk_.clear();
    pending_events_.clear();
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
        // Read the flag before draining: what the producer pushed before stop() is seen.
        const bool stopping = stop_requested_.load(std::memory_order_acquire);
        const bool popped = drainOnce();
        if (!popped) {
            if (stopping) break;
            std::this_thread::sleep_for(options_.idle_sleep);
        }
    }
    clock_.flush();  // what waits for a sample that will not come
    takeTimedEvents();
    commitChunk();  // the last, partial second (into the rescue file after a move)
    log_ = nullptr;
}

bool SessionRecorder::drainOnce() {
    bool popped = false;
    SessionEvent event;
    while (events_.pop(event)) {
        popped = true;
        if (options_.annotate) options_.annotate(event);
        if (options_.on_event) options_.on_event(event);
        clock_.onEvent(event);
    }
    takeTimedEvents();
    TelemetrySample sample;
    while (telemetry_.pop(sample)) {
        popped = true;
        if (options_.on_sample) options_.on_sample(sample);
        clock_.onSample(sample);
        takeTimedEvents();
        if (failed() && !rescue_) {
            samples_lost_.fetch_add(1, std::memory_order_relaxed);
            continue;
        }
        chunk_.push_back(sample);
        if (chunk_.size() >= options_.samples_per_chunk) commitChunk();
    }
    return popped;
}

void SessionRecorder::takeTimedEvents() {
    for (TimedEvent& e : clock_.take()) {
        if (!failed() || rescue_) pending_events_.push_back(e);
    }
}

void SessionRecorder::commitChunk() {
    if (rescue_) {
        commitToRescue();
        return;
    }
    if (failed() || log_ == nullptr || (chunk_.empty() && pending_events_.empty())) return;
    try {
        Transaction tx(connection_);
        log_->appendChunk(chunk_);
        for (const TimedEvent& e : pending_events_) {
            log_->appendEvent(e.event, e.time);
            if (options_.audit)
                auditSessionEvent(connection_, *options_.audit, session_id_, e.event, &e.time);
        }
        tx.commit();
        samples_written_.fetch_add(chunk_.size(), std::memory_order_relaxed);
        if (!chunk_.empty()) chunks_written_.fetch_add(1, std::memory_order_relaxed);
        events_written_.fetch_add(pending_events_.size(), std::memory_order_relaxed);
        if (connection_.fileHasMoved()) onFileMoved(connection_);
    } catch (const DbError& e) {
        samples_lost_.fetch_add(chunk_.size(), std::memory_order_relaxed);
        fail(
            fmt::format("recording stopped at t = {:.3f} s: {} ({} samples committed before "
                        "stay readable)",
                        chunk_.empty() ? 0.0 : chunk_.front().t, e.what(), samples_written_.load()),
            e.sqliteCode());
    } catch (const std::exception& e) {
        samples_lost_.fetch_add(chunk_.size(), std::memory_order_relaxed);
        fail(fmt::format("recording stopped: {}", e.what()), 0);
    }
    chunk_.clear();
    pending_events_.clear();
}

}  // namespace exo::db
