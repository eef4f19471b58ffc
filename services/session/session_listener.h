#pragma once
// How a caller follows a running session: every telemetry sample and event, on the
// session's supervising thread, before the recorder stores it. An implementation must not
// block: a GUI copies into its own feed (services::LiveFeed) and reads that on its timer.
#include <cstdint>

#include "core/metrics/event_clock.h"
#include "core/runtime/session_types.h"

namespace exo::services {

class SessionListener {
  public:
    virtual ~SessionListener() = default;
    virtual void onSample(const TelemetrySample& sample) = 0;
    // As the loop published it (a stop with who asked for it), at once.
    virtual void onEvent(const SessionEvent& event) = 0;
    // The same event once its exercise clock is known (core/metrics/event_clock.h): a sample
    // later at most. What every list of the session's events shows.
    virtual void onTimedEvent(const TimedEvent& /*event*/) {}
    // A recorded session's row exists (before its first cycle), on the caller's thread.
    virtual void onSessionOpened(std::int64_t /*session_id*/) {}
};

}  // namespace exo::services
