#pragma once
// The recorder: stores a running session's 1 kHz log and events, ~1 s of samples per chunk,
// each chunk (with the events that came with it) committed in its own transaction on the
// recorder's own thread, so a crash loses at most the chunk being filled. It only stores:
// the caller (services' recording feed) pops the runtime's rings, shows each sample and
// event to the live consumers first, then hands it here with append(); a commit never holds
// up the live plots. Each event is stored with its exercise clock (core/metrics/event_clock.h),
// from the sample of its own cycle: an event whose sample is still to come waits for the
// next commit. A write failure (disk full, file removed, I/O error) stops recording:
// failed() turns true for the session to poll and stop safely, the reason says why, and
// every chunk committed before stays readable.
// After each commit it also checks that the file at the database's path is still the one it
// writes to (SQLITE_FCNTL_HAS_MOVED): when the file was removed or replaced, every commit
// would go to an inode nobody can open again. It then fails the same way (the session
// stops smoothly) and, when given a rescue header, writes what the session committed so
// far and everything still to come into a rescue file beside the database (rescue_file.h),
// so nothing of the session is lost.
// On a clinic server a lost connection (the server stopped, the network failed) does not stop
// the session when `go_on_when_server_lost`: from the failed chunk on, everything goes into a
// rescue file in the station's data folder, and every 2 s the recorder tries to reach the
// server again and take the session's locks again (issue 28 item 5); services imports the
// rescue once the server is back (services/records/pending_rescues.h).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/metrics/event_clock.h"
#include "core/runtime/session_types.h"
#include "db/connection.h"
#include "db/rescue_file.h"
#include "db/session_audit.h"
#include "db/session_locks.h"

namespace exo::db {

struct RecorderOptions {
    std::size_t samples_per_chunk = 1000;  // 1 s at 1 kHz
    // How many filled chunks may wait for their commit. When the disk falls that far behind,
    // append() either waits for room (`wait_when_behind`: a free-running session, whose loop
    // waits for its consumers anyway) or drops the chunk and counts its samples as lost (a
    // paced session, whose supervising thread must go on beating the loop's watchdog).
    std::size_t max_pending_chunks = 4;
    bool wait_when_behind = true;
    // The session's identity for a rescue file; none: a moved file only fails recording.
    std::optional<RescueHeader> rescue;
    // Who runs it: the therapist's commands among the events (pause, resume, stop, e-stop)
    // go into the audit trail with them; none: not recorded there.
    std::optional<SessionAudit> audit;
    // On a server: go on into a rescue file when the connection is lost (see above), and
    // take these locks again once the server is back.
    bool go_on_when_server_lost = false;
    std::optional<SessionLockRequest> relock;
};

// What happened when a server went away under a session that went on.
struct ServerLoss {
    bool lost = false;
    double at_t = 0.0;        // the exercise time of the first sample not committed there
    std::string reason;       // the server's error
    std::string rescue_path;  // where the session went on ("" when none could be made)
    bool back = false;        // reached again before the session ended
    double back_at_t = 0.0;
    bool relocked = false;       // and its locks taken again
    std::string relock_refused;  // why they could not be (another station holds one)
};

// The reason a recorder gives when the database file moved (it starts with this text).
inline constexpr const char* kDatabaseFileMovedReason = "the database file was removed or replaced";

struct RecorderStats {
    std::uint64_t samples_written = 0;  // committed
    std::uint64_t chunks_written = 0;
    std::uint64_t events_written = 0;
    // Given after a failure, in the failed chunk, or dropped while the disk was behind.
    std::uint64_t samples_lost = 0;
    std::uint64_t telemetry_dropped = 0;  // the runtime's ring was full (its feed fills this)
    // In the rescue file (what was committed before the file moved, and all after).
    std::uint64_t samples_rescued = 0;
    std::uint64_t chunks_rescued = 0;
};

class SessionRecorder {
  public:
    // `connection` becomes the recorder thread's own (SQLite connections are not shared
    // between threads here); it must be configured for writing.
    SessionRecorder(Connection connection, std::int64_t session_id, RecorderOptions options = {});
    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    void start();
    // What the session produced, in order, from one thread (the session's feed): each
    // sample and event once the live consumers have seen it.
    void append(const TelemetrySample& sample);
    void append(const SessionEvent& event);
    // Call once nothing more will be appended: times what still waits, commits the rest,
    // joins the thread.
    RecorderStats stop();

    std::int64_t sessionId() const noexcept { return session_id_; }

    // Polled by the session; lock-free.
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
    // Whether the server went away while it ran, and what followed (lock-protected).
    ServerLoss serverLoss() const;
    bool serverLost() const noexcept { return server_lost_.load(std::memory_order_acquire); }

  private:
    // A chunk of samples and the events timed with it: what one commit stores.
    struct Batch {
        std::vector<TelemetrySample> samples;
        std::vector<TimedEvent> events;
        bool empty() const { return samples.empty() && events.empty(); }
    };

    void takeTimedEvents();  // the events the clock has timed, into the batch being filled
    void handOver();         // the batch being filled, to the thread
    void run();
    void commit(Batch& batch);
    void commitToRescue(Batch& batch);
    void fail(const std::string& reason, int sqlite_code);
    // The file moved: fail, and go on in a rescue file when there is a header.
    void onFileMoved(Connection& from);
    // The server's connection is lost: go on in a rescue file; false when none can be made.
    bool onServerLost(const Batch& batch, const std::string& why);
    // Every 2 s while the server is lost: reach it again and take the locks again.
    void tryServerAgain(double t);

    Connection connection_;
    std::int64_t session_id_;
    RecorderOptions options_;

    // The appending side (the session's feed).
    EventClock clock_;
    Batch filling_;

    // Between the two: the filled batches, oldest first.
    std::mutex queue_mutex_;
    std::condition_variable queue_changed_;
    std::deque<Batch> queue_;
    bool stop_requested_ = false;

    // The recorder thread's.
    std::thread thread_;
    class TelemetryLogWriter* log_ = nullptr;  // while it runs
    std::unique_ptr<RescueFile> rescue_;
    bool rescue_failed_ = false;  // a write to it failed: the rest is lost

    std::atomic<bool> failed_{false};
    std::atomic<bool> file_moved_{false};
    std::atomic<bool> server_lost_{false};
    ServerLoss server_loss_;  // under failure_mutex_
    std::chrono::steady_clock::time_point next_server_try_{};
    // Once the server is back: the connection that holds the session's locks again.
    std::unique_ptr<Connection> relock_connection_;
    std::optional<SessionLocks> relocks_;
    mutable std::mutex failure_mutex_;
    std::string failure_reason_;
    int failure_code_ = 0;
    std::atomic<std::uint64_t> samples_written_{0}, chunks_written_{0}, events_written_{0},
        samples_lost_{0};
};

}  // namespace exo::db
