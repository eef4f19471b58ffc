#include "app/cli/session_runtime_body.h"

#include <chrono>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/summary_json.h"
#include "core/runtime/command_mailbox.h"
#include "core/runtime/session_loop.h"
#include "core/runtime/session_runner.h"

namespace exo::cli {
namespace {

nlohmann::json figures(const TimingFigures& f) {
    return {{"mean", f.mean}, {"p99", f.p99}, {"max", f.max}};
}

}  // namespace

db::SessionBody runtimeSessionBody(const RuntimeSession& s) {
    return [s](Controller& controller, TelemetryRing& telemetry, EventRing& events,
               const db::SessionRecorder& recorder) {
        CommandMailbox commands;
        SessionLoop loop(*s.backend.hardware, controller, s.run.exercise, s.run.duration, s.params,
                         telemetry, events, commands, s.backend.injector, s.plan);
        SessionRunner runner(loop, s.params);
        const auto start = std::chrono::steady_clock::now();
        runner.start();  // throws with the reason when the drives or the posture are not ready
        bool stop_sent = false;
        while (!runner.finished()) {
            commands.heartbeat();
            if (recorder.failed() && !stop_sent) {
                // Without a record the session must not go on; a smooth stop is the safe end.
                stop_sent = commands.post(SessionCommand::Stop);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(s.params.realtime ? 5 : 1));
        }
        runner.join();
        s.backend.hardware->deactivate();
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        const SessionResult r = loop.result();
        db::SessionOutcome out;
        out.status = r.aborted ? db::SessionStatus::Aborted : db::SessionStatus::Completed;
        if (r.aborted) {
            out.end_reason = fmt::format("{} at t = {:.3f} s: {}", toString(r.abort_event.code),
                                         r.abort_event.t, r.abort_event.message.data());
        } else if (stop_sent) {
            out.status = db::SessionStatus::Aborted;
            out.end_reason = "stopped because recording failed";
        } else {
            out.end_reason = fmt::format("{} after {} cycles", toString(r.final_state), r.cycles);
        }
        out.timing_json = nlohmann::json{{"cycles", r.cycles},
                                         {"wall_time_s", wall},
                                         {"period_us", figures(r.period_us)},
                                         {"wakeup_latency_us", figures(r.wakeup_latency_us)},
                                         {"compute_us", figures(r.compute_us)},
                                         {"overruns", r.overruns},
                                         {"saturated_cycles", r.saturated_cycles},
                                         {"telemetry_dropped", r.telemetry_dropped},
                                         {"events_dropped", r.events_dropped},
                                         {"realtime_setup", runner.realtimeReport()}}
                              .dump();
        const double delta = s.run.config.nn_itsm.delta;
        const Vec2 limits = s.backend.hardware->torqueLimits();
        const TrackingMetrics& metrics = s.metrics;
        out.metrics_after_recording = [&metrics, delta, limits] {
            return summaryToJson(metrics.summary(), delta, limits).dump();
        };
        return out;
    };
}

}  // namespace exo::cli
