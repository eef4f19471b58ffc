#pragma once
// The recorder: a non-real-time thread that drains the runtime's telemetry and event
// rings into the database, ~1 s of samples per chunk, each chunk (with the events that
// came with it) committed in its own transaction, so a crash loses at most the chunk
// being filled. Each event is stored with its exercise clock (core/metrics/event_clock.h),
// from the sample of its own cycle: an event whose sample is still to come waits for the
// next commit. A write failure (disk full, file removed, I/O error) stops recording:
// failed() turns true for the runtime to poll and stop the session safely, the reason
// says why, and every chunk committed before stays readable.
// After each commit it also checks that the file at the database's path is still the one it
// writes to (SQLITE_FCNTL_HAS_MOVED): when the file was removed or replaced, every commit
// would go to an inode nobody can open again. It then fails the same way (the runtime
// stops the session smoothly) and, when given a rescue header, writes what the session
// committed so far and everything still to come into a rescue file beside the database
// (rescue_file.h), so nothing of the session is lost.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <memory>
#include <optional>

#include "core/metrics/event_clock.h"
#include "core/runtime/spsc_ring.h"
#include "db/connection.h"
#include "db/rescue_file.h"
#include "db/session_audit.h"

namespace exo::db {

struct RecorderOptions {
    std::size_t samples_per_chunk = 1000;  // 1 s at 1 kHz
    // How long the thread sleeps when both rings are empty: a 1 kHz producer fills
    // 2 samples meanwhile, far below any ring's capacity.
    std::chrono::microseconds idle_sleep{2000};
    // Called on the recorder thread with everything popped, written or not (live
    // metrics, the log); read what they build after stop().
    std::function<void(const TelemetrySample&)> on_sample;
    std::function<void(const SessionEvent&)> on_event;
    // Called on each event as it is popped, before anything sees or stores it: the session
    // service writes who asked for a stop into the loop's stop_requested (db/stop_cause.h).
    std::function<void(SessionEvent&)> annotate;
    // The session's identity for a rescue file; none: a moved file only fails recording.
    std::optional<RescueHeader> rescue;
    // Who runs it: the therapist's commands among the events (pause, resume, stop, e-stop)
    // go into the audit trail with them; none: not recorded there.
    std::optional<SessionAudit> audit;
};

// The reason a recorder gives when the database file moved (it starts with this text).
inline constexpr const char* kDatabaseFileMovedReason = "the database file was removed or replaced";

struct RecorderStats {
    std::uint64_t samples_written = 0;  // committed
    std::uint64_t chunks_written = 0;
    std::uint64_t events_written = 0;
    std::uint64_t samples_lost = 0;       // popped after a failure, or in the failed chunk
    std::uint64_t telemetry_dropped = 0;  // the ring was full (the producer counts them)
    // In the rescue file (what was committed before the file moved, and all after).
    std::uint64_t samples_rescued = 0;
    std::uint64_t chunks_rescued = 0;
};

class SessionRecorder {
  public:
    // `connection` becomes the recorder thread's own (SQLite connections are not shared
    // between threads here); it must be configured for writing.
    SessionRecorder(Connection connection, std::int64_t session_id, TelemetryRing& telemetry,
                    EventRing& events, RecorderOptions options = {});
    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    void start();
    // Call once the producer has stopped: drains both rings, commits the rest, joins.
    RecorderStats stop();

    std::int64_t sessionId() const noexcept { return session_id_; }

    // Polled by the runtime; lock-free.
    bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }
    std::string failureReason() const;
    int failureSqliteCode() const;
    RecorderStats stats() const;
    // Whether the database file was removed or replaced during the session.
    bool fileMoved() const noexcept { return file_moved_.load(std::memory_order_acquire); }
    // After stop(): the rescue file the session went on in, or nullptr.
    RescueFile* rescue() const noexcept { return rescue_.get(); }
    // Called after stop() when the move is found only then (after the last commit): starts
    // the rescue file from `from`, as the thread would have. Returns it, or nullptr.
    RescueFile* rescueAfterStop(Connection& from);

  private:
    void run();
    // Pops what is there; returns whether anything was popped.
    bool drainOnce();
    void takeTimedEvents();  // the events the clock has timed, to pending_events_
    void commitChunk();
    void fail(const std::string& reason, int sqlite_code);
    // The file moved: fail, and go on in a rescue file when there is a header.
    void onFileMoved(Connection& from);
    void commitToRescue();

    Connection connection_;
    std::int64_t session_id_;
    TelemetryRing& telemetry_;
    EventRing& events_;
    RecorderOptions options_;
    std::vector<TelemetrySample> chunk_;
    EventClock clock_;
    std::vector<TimedEvent> pending_events_;   // timed, to go with the next commit
    class TelemetryLogWriter* log_ = nullptr;  // the thread's, while it runs

    std::thread thread_;
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> failed_{false};
    std::atomic<bool> file_moved_{false};
    std::unique_ptr<RescueFile> rescue_;  // the recorder thread's, while it runs
    bool rescue_failed_ = false;          // a write to it failed: the rest is lost
    mutable std::mutex failure_mutex_;
    std::string failure_reason_;
    int failure_code_ = 0;
    std::atomic<std::uint64_t> samples_written_{0}, chunks_written_{0}, events_written_{0},
        samples_lost_{0};
};

}  // namespace exo::db
