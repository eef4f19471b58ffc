#include "services/session/recording_feed.h"

namespace exo::services {

RecordingFeed::RecordingFeed(TelemetryRing& telemetry, EventRing& events, FeedCallbacks callbacks,
                             db::SessionRecorder* recorder)
    : telemetry_(telemetry),
      events_(events),
      callbacks_(std::move(callbacks)),
      recorder_(recorder) {}

bool RecordingFeed::drainEvents() {
    bool popped = false;
    SessionEvent e;
    while (events_.pop(e)) {
        popped = true;
        if (callbacks_.annotate) callbacks_.annotate(e);
        if (callbacks_.on_event) callbacks_.on_event(e);
        if (recorder_ != nullptr) recorder_->append(e);
    }
    return popped;
}

bool RecordingFeed::drain() {
    bool popped = drainEvents();
    // What is there now, not what comes meanwhile: a free-running loop refills the ring as
    // fast as it is emptied, and the caller must get back to look at the recording's health.
    const std::size_t available = telemetry_.readAvailable();
    TelemetrySample s;
    for (std::size_t k = 0; k < available && telemetry_.pop(s); ++k) {
        popped = true;
        if (callbacks_.on_sample) callbacks_.on_sample(s);
        if (recorder_ != nullptr) recorder_->append(s);
    }
    return drainEvents() || popped;
}

db::RecorderStats RecordingFeed::stats() const {
    db::RecorderStats s = recorder_ != nullptr ? recorder_->stats() : db::RecorderStats{};
    s.telemetry_dropped = telemetry_.dropped();
    return s;
}

}  // namespace exo::services
