#include "db/session_repository.h"

#include <cerrno>
#include <fstream>

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include "db/db_error.h"
#include "db/end_cause_columns.h"
#include "db/session_audit.h"
#include "db/session_locks.h"
#include "db/sql_dialect.h"
#include "db/statement.h"
#include "db/station_name.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

constexpr const char* kSelect =
    "SELECT s.id, s.subject_id, subj.code, s.exercise_id, s.exercise_name, s.exercise_snapshot, "
    "s.controller_kind, s.config_snapshot, s.backend, s.realtime, s.started_at, s.ended_at, "
    "s.status, s.end_reason, s.timing_json, s.metrics_json, s.initial_weights_id, s.note, "
    "s.end_code, s.end_event, s.end_t, s.end_joint, s.end_value1, s.end_value2, "
    "coalesce(s.user_id, 0), coalesce(a.user_name, ''), coalesce(a.display_name, ''), s.kind, "
    "s.exercise_delivered_s, s.exercise_planned_s, s.station "
    "FROM session s JOIN subject subj ON subj.id = s.subject_id "
    "LEFT JOIN account a ON a.id = s.user_id ";

// Columns 18 to 23 of kSelect are the end cause (db/end_cause_columns.h).
constexpr int kEndCauseColumn = 18;

SessionRecord readSession(const Statement& st) {
    SessionRecord r;
    r.id = st.getInt(0);
    r.subject_id = st.getInt(1);
    r.subject_code = st.getText(2);
    r.exercise_id = st.getOptionalInt(3);
    r.exercise_name = st.getText(4);
    r.exercise_snapshot = st.getText(5);
    r.controller_kind = st.getText(6);
    r.config_snapshot = st.getText(7);
    r.backend = st.getText(8);
    r.realtime = st.getInt(9) != 0;
    r.started_at = st.getText(10);
    r.ended_at = st.getOptionalText(11);
    r.status = parseSessionStatus(st.getText(12));
    r.end_reason = st.getOptionalText(13);
    r.timing_json = st.getOptionalText(14);
    r.metrics_json = st.getOptionalText(15);
    r.initial_weights_id = st.getOptionalInt(16);
    r.note = st.getText(17);
    r.end_cause = readEndCause(st, kEndCauseColumn);
    r.user_id = st.getInt(24);
    r.user_name = st.getText(25);
    r.user_display_name = st.getText(26);
    r.kind = parseSessionKind(st.getText(27));
    const auto delivered = st.getOptionalDouble(28), planned = st.getOptionalDouble(29);
    if (delivered && planned) r.exercise = ExerciseTime{*delivered, *planned};
    r.station = st.getOptionalText(30);
    return r;
}

// Changes at each boot: a pid recorded before a reboot says nothing about now.
std::string bootId() {
    std::ifstream in("/proc/sys/kernel/random/boot_id");
    std::string id;
    std::getline(in, id);
    return id;
}

bool processIsAlive(std::int64_t pid) {
    if (pid <= 0) return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

const char* toString(SessionStatus status) noexcept {
    switch (status) {
        case SessionStatus::Running:
            return "running";
        case SessionStatus::Completed:
            return "completed";
        case SessionStatus::Aborted:
            return "aborted";
        case SessionStatus::Interrupted:
            return "interrupted";
        case SessionStatus::EndedEarly:
            return "ended_early";
        case SessionStatus::Stopped:
            return "stopped";
    }
    return "unknown";
}

SessionStatus parseSessionStatus(const std::string& text) {
    for (auto s : {SessionStatus::Running, SessionStatus::Completed, SessionStatus::Aborted,
                   SessionStatus::Interrupted, SessionStatus::EndedEarly, SessionStatus::Stopped}) {
        if (text == toString(s)) return s;
    }
    throw DbError(
        fmt::format("unknown session status '{}' (expected running, completed, "
                    "aborted, interrupted, ended_early or stopped)",
                    text));
}

const char* toString(SessionKind kind) noexcept {
    return kind == SessionKind::Assessment ? "assessment" : "exercise";
}

SessionKind parseSessionKind(const std::string& text) {
    for (auto k : {SessionKind::Exercise, SessionKind::Assessment}) {
        if (text == toString(k)) return k;
    }
    throw DbError(fmt::format("unknown session kind '{}' (expected exercise or assessment)", text));
}

std::int64_t SessionRepository::begin(const SessionStart& s) {
    Statement st = c_.prepare(
        "INSERT INTO session (subject_id, exercise_id, exercise_name, exercise_snapshot, "
        "controller_kind, config_snapshot, backend, realtime, status, initial_weights_id, "
        "owner_pid, owner_boot_id, user_id, kind, station) VALUES (?, ?, ?, ?, ?, ?, ?, ?, "
        "'running', ?, ?, ?, ?, ?, ?)");
    st.bind(1, s.subject_id).bind(2, s.exercise_id).bind(3, s.exercise_name);
    st.bind(4, s.exercise_snapshot).bind(5, s.controller_kind).bind(6, s.config_snapshot);
    st.bind(7, s.backend).bind(8, s.realtime ? 1 : 0).bind(9, s.initial_weights_id);
    st.bind(10, static_cast<std::int64_t>(::getpid())).bind(11, bootId()).bind(12, s.user_id);
    st.bind(13, toString(s.kind)).bind(14, stationName()).run();
    return c_.lastInsertId();
}

void SessionRepository::finish(std::int64_t id, const SessionEnd& end) {
    if (end.status == SessionStatus::Running) {
        throw DbError(fmt::format("session {}: cannot finish with status 'running'", id));
    }
    Statement st = c_.prepare(fmt::format(
        "UPDATE session SET status = ?, end_reason = ?, timing_json = ?, metrics_json = ?, "
        "end_code = ?, end_event = ?, end_t = ?, end_joint = ?, end_value1 = ?, end_value2 = ?, "
        "exercise_delivered_s = ?, exercise_planned_s = ?, "
        "ended_at = {} WHERE id = ? AND status = 'running'",
        utcNowSql(c_)));
    st.bind(1, toString(end.status)).bind(2, end.end_reason);
    st.bind(3, end.timing_json.empty() ? "{}" : end.timing_json);
    st.bind(4, end.metrics_json.empty() ? "{}" : end.metrics_json);
    bindEndCause(st, 5, end.end_cause);
    if (end.exercise) st.bind(11, end.exercise->delivered).bind(12, end.exercise->planned);
    st.bind(13, id).run();
    if (c_.changes() != 1) {
        throw DbError(fmt::format("database '{}': session {} is unknown or no longer running",
                                  c_.path(), id));
    }
}

std::vector<SessionRecord> SessionRepository::list() const {
    Statement st = c_.prepare(std::string(kSelect) + "ORDER BY s.id");
    std::vector<SessionRecord> out;
    while (st.step()) out.push_back(readSession(st));
    return out;
}

std::vector<SessionRecord> SessionRepository::listForSubject(std::int64_t subject_id) const {
    // One indexed read (session_by_subject), not a scan filtered here.
    Statement st = c_.prepare(std::string(kSelect) + "WHERE s.subject_id = ? ORDER BY s.id DESC");
    st.bind(1, subject_id);
    std::vector<SessionRecord> out;
    while (st.step()) out.push_back(readSession(st));
    return out;
}

std::optional<SessionRecord> SessionRepository::find(std::int64_t id) const {
    Statement st = c_.prepare(std::string(kSelect) + "WHERE s.id = ?");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return readSession(st);
}

SessionRecord SessionRepository::get(std::int64_t id) const {
    auto r = find(id);
    if (!r)
        throw ValidationError(
            fmt::format("no session with id {} (see `exorehab-cli session list`)", id));
    return *r;
}

void SessionRepository::setNote(std::int64_t id, const std::string& text) {
    Statement st = c_.prepare("UPDATE session SET note = ? WHERE id = ?");
    st.bind(1, text).bind(2, id).run();
    if (c_.changes() != 1)
        throw ValidationError(
            fmt::format("no session with id {}: the note was not saved (see `exorehab-cli "
                        "session list`)",
                        id));
}

int markRunningSessionsInterrupted(Connection& c) {
    const std::string this_boot = bootId();
    std::vector<std::int64_t> orphans;
    {
        Statement st = c.prepare(
            "SELECT id, owner_pid, owner_boot_id, subject_id FROM session WHERE status = "
            "'running'");
        while (st.step()) {
            const auto pid = st.getOptionalInt(1);
            const auto boot = st.getOptionalText(2);
            // On a server the owner may be another station, whose pid means nothing here: it
            // is alive while its connection holds the subject's lock (db/session_locks.h).
            const bool owner_alive =
                c.isServer() ? subjectLockHeld(c, st.getInt(3))
                             : pid && boot && *boot == this_boot && processIsAlive(*pid);
            if (!owner_alive) orphans.push_back(st.getInt(0));
        }
    }
    Statement mark = c.prepare(fmt::format(
        "UPDATE session SET status = 'interrupted', end_code = ?, end_value1 = coalesce((SELECT "
        "max(t_last) FROM telemetry_chunk WHERE session_id = session.id), 0), end_reason = "
        "'the program ended while the session ran (crash, kill or power cut); the log holds "
        "what was committed, up to t = ' || {} || ' s' "
        "WHERE id = ? AND status = 'running'",
        fixed3Sql(c,
                  "coalesce((SELECT max(t_last) FROM telemetry_chunk WHERE session_id = "
                  "session.id), 0)")));
    SessionRepository sessions(c);
    for (auto id : orphans) {
        // The end's audit row, which the dead process could not write, with the mark itself.
        Transaction tx(c);
        mark.reset();
        mark.bind(1, static_cast<std::int64_t>(EndCode::Interrupted)).bind(2, id).run();
        const SessionRecord r = sessions.get(id);
        auditSessionEnd(c, SessionAudit{AuditUser{r.user_id, r.user_name}, r.subject_code}, id,
                        toString(r.status), r.end_reason.value_or(""), nullptr);
        tx.commit();
    }
    return static_cast<int>(orphans.size());
}

}  // namespace exo::db
