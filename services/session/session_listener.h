#pragma once
// How a caller follows a running session: every telemetry sample and event, on the
// session's consumer thread (the recorder's when recording). An implementation must not
// block: a GUI copies into its own feed (services::LiveFeed) and reads that on its timer.
#include <cstdint>

#include "core/runtime/session_types.h"

namespace exo::services {

class SessionListener {
  public:
    virtual ~SessionListener() = default;
    virtual void onSample(const TelemetrySample& sample) = 0;
    virtual void onEvent(const SessionEvent& event) = 0;
    // A recorded session's row exists (before its first cycle), on the caller's thread.
    virtual void onSessionOpened(std::int64_t /*session_id*/) {}
};

}  // namespace exo::services
