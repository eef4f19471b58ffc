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
    if (!failed()) commitChunk();  // the last, partial second
    log_ = nullptr;
}

bool SessionRecorder::drainOnce() {
    bool popped = false;
    SessionEvent event;
    while (events_.pop(event)) {
        popped = true;
        if (options_.on_event) options_.on_event(event);
        if (!failed()) pending_events_.push_back(event);
    }
    TelemetrySample sample;
    while (telemetry_.pop(sample)) {
        popped = true;
        if (options_.on_sample) options_.on_sample(sample);
        if (failed()) {
            samples_lost_.fetch_add(1, std::memory_order_relaxed);
            continue;
        }
        chunk_.push_back(sample);
        if (chunk_.size() >= options_.samples_per_chunk) commitChunk();
    }
    return popped;
}

void SessionRecorder::commitChunk() {
    if (failed() || log_ == nullptr || (chunk_.empty() && pending_events_.empty())) return;
    try {
        Transaction tx(connection_);
        log_->appendChunk(chunk_);
        for (const SessionEvent& e : pending_events_) log_->appendEvent(e);
        tx.commit();
        samples_written_.fetch_add(chunk_.size(), std::memory_order_relaxed);
        if (!chunk_.empty()) chunks_written_.fetch_add(1, std::memory_order_relaxed);
        events_written_.fetch_add(pending_events_.size(), std::memory_order_relaxed);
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
