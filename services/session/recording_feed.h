#pragma once
// What a session's supervising thread does with the runtime's rings: pops every event and
// sample, writes who asked for a stop into the events (annotate), shows each one to the
// live consumers (metrics, plots, the CSV) and then, for a recorded session, hands it to the
// recorder, which commits on its own thread. So the live plots never wait on a commit, and
// the database sees exactly what the consumers saw. Not thread-safe: one thread drains.
#include <cstdint>
#include <functional>

#include "core/runtime/spsc_ring.h"
#include "db/session_recorder.h"

namespace exo::services {

struct FeedCallbacks {
    // Called on each event as it is popped, before anything sees or stores it: the session
    // service writes who asked for a stop into the loop's stop_requested (db/stop_cause.h).
    std::function<void(SessionEvent&)> annotate;
    std::function<void(const SessionEvent&)> on_event;
    std::function<void(const TelemetrySample&)> on_sample;
};

class RecordingFeed {
  public:
    // `recorder`: none for a session that nobody records.
    RecordingFeed(TelemetryRing& telemetry, EventRing& events, FeedCallbacks callbacks,
                  db::SessionRecorder* recorder = nullptr);

    // Pops what is there (events, the samples there now, the events that came meanwhile);
    // returns whether anything was popped.
    bool drain();

    // Whether recording has failed (the session must then stop smoothly); lock-free.
    bool failed() const noexcept { return recorder_ != nullptr && recorder_->failed(); }
    std::int64_t sessionId() const noexcept {
        return recorder_ != nullptr ? recorder_->sessionId() : 0;
    }
    bool recorded() const noexcept { return recorder_ != nullptr; }
    // The recorder's figures, with the samples the runtime's ring dropped.
    db::RecorderStats stats() const;

  private:
    bool drainEvents();

    TelemetryRing& telemetry_;
    EventRing& events_;
    FeedCallbacks callbacks_;
    db::SessionRecorder* recorder_;
};

}  // namespace exo::services
