#pragma once
// A SessionListener keeping every telemetry sample of a session that is not recorded in a
// database (`assess`, the tests, the benchmark), to be fitted afterwards.
#include <vector>

#include "services/session/session_listener.h"

namespace exo::services {

class LogCollector final : public SessionListener {
  public:
    void onSample(const TelemetrySample& sample) override { log_.push_back(sample); }
    void onEvent(const SessionEvent&) override {}
    const std::vector<TelemetrySample>& log() const noexcept { return log_; }

  private:
    std::vector<TelemetrySample> log_;
};

}  // namespace exo::services
