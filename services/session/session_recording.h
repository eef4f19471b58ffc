#pragma once
// A recorded session's order of steps, owned here and nowhere else: pick the weights it
// starts from, open its row, run it while the recorder stores what the feed hands it, close
// the row with status, reason, timing and metrics, and store what the controller learned.
// db/ only stores (a session row, its chunks, a weight set); nothing there calls back up.
// The runtime itself comes in as `SessionBody`, so the same function serves the supervised
// real-time runtime (session_service.cpp), the headless simulation and the tests.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.h"
#include "db/audit_user.h"
#include "db/database.h"
#include "db/exercise_repository.h"
#include "db/rescue_import.h"
#include "db/session_recorder.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/weights_choice.h"
#include "db/weights_repository.h"
#include "services/session/recording_feed.h"

namespace exo::services {

struct SessionRequest {
    db::Subject subject;  // stored (id set)
    db::ExerciseRecord exercise;
    std::string config_snapshot;  // YAML: controller, plant, drive parameters
    std::string backend;
    bool realtime = false;
    db::WeightsChoice weights;  // the learned set it starts from (default: scratch)
    db::AuditUser user;         // who runs it: the session's row and its audit rows name them
    db::SessionKind kind = db::SessionKind::Exercise;
    db::RecorderOptions recorder;
    FeedCallbacks feed;  // the live consumers, who see each sample before it is stored
};

// What the runtime reports when it has stopped (it must have stopped producing).
struct SessionOutcome {
    db::SessionStatus status = db::SessionStatus::Completed;  // how the runtime ended it
    std::string end_reason;
    std::optional<db::EndCause> end_cause;     // end_reason as data
    std::optional<db::ExerciseTime> exercise;  // tau delivered and planned
    std::string timing_json;                   // JSON object
    std::string metrics_json;                  // JSON object
    // When set, replaces metrics_json and is called once the feed has drained the rings:
    // for metrics the feed's on_sample builds.
    std::function<std::string()> metrics_after_recording;
    // When set, called once the feed has drained the rings, before the row is closed: for
    // an end decided from what the feed's on_event saw (who asked for a stop, its tau).
    std::function<void(SessionOutcome&)> end_after_recording;
};

// Runs the session: pushes into the rings, drains them through `feed` (whatever it leaves
// is drained after it returns), polls feed.failed() and stops the session safely when it
// turns true. An exception from it aborts the session with its message.
using SessionBody =
    std::function<SessionOutcome(Controller&, TelemetryRing&, EventRing&, RecordingFeed& feed)>;

struct RecordedSession {
    std::int64_t session_id = 0;
    db::SessionStatus status = db::SessionStatus::Completed;
    std::string end_reason;
    std::optional<db::EndCause> end_cause;
    std::optional<db::WeightsRecord> initial_weights;   // what it started from
    std::vector<std::string> weights_refused;           // newer sets that do not fit, and why
    std::vector<db::WeightsRecord> weights_unfinished;  // newer sets of unfinished sessions
    // What it learned, kept whatever the end (only a completed or stopped session's set is
    // offered by default); none when a value was not finite, with why in weights_not_saved,
    // and none for an assessment, whose fixed-gain controller learns nothing.
    std::optional<db::WeightsRecord> saved_weights;
    std::string weights_not_saved;
    db::RecorderStats recorder;
    // When the database file was removed or replaced during the session: the rescue file
    // that keeps it (its log, events, end and learned weights), empty when none could be made.
    bool file_moved = false;
    std::string rescue_path;
    // On a clinic server: when the server went away while the session ran, the session went
    // on; from then its log, events, end and learned weights are in the rescue file
    // (rescue_path), for the server once it is back (services/records/pending_rescues.h).
    db::ServerLoss server_loss;
    // After such a session (runRecordedSessionAndEstimate): the rescue imported into the
    // server, back by then; or why it was not (it waits in the station's data folder).
    std::optional<db::RescueImport> rescue_imported;
    std::string rescue_not_imported;
    // Not empty when the session ran but its row could not be closed in the file (a full disk,
    // a failing write): why, in English. Its end, learned weights and log then went into the
    // rescue file (rescue_path, empty when even that failed); its row shows as interrupted,
    // with its log, on the next start.
    std::string close_error;
};

// Throws DbError when the session cannot be opened in the file. A session that ran but cannot
// be closed is not lost: RecordedSession::close_error says why and its end and learned weights
// are kept in a rescue file (its row shows as `interrupted` on the next open). A recorder that
// fails ends the session ended_early (the runtime stops it smoothly), unless the runtime
// aborted it. When the file is removed or replaced while the session runs, the session ends so
// and whatever it recorded goes into a rescue file (RecordedSession::rescue_path), never into
// the lost file. When a clinic server goes away, the session goes on into a rescue file
// (RecordedSession::server_loss).
RecordedSession recordSession(db::Database& db, const SessionRequest& request,
                              Controller& controller, TelemetryRing& telemetry, EventRing& events,
                              const SessionBody& body);

}  // namespace exo::services
