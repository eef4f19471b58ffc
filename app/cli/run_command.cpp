// `run`: a session through the real-time runtime (worker thread, safety supervisor,
// rings), paced by the wall clock with --realtime or as fast as possible.
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/cli/commands.h"
#include "app/cli/run_options.h"
#include "app/cli/session_backend.h"
#include "app/cli/summary_json.h"
#include "app/cli/weights_file.h"
#include "core/config/controller_factory.h"
#include "core/config/session_config.h"
#include "core/io/telemetry_csv.h"
#include "core/metrics/tracking_metrics.h"
#include "core/runtime/log_setup.h"
#include "core/runtime/session_runner.h"
#include "core/runtime/telemetry_record.h"
#include "hal/can/candump_log.h"

namespace exo::cli {
namespace {

struct RunCommandOptions {
    RunOptions run;  // run.backend, run.can_log_path, run.drives_path: the hardware
    bool realtime = false;
    std::vector<std::string> injections;
};

nlohmann::json timingJson(const TimingFigures& f) {
    return {{"mean", f.mean}, {"p99", f.p99}, {"max", f.max}};
}

nlohmann::json eventJson(const SessionEvent& e) {
    nlohmann::json j{{"t", e.t}, {"code", toString(e.code)}, {"message", e.message.data()}};
    if (e.joint >= 0) j["joint"] = e.joint + 1;
    return j;
}

// Drains both rings: events to the log and the JSON list, samples to the observers.
class SessionConsumer {
  public:
    SessionConsumer(TelemetryRing& telemetry, EventRing& events,
                    std::vector<StepObserver*> observers)
        : telemetry_(telemetry), events_(events), observers_(std::move(observers)) {}

    void drain() {
        SessionEvent e;
        while (events_.pop(e)) {
            const bool trip =
                e.code != EventCode::StateChanged && e.code != EventCode::SafeStateReached;
            if (trip) {
                spdlog::warn("t={:.3f} s {}: {}", e.t, toString(e.code), e.message.data());
            } else {
                spdlog::info("t={:.3f} s {}", e.t, e.message.data());
            }
            events_json_.push_back(eventJson(e));
        }
        TelemetrySample s;
        while (telemetry_.pop(s)) {
            const StepRecord r = toStepRecord(s);
            for (StepObserver* o : observers_) o->onStep(r);
        }
    }
    nlohmann::json events() const { return events_json_; }

  private:
    TelemetryRing& telemetry_;
    EventRing& events_;
    std::vector<StepObserver*> observers_;
    nlohmann::json events_json_ = nlohmann::json::array();
};

void runSession(const RunCommandOptions& o) {
    setUpLogging(false);
    const ResolvedRun run = resolveRun(o.run);
    SessionParams params = loadSessionParams(o.run.config_path, run.config.plant.limits);
    params.realtime = o.realtime;
    params.safety.watchdog_enabled = o.realtime;
    auto controller = makeController(run.config, run.plant);
    if (!o.run.weights_in.empty()) {
        try {
            controller->loadLearnedState(readBinaryFile(o.run.weights_in));
        } catch (const std::exception& e) {
            throw std::runtime_error(
                fmt::format("--weights-in {}: {}", o.run.weights_in, e.what()));
        }
    }
    SessionBackend backend = makeSessionBackend(o.run.backend, run, o.run.seed, o.run.drives_path,
                                                !o.run.can_log_path.empty());
    const InjectionPlan plan = parseInjections(o.injections, backend.injector);

    TelemetryRing telemetry(params.telemetry_capacity);
    EventRing events(params.event_capacity);
    CommandMailbox commands;
    SessionLoop loop(*backend.hardware, *controller, run.exercise, run.duration, params, telemetry,
                     events, commands, backend.injector, plan);
    TrackingMetrics metrics(params.period, run.config.nn_itsm.delta,
                            backend.hardware->torqueLimits());
    std::vector<StepObserver*> observers{&metrics};
    std::optional<TelemetryCsvWriter> csv;
    if (!o.run.csv_path.empty()) {
        csv.emplace(o.run.csv_path, controller->parameterLabel(),
                    static_cast<int>(controller->parameters().size()));
        observers.push_back(&*csv);
    }
    std::optional<hal::CandumpWriter> can_log;
    if (backend.frames != nullptr) {
        can_log.emplace(o.run.can_log_path, backend.interface_name, *backend.frames);
        observers.push_back(&*can_log);
    }
    SessionConsumer consumer(telemetry, events, observers);
    SessionRunner runner(loop, params);
    const auto start = std::chrono::steady_clock::now();
    try {
        runner.start();
    } catch (const std::exception& e) {
        consumer.drain();
        throw std::runtime_error(fmt::format("the session could not start: {}", e.what()));
    }
    while (!runner.finished()) {
        commands.heartbeat();
        consumer.drain();
        // Paced: wake the consumers rarely, the ring holds a minute of samples.
        std::this_thread::sleep_for(std::chrono::milliseconds(o.realtime ? 20 : 1));
    }
    runner.join();
    backend.hardware->deactivate();
    consumer.drain();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (csv) csv->close();
    if (can_log) can_log->close();
    if (!o.run.weights_out.empty())
        writeBinaryFile(o.run.weights_out, controller->saveLearnedState());

    const SessionResult r = loop.result();
    const TrackingSummary summary = metrics.summary();
    fmt::print("session {}: {} cycles in {:.3f} s{}; RMS error after 10 s {:.5f} / {:.5f} rad\n",
               toString(r.final_state), r.cycles, wall, o.realtime ? " (real time)" : "",
               summary.rms_error_after_settle[0], summary.rms_error_after_settle[1]);
    if (r.aborted)
        fmt::print("  aborted at {:.3f} s: {}\n", r.abort_event.t, r.abort_event.message.data());
    if (!o.run.json_path.empty()) {
        nlohmann::json j =
            summaryToJson(summary, run.config.nn_itsm.delta, backend.hardware->torqueLimits());
        j["command"] = "run";
        j["backend"] = o.run.backend;
        j["realtime"] = o.realtime;
        j["realtime_setup"] = runner.realtimeReport();
        j["subject"] = run.subject.label;
        j["exercise"] = run.exercise.name;
        j["controller"] = std::string(controller->kind());
        j["final_state"] = toString(r.final_state);
        j["events"] = consumer.events();
        j["timing"] = {{"period_us", timingJson(r.period_us)},
                       {"wakeup_latency_us", timingJson(r.wakeup_latency_us)},
                       {"compute_us", timingJson(r.compute_us)},
                       {"overruns", r.overruns}};
        j["cycles"] = r.cycles;
        j["telemetry_dropped"] = r.telemetry_dropped;
        j["events_dropped"] = r.events_dropped;
        j["wall_time_s"] = wall;
        writeJsonFile(o.run.json_path, j);
    }
}

}  // namespace

void addRunCommand(CLI::App& app) {
    auto options = std::make_shared<RunCommandOptions>();
    CLI::App* cmd = app.add_subcommand(
        "run", "a session through the real-time runtime: worker thread, safety supervisor");
    addSimulationOptions(*cmd, options->run);
    cmd->add_option("--backend", options->run.backend,
                    "sim, can-emulated (CAN master + emulated EPOS2 drives on a virtual bus) or "
                    "can:IFACE (SocketCAN)")
        ->capture_default_str();
    cmd->add_option("--can-log", options->run.can_log_path,
                    "CAN backends: every frame in candump log format to FILE");
    cmd->add_option("--drives", options->run.drives_path,
                    "CAN backends: drive config FILE.yaml (see resources/config/drives.yaml)");
    cmd->add_flag("--realtime", options->realtime,
                  "pace the loop by the wall clock (SCHED_FIFO and mlockall when permitted)");
    cmd->add_option("--inject", options->injections,
                    "NAME@SECONDS: estop, nan, or a backend fault (can-emulated: heartbeat-loss, "
                    "emcy-overcurrent, ...); repeatable");
    cmd->callback([options] { runSession(*options); });
}

}  // namespace exo::cli
