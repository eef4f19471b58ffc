#pragma once
// Session rows: what ran (snapshots of the exercise and of the controller, plant and
// drive parameters), on what, when, how it ended. The log is in telemetry_log.h.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/audit_user.h"
#include "db/connection.h"

namespace exo::db {

// EndedEarly: a fault or the application itself ended the exercise with the smooth stop (back
// at rest). Stopped (schema 11): the therapist's Stop before the planned end (back at rest).
enum class SessionStatus { Running, Completed, Aborted, Interrupted, EndedEarly, Stopped };

const char* toString(SessionStatus status) noexcept;
// Throws DbError for a text that is none of running, completed, aborted, interrupted,
// ended_early, stopped.
SessionStatus parseSessionStatus(const std::string& text);
// Whether the loop ran as it should to the end it was given (completed, or stopped by the
// therapist): the sessions whose learned weights are offered next time.
constexpr bool ranToItsEnd(SessionStatus s) {
    return s == SessionStatus::Completed || s == SessionStatus::Stopped;
}

// What a session is for (schema 8): an ordinary exercise, or the passive stretch assessment
// that measures the patient's joint impedance (db/impedance_repository.h).
enum class SessionKind { Exercise, Assessment };

const char* toString(SessionKind kind) noexcept;
// Throws DbError for a text that is neither exercise nor assessment.
SessionKind parseSessionKind(const std::string& text);

// How a session ended, as data (schema 6), for the GUI and the reports to word in the
// user's language; end_reason keeps the English text (the CLI, and older rows, which have
// no code and are shown as stored).
enum class EndCode : int {
    Completed = 1,        // the exercise ran (or was stopped) and the arm is at rest
    SafeState = 2,        // an event (event_code, t, joint, values) put it in the safe state
    EndedEarly = 3,       // a timing event ended the exercise; the arm returned to rest
    RecordingFailed = 4,  // the recorder failed (the text says why): ended early
    RuntimeFailed = 5,    // the runtime failed or could not start (the text says why)
    Interrupted = 6,      // the program ended while it ran; value1: the log's last t (s)
    // Schema 11. t: the exercise's clock tau at the stop; value1: s of exercise delivered,
    // value2: s planned.
    Stopped = 7,       // the therapist's Stop (the button, the CLI, --inject stop@S)
    WindowSilent = 8,  // the application window stopped responding: ended early
    Quit = 9,          // the application was closed during the session: ended early
};

struct EndCause {
    EndCode code = EndCode::Completed;
    int event_code = 0;  // exo::EventCode, for SafeState and EndedEarly
    double t = 0.0;      // s, the event's time: its exercise clock tau from schema 11 (t before)
    std::optional<int> joint;
    double value1 = 0.0;  // the event's values; Completed: the cycles run
    double value2 = 0.0;

    EndCause() = default;
    explicit EndCause(EndCode c) : code(c) {}
};

struct SessionStart {
    std::int64_t subject_id = 0;
    std::optional<std::int64_t> exercise_id;
    std::string exercise_name;
    std::string exercise_snapshot;  // YAML (the exercise file format)
    std::string controller_kind;
    std::string config_snapshot;  // YAML: controller, plant, drive parameters
    std::string backend;
    bool realtime = false;
    std::optional<std::int64_t> initial_weights_id;  // the learned set it started from
    std::int64_t user_id = kBeforeAccountsUserId;    // who runs it (schema 7)
    SessionKind kind = SessionKind::Exercise;
};

// The exercise's own clock tau reached and planned, s (schema 11): what the patient was given.
struct ExerciseTime {
    double delivered = 0.0;
    double planned = 0.0;
};

struct SessionEnd {
    SessionStatus status = SessionStatus::Completed;
    std::string end_reason;
    std::string timing_json;   // JSON object
    std::string metrics_json;  // JSON object
    std::optional<EndCause> end_cause;
    std::optional<ExerciseTime> exercise;
};

struct SessionRecord {
    std::int64_t id = 0;
    std::int64_t subject_id = 0;
    std::string subject_code;
    std::optional<std::int64_t> exercise_id;
    std::string exercise_name;
    std::string exercise_snapshot;
    std::string controller_kind;
    std::string config_snapshot;
    std::string backend;
    bool realtime = false;
    std::string started_at;
    std::optional<std::string> ended_at;
    SessionStatus status = SessionStatus::Running;
    std::optional<std::string> end_reason;
    std::optional<EndCause> end_cause;  // none before schema 6 (and for imported rescues)
    std::optional<std::string> timing_json;
    std::optional<std::string> metrics_json;
    std::optional<std::int64_t> initial_weights_id;
    std::string note;  // the therapist's, written after the session
    // Who ran it (schema 7; sessions from before accounts name the pseudo-user).
    std::int64_t user_id = kBeforeAccountsUserId;
    std::string user_name;
    std::string user_display_name;
    std::optional<std::string> station;  // where it ran (db::stationName()); none before schema 14
    SessionKind kind = SessionKind::Exercise;  // rows before schema 8: Exercise
    std::optional<ExerciseTime> exercise;      // none before schema 11
};

class SessionRepository {
  public:
    explicit SessionRepository(Connection& connection) : c_(connection) {}

    // A new row, status running, owned by this process; returns its id.
    std::int64_t begin(const SessionStart& start);
    // Throws DbError when the session is unknown or no longer running.
    void finish(std::int64_t id, const SessionEnd& end);
    std::vector<SessionRecord> list() const;
    // One subject's sessions, newest first.
    std::vector<SessionRecord> listForSubject(std::int64_t subject_id) const;
    std::optional<SessionRecord> find(std::int64_t id) const;
    // Throws ValidationError when there is no such session.
    SessionRecord get(std::int64_t id) const;
    // The therapist's note (any text, empty clears it), at any status. Throws
    // ValidationError when there is no such session.
    void setNote(std::int64_t id, const std::string& text);

  private:
    Connection& c_;
};

// Sessions left `running` by a process that is gone (crash, SIGKILL, power cut) become
// `interrupted`, with what was committed kept. Returns how many.
int markRunningSessionsInterrupted(Connection& connection);

}  // namespace exo::db
