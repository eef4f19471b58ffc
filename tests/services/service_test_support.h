#pragma once
// Runs a session the way `simulate` does (services::runSession, free-running) and keeps
// what the tests look at.
#include <optional>
#include <vector>

#include "core/config/controller_factory.h"
#include "services/session/run_request.h"
#include "services/session/session_service.h"

namespace exo::test {

// Keeps every sample and event a session publishes.
class CollectingListener final : public services::SessionListener {
  public:
    void onSample(const TelemetrySample& s) override { samples.push_back(s); }
    void onEvent(const SessionEvent& e) override { events.push_back(e); }
    std::vector<TelemetrySample> samples;
    std::vector<SessionEvent> events;
};

inline services::SessionReport simulate(const services::ResolvedRun& run, Controller& controller,
                                        services::SessionOptions options = {},
                                        services::SessionListener* listener = nullptr) {
    options.command = "test";
    services::SessionControl control;
    return services::runSession(run, controller, options, control, listener);
}

// Seed 000's step start unless `approach` says otherwise: the protocol's figures are
// measured from it (sessions start with the approach by default).
inline services::ResolvedRun resolve(const char* subject, double duration = 40.0,
                                     std::optional<bool> approach = false) {
    services::RunRequest request;
    request.subject = subject;
    request.duration = duration;
    request.approach = approach;
    return services::resolveRun(request);
}

}  // namespace exo::test
