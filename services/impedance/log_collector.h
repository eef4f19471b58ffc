#pragma once
// A SessionListener keeping the motion of every telemetry sample of a session that is not
// recorded in a database (`assess`, the tests, the benchmark), to be fitted afterwards.
#include "services/impedance/motion_log.h"
#include "services/session/session_listener.h"

namespace exo::services {

class LogCollector final : public SessionListener {
  public:
    void onSample(const TelemetrySample& sample) override { log_.push_back(motionOf(sample)); }
    void onEvent(const SessionEvent&) override {}
    const MotionLog& log() const noexcept { return log_; }

  private:
    MotionLog log_;
};

}  // namespace exo::services
