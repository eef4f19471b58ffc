#pragma once
// The samples of one real session for the database benchmarks: the paper's protocol, subject
// s2, free-running on the simulator, with the default config or `config` (a path under
// resources/, e.g. "/config/berghuis-exo.yaml").
#include <string>
#include <vector>

#include "core/config/controller_factory.h"
#include "services/session/session_service.h"

namespace exo::bench {

inline std::vector<TelemetrySample> simulatePaperSession(const std::string& config = "") {
    class Collect final : public services::SessionListener {
      public:
        void onSample(const TelemetrySample& s) override { samples.push_back(s); }
        void onEvent(const SessionEvent&) override {}
        std::vector<TelemetrySample> samples;
    };
    services::RunRequest request;
    request.subject = "s2";
    if (!config.empty()) request.config_path = std::string(EXOREHAB_RESOURCE_DIR) + config;
    const services::ResolvedRun run = services::resolveRun(request);
    auto controller = makeController(run.config, run.plant);
    services::SessionOptions options;
    options.command = "bench";
    services::SessionControl control;
    Collect collect;
    services::runSession(run, *controller, options, control, &collect);
    return collect.samples;
}

}  // namespace exo::bench
