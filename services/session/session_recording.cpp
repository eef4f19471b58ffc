#include "services/session/session_recording.h"

#include <exception>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/db_error.h"
#include "db/exercise_snapshot.h"
#include "db/transaction.h"

namespace exo::services {

using namespace db;  // the stores this sequence calls, in its order

namespace {

void startFromChosenWeights(Database& db, const SessionRequest& request, Controller& controller,
                            RecordedSession& out) {
    WeightsPick pick = pickWeights(db.connection(), request.subject, controller, request.weights);
    out.weights_refused = std::move(pick.refused);
    out.weights_unfinished = std::move(pick.unfinished);
    if (!pick.record) return;
    try {
        controller.loadLearnedState(pick.record->blob);
    } catch (const std::exception& e) {
        throw DbError(
            fmt::format("learned weights version {} of subject {} could not be loaded: "
                        "{}; start from scratch or from another session's weights",
                        pick.record->version, request.subject.code, e.what()));
    }
    out.initial_weights = std::move(pick.record);
}

// The runtime's timing figures with the recorder's added under "recorder".
std::string timingWithRecorder(const std::string& timing_json, const RecorderStats& s,
                               const ServerLoss& loss) {
    nlohmann::json j = timing_json.empty() ? nlohmann::json::object()
                                           : nlohmann::json::parse(timing_json, nullptr, false);
    if (!j.is_object()) j = nlohmann::json{{"runtime_timing_unparsable", timing_json}};
    j["recorder"] = {{"samples_written", s.samples_written},
                     {"chunks_written", s.chunks_written},
                     {"events_written", s.events_written},
                     {"samples_lost", s.samples_lost},
                     {"telemetry_dropped", s.telemetry_dropped}};
    if (s.chunks_rescued > 0 || s.samples_rescued > 0) {
        j["recorder"]["samples_rescued"] = s.samples_rescued;
        j["recorder"]["chunks_rescued"] = s.chunks_rescued;
    }
    if (loss.lost) {
        j["server_lost"] = {{"at_t", loss.at_t}, {"reason", loss.reason}, {"back", loss.back}};
        if (loss.back) {
            j["server_lost"]["back_at_t"] = loss.back_at_t;
            j["server_lost"]["locks_taken_again"] = loss.relocked;
            if (!loss.relock_refused.empty())
                j["server_lost"]["locks_refused"] = loss.relock_refused;
        }
    }
    return j.dump();
}

// The session's end and what it learned, in the rescue file instead of the lost database.
void finishInRescue(RescueFile& rescue, const SessionEnd& end, const Controller& controller,
                    std::int64_t session_id, bool keeps_weights) {
    try {
        rescue.finish(end);
        const auto blob = controller.saveLearnedState();
        if (keeps_weights && nonFiniteWeights(blob).empty())
            rescue.saveWeights(controller.kind(), blob);
    } catch (const DbError& e) {
        throw DbError(fmt::format("session {} ({}): its end and learned weights could not be "
                                  "written to the rescue file '{}': {}",
                                  session_id, end.end_reason, rescue.path(), e.what()),
                      e.sqliteCode());
    }
}

// A session that ran but could not be closed in the file: its end, what it learned and its log
// in a rescue file beside it, so that nothing of it is lost (db import-rescue brings it back).
// `keep_weights`: false for an assessment, whose fixed-gain controller learned nothing.
void keepInRescue(Database& db, const RescueHeader& header, const SessionEnd& end,
                  const Controller& controller, RecordedSession& out, bool keep_weights) {
    const std::string path = rescuePathFor(db.path(), out.session_id);
    try {
        RescueFile rescue(path, header, out.close_error);
        // A server keeps what it committed (and may be gone now): only the end and the
        // weights are rescued, to close its row there (db/rescue_import.h).
        if (!db.connection().isServer()) rescue.copyCommitted(db.connection(), out.session_id);
        finishInRescue(rescue, end, controller, out.session_id, keep_weights);
        out.rescue_path = rescue.path();
    } catch (const DbError& e) {
        out.close_error +=
            fmt::format("; nor could the rescue file '{}' be written: {}", path, e.what());
    }
}

}  // namespace

RecordedSession recordSession(db::Database& db, const SessionRequest& request,
                              Controller& controller, TelemetryRing& telemetry, EventRing& events,
                              const SessionBody& body) {
    if (request.subject.id <= 0) throw DbError("recordSession: the subject must be stored first");
    if (request.subject.archived) {
        throw ValidationError(
            fmt::format("subject '{}' is archived: no new sessions (unarchive it first)",
                        request.subject.code));
    }
    RecordedSession out;
    startFromChosenWeights(db, request, controller, out);

    SessionStart start;
    start.subject_id = request.subject.id;
    if (request.exercise.id > 0) start.exercise_id = request.exercise.id;
    start.exercise_name = request.exercise.exercise.name;
    start.exercise_snapshot = exerciseSnapshotYaml(request.exercise);
    start.controller_kind = std::string(controller.kind());
    start.config_snapshot = request.config_snapshot;
    start.backend = request.backend;
    start.realtime = request.realtime;
    start.kind = request.kind;
    if (out.initial_weights) start.initial_weights_id = out.initial_weights->id;
    start.user_id = request.user.id;
    const SessionAudit who{request.user, request.subject.code};
    SessionRepository sessions(db.connection());
    {
        Transaction tx(db.connection());
        out.session_id = sessions.begin(start);
        auditSessionStart(db.connection(), who, out.session_id, start.exercise_name,
                          start.controller_kind, start.backend,
                          out.initial_weights ? &*out.initial_weights : nullptr);
        tx.commit();
    }

    RecorderOptions recorder_options = request.recorder;
    recorder_options.rescue =
        RescueHeader{request.subject, start, db.path(), out.session_id, request.user.name};
    recorder_options.audit = who;
    recorder_options.go_on_when_server_lost = db.connection().isServer();
    SessionOutcome outcome;
    RescueFile* rescue = nullptr;
    std::unique_ptr<SessionRecorder> recorder_owner;  // keeps its rescue file to the end
    {
        recorder_owner = std::make_unique<SessionRecorder>(db.openAnotherConnection(),
                                                           out.session_id, recorder_options);
        SessionRecorder& recorder = *recorder_owner;
        RecordingFeed feed(telemetry, events, request.feed, &recorder);
        recorder.start();
        try {
            outcome = body(controller, telemetry, events, feed);
        } catch (const std::exception& e) {
            outcome.status = SessionStatus::Aborted;
            outcome.end_reason = fmt::format("the runtime failed: {}", e.what());
            outcome.end_cause = EndCause(EndCode::RuntimeFailed);
        }
        feed.drain();  // what the runtime left in the rings
        recorder.stop();
        out.recorder = feed.stats();
        // Moved after the last commit: the main connection still reads the old inode.
        if (!recorder.failed() && db.connection().fileHasMoved()) {
            recorder.rescueAfterStop(db.connection());
            out.recorder = feed.stats();
        }
        out.file_moved = recorder.fileMoved();
        out.server_loss = recorder.serverLoss();
        rescue = recorder.rescue();
        if (outcome.metrics_after_recording)
            outcome.metrics_json = outcome.metrics_after_recording();
        if (outcome.end_after_recording) outcome.end_after_recording(outcome);
        if (recorder.failed()) {
            // A stop the application made itself: ended early, unless the loop had aborted.
            if (outcome.status != SessionStatus::Aborted) {
                outcome.status = SessionStatus::EndedEarly;
                if (!outcome.end_cause || outcome.end_cause->code != EndCode::RecordingFailed)
                    outcome.end_cause = EndCause(EndCode::RecordingFailed);
            }
            outcome.end_reason = outcome.end_reason.empty()
                                     ? recorder.failureReason()
                                     : outcome.end_reason + "; " + recorder.failureReason();
        }
    }
    if (outcome.status == SessionStatus::Running || outcome.status == SessionStatus::Interrupted) {
        outcome.status = SessionStatus::Aborted;  // the runtime must say how it ended
    }
    out.status = outcome.status;
    out.end_reason = outcome.end_reason;
    out.end_cause = outcome.end_cause;
    const SessionEnd end{outcome.status,
                         outcome.end_reason,
                         timingWithRecorder(outcome.timing_json, out.recorder, out.server_loss),
                         outcome.metrics_json,
                         outcome.end_cause,
                         outcome.exercise};
    if (out.file_moved || out.server_loss.lost) {
        // Nothing goes to the lost file: whoever opens the path again would not see it. A lost
        // server's session goes on in the rescue file to its end (the server may be back by
        // now, but the rest of its log is in the file: the import brings all of it).
        if (rescue != nullptr) {
            finishInRescue(*rescue, end, controller, out.session_id,
                           request.kind != SessionKind::Assessment);
            out.rescue_path = rescue->path();
        }
        return out;
    }
    bool closed = false;
    try {
        sessions.finish(out.session_id, end);
        closed = true;
        // Kept whatever the end; the lookup offers only a completed or stopped session's by
        // default (an aborted one may have adapted to a fault). A non-finite value is never
        // kept. An assessment's fixed-gain controller learns nothing: no set to keep.
        const auto blob = request.kind == SessionKind::Assessment ? std::vector<std::uint8_t>{}
                                                                  : controller.saveLearnedState();
        if (request.kind != SessionKind::Assessment) out.weights_not_saved = nonFiniteWeights(blob);
        if (request.kind != SessionKind::Assessment && out.weights_not_saved.empty()) {
            out.saved_weights =
                WeightsRepository(db.connection())
                    .save(request.subject.id, controller.kind(), blob, out.session_id);
        }
        auditSessionEnd(db.connection(), who, out.session_id, toString(outcome.status),
                        outcome.end_reason, out.saved_weights ? &*out.saved_weights : nullptr);
    } catch (const DbError& e) {
        out.close_error =
            closed ? fmt::format(
                         "session {} ({}: {}) was closed in the file, but what it learned "
                         "or its audit row could not be written: {}",
                         out.session_id, toString(outcome.status), outcome.end_reason, e.what())
                   : fmt::format(
                         "session {} ({}: {}) could not be closed in the file: {}; it "
                         "will show as interrupted, with its log, on the next start",
                         out.session_id, toString(outcome.status), outcome.end_reason, e.what());
        keepInRescue(db, *recorder_options.rescue, end, controller, out,
                     request.kind != SessionKind::Assessment);
    }
    return out;
}

}  // namespace exo::services
