#include "services/session/session_service.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/runtime/session_runner.h"
#include "db/commissioning_repository.h"
#include "db/session_locks.h"
#include "db/station_name.h"
#include "hal/can_exo.h"
#include "services/device/commissioning.h"
#include "services/session/assessment_session.h"
#include "services/session/recording_feed.h"
#include "services/session/run_trajectory.h"
#include "services/session/session_backend.h"
#include "services/session/session_consumers.h"
#include "services/session/session_ending.h"
#include "services/session/session_json.h"

namespace exo::services {
namespace {

// Everything a session is made of, built (and checked) before anything moves.
struct Assembly {
    bool home = false;  // --home: commission the device first
    bool held = false;  // the caller's backend (SessionOptions::station_backend)
    SessionParams params;
    hal::HardwareBackend backend;
    InjectionPlan plan;
    std::unique_ptr<Trajectory> trajectory;
    std::unique_ptr<SessionConsumers> consumers;
    AssessmentWatch assessment;  // an assessment's end-feel watch; empty otherwise
    double duration = 0.0;       // the loop's: the exercise's, or the assessment's longest plan

    ExoHardware& loopHardware() {
        return assessment.hardware ? *assessment.hardware : *backend.hardware;
    }
    // The exercise's length as planned now (an assessment's shrinks as stretches end early).
    double planned() const {
        return assessment.protocol != nullptr ? assessment.protocol->duration() : duration;
    }
};

Assembly assemble(const ResolvedRun& run, const Controller& controller, const SessionOptions& o,
                  SessionListener* listener) {
    requirePacedForRealHardware(o.backend, o.realtime, o.command);
    Assembly a;
    a.home = o.home;
    a.held = o.station_backend != nullptr;
    a.params = run.config_file.session;
    a.params.safety.range_of_motion = run.range_of_motion;
    a.params.realtime = o.realtime;
    a.params.safety.watchdog_enabled = o.realtime;
    a.params.wait_for_consumers = !o.realtime;
    if (run.approach) a.params.approach.enabled = *run.approach;
    if (run.plant.kind == PlantKind::PayloadArm) {
        // Seed 001's study arm moves its tip 2.5 m in 1.5 s: joint speeds far beyond what
        // a patient's arm may see, and no patient inside.
        a.params.safety.velocity_limit = Vec2::Constant(20.0);
    }
    // Checked before the bus is opened; a backend the caller holds against the drives it has.
    const hal::DriveConfig drives = o.station_backend && o.station_backend->can != nullptr
                                        ? o.station_backend->can->config()
                                        : sessionDriveConfig(run, o.drives_path);
    requireGapBelowDriveTimeout(a.params.safety, o.backend, drives);
    a.backend = o.station_backend
                    ? *o.station_backend
                    : makeSessionBackend(o.backend, run, run.seed, o.drives_path,
                                         !o.can_log_path.empty(), o.power_on_posture, o.home);
    if (a.backend.can != nullptr) a.backend.can->setExpectedSerials(o.expected_serials);
    a.plan = parseInjections(o.injections, a.backend.injector, o.realtime);
    a.trajectory = makeRunTrajectory(run);
    a.duration = run.duration;
    if (auto* protocol = dynamic_cast<AssessmentProtocol*>(a.trajectory.get()))
        a.assessment = watchAssessment(*protocol, *a.backend.hardware, run);
    ConsumerOptions c;
    c.period = run.config.period;
    c.delta = run.config.nn_itsm.delta;
    c.torque_limits = a.backend.hardware->torqueLimits();
    c.drift_from = run.drift_from;
    c.csv_path = o.csv_path;
    c.csv_exercise_only = o.csv_exercise_only;
    c.parameter_label = std::string(controller.parameterLabel());
    c.parameter_count = static_cast<int>(controller.parameters().size());
    c.can_log_path = o.can_log_path;
    a.consumers = std::make_unique<SessionConsumers>(c, a.backend, listener);
    return a;
}

// --home: the device commissioned on the session's own drives, with no patient (the subject's
// run, without the subject), before the session itself.
CommissioningRecord commission(Assembly& a, const ResolvedRun& run, SessionControl& control) {
    ResolvedRun device = run;
    device.subject = parseSubject("exo");
    device.plant.subject = device.subject;
    CommissioningOptions options;
    options.realtime = a.params.realtime;
    CommissioningRecord record = commissionDevice(a.backend, device, options, control.mailbox());
    if (!record.ok) throw std::runtime_error("--home: " + record.outcome);
    // Now, at rest, the patient is strapped in (on the emulated bench: the run's subject).
    if (a.backend.attach_subject) a.backend.attach_subject(run.plant.subject);
    for (const std::string& w : record.warnings) spdlog::warn("commissioning: {}", w);
    spdlog::info("commissioning: homed; the arm at rest ({:.3f}, {:.3f}) rad",
                 record.rest_posture[0], record.rest_posture[1]);
    return record;
}

// A real interface drives the drives of this station's last good commissioning record, and
// no others: a session is refused on a station without one (db/commissioning_repository.h).
SessionOptions withCommissionedDrives(db::Database& database, SessionOptions options) {
    if (options.backend.rfind("can:", 0) != 0 || options.station_backend) return options;
    const std::string station = db::stationName();
    const auto last =
        db::CommissioningRepository(database.connection()).latestGood(station, options.backend);
    if (!last) {
        throw std::runtime_error(fmt::format(
            "this station ('{}') has no commissioning record for {}: commission the device "
            "first, with no patient attached (exorehab-cli device home --backend {}, or the "
            "Device page)",
            station, options.backend, options.backend));
    }
    options.expected_serials = {last->shoulder_serial, last->elbow_serial};
    return options;
}

// The subject, and on a real interface the commissioned drives (by serial number).
db::SessionLockRequest lockRequest(const db::Subject& subject, const SessionOptions& options) {
    db::SessionLockRequest r;
    r.subject_id = subject.id;
    r.subject_code = subject.code;
    for (const std::uint32_t serial : options.expected_serials) {
        if (serial != 0) r.drive_serials.push_back(serial);
    }
    return r;
}

// The consumers' side of the feed: who asked for a stop written into each event, then the
// metrics, the plots and the CSV (services/session/session_consumers.h).
FeedCallbacks consumerCallbacks(SessionConsumers& consumers, SessionControl& control) {
    FeedCallbacks c;
    c.annotate = [&control](SessionEvent& e) { annotateStop(e, control); };
    c.on_event = [&consumers](const SessionEvent& e) { consumers.onEvent(e); };
    c.on_sample = [&consumers](const TelemetrySample& s) { consumers.onSample(s); };
    return c;
}

// A free-running session that nobody records runs on the caller's thread: the same loop,
// the same supervision, cycle after cycle, drained every `kInlineDrainCycles` (or half the
// ring) so that nothing is dropped, with no thread hand-off. Twice as fast on two cores.
constexpr std::uint64_t kInlineDrainCycles = 1024;

// An assessment whose last stretch ended before its longest plan: its end, claimed once.
void endFinishedAssessment(Assembly& a, SessionControl& control, bool& sent) {
    if (sent || a.assessment.protocol == nullptr || !a.assessment.protocol->finished()) return;
    sent = control.stop(db::StopCause::AssessmentDone);
}

void runInline(SessionLoop& loop, Assembly& a, SessionControl& control, RecordingFeed& feed,
               std::size_t capacity) {
    const std::uint64_t every =
        std::max<std::uint64_t>(1, std::min<std::uint64_t>(kInlineDrainCycles, capacity / 2));
    loop.prepare();  // throws with the reason when the drives or the posture are not ready
    std::uint64_t n = 0;
    bool assessment_ended = false;
    while (loop.cycle()) {
        endFinishedAssessment(a, control, assessment_ended);
        if (++n % every == 0) {
            control.publishState(loop.state());
            feed.drain();
        }
    }
}

// Runs the loop until it ends: on its real-time thread, this thread beating the watchdog,
// publishing the state, draining the rings through the feed (the consumers first, then the
// recorder) and stopping the session smoothly when recording fails; or inline (free-running,
// not recorded).
SessionReport supervise(Assembly& a, const ResolvedRun& run, Controller& controller,
                        SessionControl& control, TelemetryRing& telemetry, EventRing& events,
                        RecordingFeed& feed) {
    std::optional<CommissioningRecord> report_commissioning;
    if (a.home) {
        report_commissioning = commission(a, run, control);
    } else if (a.held && a.backend.attach_subject) {
        // The caller's bench, homed before: the run's subject is strapped in now.
        a.backend.attach_subject(run.plant.subject);
    }
    const bool inline_run = !a.params.realtime && !feed.recorded();
    if (inline_run) a.params.wait_for_consumers = false;  // it is its own consumer
    SessionLoop loop(a.loopHardware(), controller, *a.trajectory, a.duration, a.params, telemetry,
                     events, control.mailbox(), a.backend.injector, a.plan);
    loop.setHold(armHoldFor(run.plant, a.params.hold));
    SessionRunner runner(loop, a.params);
    const auto drain = [&] { feed.drain(); };
    const auto start = std::chrono::steady_clock::now();
    if (inline_run) {
        try {
            runInline(loop, a, control, feed, a.params.telemetry_capacity);
        } catch (...) {
            drain();
            control.publishState(loop.state());
            throw;
        }
    }
    try {
        if (!inline_run) runner.start();  // throws when the drives or the posture are not ready
    } catch (...) {
        drain();
        control.publishState(loop.state());
        throw;
    }
    bool stop_sent = false;
    bool assessment_ended = false;
    while (!inline_run && !runner.finished()) {
        control.mailbox().heartbeat();
        control.publishState(loop.state());
        control.publishPlannedDuration(a.planned());
        endFinishedAssessment(a, control, assessment_ended);
        drain();
        if (feed.failed() && !stop_sent) {
            // Without a record the session must not go on; a smooth stop is the safe end.
            stop_sent = control.stop(db::StopCause::RecordingFailed);
        }
        std::this_thread::sleep_for(kDrainInterval);
    }
    runner.join();
    a.backend.hardware->deactivate();
    drain();
    control.publishState(loop.state());

    SessionReport report;
    report.assessment = run.isAssessment();
    if (a.assessment.protocol != nullptr) report.segments = a.assessment.protocol->segments();
    report.planned = a.planned();
    report.commissioning = std::move(report_commissioning);
    report.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.loop = loop.result();
    report.realtime_setup =
        inline_run ? "free-running on the caller's thread (not paced)" : runner.realtimeReport();
    if (!inline_run) {
        report.realtime_priority = runner.realtimeSetup().priority;
        report.memory_locked = runner.realtimeSetup().memory_locked;
    }
    if (a.backend.can_counters) report.can = canCountersToJson(a.backend.can_counters());
    report.delta = run.config.nn_itsm.delta;
    report.torque_limits = a.backend.hardware->torqueLimits();
    const auto parameters = controller.parameters();
    report.final_parameters.assign(parameters.begin(), parameters.end());
    return report;
}

// What the consumers built, once they have seen everything.
void collect(SessionConsumers& consumers, SessionReport& report) {
    consumers.close();
    report.summary = consumers.summary();
    report.parameter_drift = consumers.parameterDrift();
    report.events = consumers.events();
}

// How it ended, once the consumers have seen every event (who asked for a stop, its tau).
void decideEnd(SessionReport& report, const SessionControl& control, SessionConsumers& consumers,
               double planned) {
    consumers.flushEvents();
    const SessionEnding end =
        sessionEnding(report.loop, control.effectiveStop(), consumers.exerciseEndTau(), planned);
    report.status = end.status;
    report.end_reason = end.reason;
    report.end_cause = end.cause;
    report.exercise = end.exercise;
}

nlohmann::json timingJson(const SessionReport& r) {
    nlohmann::json j = timingToJson(r.loop);
    j["wall_time_s"] = r.wall_time_s;
    j["realtime_setup"] = r.realtime_setup;
    j["realtime_scheduling"] = r.realtime_priority > 0;  // kept with the row (issue 27)
    j["realtime_priority"] = r.realtime_priority;
    j["memory_locked"] = r.memory_locked;
    if (!r.can.is_null()) j["can"] = r.can;  // the session row keeps the bus's health too
    return j;
}

}  // namespace

SessionReport runSession(const ResolvedRun& run, Controller& controller,
                         const SessionOptions& options, SessionControl& control,
                         SessionListener* listener) {
    Assembly a = assemble(run, controller, options, listener);
    // Inline (free-running): drained every kInlineDrainCycles, so a ring of twice that is
    // plenty; a 65 k-sample ring would only cost page faults (31 MB touched once).
    const std::size_t capacity =
        options.realtime
            ? a.params.telemetry_capacity
            : std::min<std::size_t>(a.params.telemetry_capacity, 2 * kInlineDrainCycles);
    a.params.telemetry_capacity = capacity;
    TelemetryRing telemetry(capacity);
    EventRing events(a.params.event_capacity);
    SessionReport report;
    try {
        RecordingFeed feed(telemetry, events, consumerCallbacks(*a.consumers, control));
        report = supervise(a, run, controller, control, telemetry, events, feed);
    } catch (const std::exception& e) {
        a.consumers->close();
        throw std::runtime_error(fmt::format("the session could not start: {}", e.what()));
    }
    collect(*a.consumers, report);
    decideEnd(report, control, *a.consumers, report.planned);
    return report;
}

RecordedReport runRecordedSession(db::Database& database, const StoredRun& stored,
                                  const db::WeightsChoice& weights, Controller& controller,
                                  const SessionOptions& options, SessionControl& control,
                                  SessionListener* listener) {
    const ResolvedRun& run = stored.run;
    const SessionOptions commissioned = withCommissionedDrives(database, options);
    // Before anything is opened or enabled: on a clinic server, refused while the subject or
    // a drive is in a session elsewhere; held until the session has ended.
    const db::SessionLockRequest lock_request = lockRequest(stored.subject, commissioned);
    const db::SessionLocks locks = db::SessionLocks::take(database.connection(), lock_request);
    Assembly a = assemble(run, controller, commissioned, listener);
    TelemetryRing telemetry(a.params.telemetry_capacity);
    EventRing events(a.params.event_capacity);

    SessionRequest request;
    request.subject = stored.subject;
    request.exercise = stored.exercise;
    request.config_snapshot = configSnapshot(run, options);
    request.backend = options.backend;
    request.realtime = options.realtime;
    request.weights = weights;
    request.user = options.user;
    request.kind = run.isAssessment() ? db::SessionKind::Assessment : db::SessionKind::Exercise;
    // A paced session never waits on the disk (this thread beats the loop's watchdog): the
    // recorder may fall as far behind as the ring would have held, then drops a second of log.
    // A free-running one waits, two chunks behind at most, so that its loop (which waits for
    // this thread) runs little ahead of what is stored and a failed recording stops it soon.
    request.recorder.wait_when_behind = !options.realtime;
    request.recorder.relock = lock_request;  // taken again if the server goes and comes back
    request.recorder.max_pending_chunks =
        options.realtime ? std::max<std::size_t>(
                               4, a.params.telemetry_capacity / request.recorder.samples_per_chunk)
                         : 2;
    SessionConsumers& consumers = *a.consumers;
    request.feed = consumerCallbacks(consumers, control);

    RecordedReport out;
    const SessionBody body = [&](Controller& c, TelemetryRing& t, EventRing& e,
                                 RecordingFeed& feed) {
        if (listener != nullptr) listener->onSessionOpened(feed.sessionId());
        out.session = supervise(a, run, c, control, t, e, feed);
        SessionOutcome outcome;
        outcome.status =
            out.session.aborted() ? db::SessionStatus::Aborted : db::SessionStatus::Completed;
        outcome.timing_json = timingJson(out.session).dump();
        SessionReport& r = out.session;
        outcome.metrics_after_recording = [&consumers, &r] {
            return summaryToJson(consumers.summary(), r.delta, r.torque_limits).dump();
        };
        // Decided once the feed has passed every event on (the stop's cause and tau).
        outcome.end_after_recording = [&r, &control, &consumers](SessionOutcome& o) {
            decideEnd(r, control, consumers, r.planned);
            o.status = r.status;
            o.end_reason = r.end_reason;
            o.end_cause = r.end_cause;
            o.exercise = r.exercise;
        };
        return outcome;
    };
    out.recorded = recordSession(database, request, controller, telemetry, events, body);
    collect(consumers, out.session);
    return out;
}

nlohmann::json SessionReport::toJson(const ResolvedRun& run, const SessionOptions& options,
                                     const Controller& controller) const {
    nlohmann::json j = summaryToJson(summary, delta, torque_limits);
    j["command"] = options.command;
    j["backend"] = options.backend;
    j["realtime"] = options.realtime;
    j["realtime_setup"] = realtime_setup;
    j["subject"] = run.subject.label;
    j["exercise"] = run.exercise.name;
    j["controller"] = std::string(controller.kind());
    j["plant"] = plantKindName(run.plant.kind);
    j["trajectory"] = run.line_trajectory ? "line" : "exercise";
    if (run.plant.kind == PlantKind::PayloadArm) j["payload"] = run.plant.payload_arm.payload;
    j["final_parameters"] = final_parameters;
    j["parameter_drift_from_s"] = run.drift_from;
    j["parameter_drift_per_s"] = parameter_drift;
    j["seed"] = run.seed;
    j["velocity_noise"] = run.config.plant.sensor.velocity_noise_sigma;
    j["period_s"] = run.config.period;
    // As the database words it: completed, stopped, ended_early, aborted.
    j["final_state"] = db::toString(status);
    j["exercise_delivered_s"] = exercise.delivered;
    j["exercise_planned_s"] = exercise.planned;
    j["approach"] = {{"used", loop.approach_time > 0.0}, {"duration_s", loop.approach_time}};
    j["hold"] = {{"used", loop.hold_used},
                 {"released_at_s", std::isnan(loop.hold_released_at)
                                       ? nlohmann::json(nullptr)
                                       : nlohmann::json(loop.hold_released_at)}};
    j["enable_time_s"] = loop.enable_time;
    j["commissioning"] = commissioning ? commissioning->toJson() : nlohmann::json(nullptr);
    j["end_reason"] = end_reason;
    j["events"] = events;
    j["timing"] = timingJson(*this);
    j["can"] = can;
    j["cycles"] = loop.cycles;
    j["telemetry_dropped"] = loop.telemetry_dropped;
    j["events_dropped"] = loop.events_dropped;
    j["wall_time_s"] = wall_time_s;
    j["realtime_factor"] = wall_time_s > 0.0 ? summary.duration / wall_time_s : 0.0;
    return j;
}

}  // namespace exo::services
