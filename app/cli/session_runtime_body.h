#pragma once
// The runtime side of `session run`: the lead's real-time runtime (SessionLoop on a
// SessionRunner thread, against the chosen backend) as a db::SessionBody, so that
// db::recordSession records it. Stops the session smoothly (return to rest) when the
// recorder reports a write failure.
#include <string>

#include "app/cli/run_options.h"
#include "app/cli/session_backend.h"
#include "core/metrics/tracking_metrics.h"
#include "core/runtime/session_params.h"
#include "db/session_recording.h"

namespace exo::cli {

struct RuntimeSession {
    const ResolvedRun& run;
    const SessionParams& params;
    SessionBackend& backend;
    const InjectionPlan& plan;
    // Fed by the recorder thread (RecorderOptions::on_sample); read after recording.
    const TrackingMetrics& metrics;
};

db::SessionBody runtimeSessionBody(const RuntimeSession& session);

}  // namespace exo::cli
