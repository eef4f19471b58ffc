#include "db/rescue_import.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "db/account_repository.h"
#include "db/db_error.h"
#include "db/end_cause_columns.h"
#include "db/exercise_repository.h"
#include "db/exercise_snapshot.h"
#include "db/migrations.h"
#include "db/rescue_file.h"
#include "db/session_audit.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db/subject_repository.h"
#include "db/transaction.h"
#include "db/weights_repository.h"

namespace exo::db {
namespace {

constexpr const char* kWhatARescueIs =
    "a rescue file is the SQLite file `<database>.rescue-<session>-<time>.sqlite` that a "
    "session writes beside its database when the database file is removed or replaced while "
    "it runs";

}  // namespace

Connection openRescueFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw ValidationError(fmt::format("no rescue file '{}': {}", path, kWhatARescueIs));
    }
    Connection c(path, Connection::Mode::ReadOnly);
    std::int64_t id = 0;
    std::int64_t version = 0;
    try {
        id = c.queryInt("PRAGMA application_id");
        if (id == kRescueApplicationId) {
            version = c.queryInt("SELECT format_version FROM rescue");
        }
    } catch (const DbError& e) {
        throw ValidationError(
            fmt::format("'{}' is not a rescue file ({}): {}", path, e.what(), kWhatARescueIs));
    }
    if (id != kRescueApplicationId) {
        throw ValidationError(fmt::format(
            "'{}' is not a rescue file (SQLite application_id {:#010x}, a rescue file's is "
            "{:#010x}){}: {}",
            path, static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(kRescueApplicationId),
            id == kApplicationId ? "; it is an ExoRehab database" : "", kWhatARescueIs));
    }
    if (version > kRescueFormatVersion) {
        throw ValidationError(fmt::format(
            "rescue file '{}' has format version {}, newer than this build reads ({}): import "
            "it with a newer exorehab-cli",
            path, version, kRescueFormatVersion));
    }
    return c;
}

namespace {

Subject readSubject(Connection& c) {
    Statement st = c.prepare(
        "SELECT code, sex, birth_year, body_mass_kg, height_m, dominant_side, rom_shoulder_min, "
        "rom_shoulder_max, rom_elbow_min, rom_elbow_max, notes FROM rescue_subject");
    if (!st.step()) throw ValidationError(fmt::format("rescue file '{}' has no subject", c.path()));
    Subject s;
    s.code = st.getText(0);
    const std::string sex = st.getText(1);
    s.sex = sex.empty() ? 'F' : sex[0];
    s.birth_year = static_cast<int>(st.getInt(2));
    s.body_mass_kg = st.getDouble(3);
    s.height_m = st.getDouble(4);
    s.dominant_side = st.getOptionalText(5);
    for (int j = 0; j < kJoints; ++j) {
        const auto lo = st.getOptionalDouble(6 + 2 * j);
        const auto hi = st.getOptionalDouble(7 + 2 * j);
        if (lo && hi) s.rom[static_cast<std::size_t>(j)] = RangeOfMotion{*lo, *hi};
    }
    s.notes = st.getText(10);
    return s;
}

struct RescuedSession {
    SessionStart start;
    SessionEnd end;
    std::string user_name;  // empty: not recorded (a file from before accounts)
};

// Columns added to rescue_session after its first files: user_name (accounts), then kind
// and the end cause. An older file lacks them and is read without.
bool hasColumn(Connection& c, const char* column) {
    Statement st =
        c.prepare("SELECT count(*) FROM pragma_table_info('rescue_session') WHERE name = ?");
    st.bind(1, column);
    return st.step() && st.getInt(0) > 0;
}

std::string rescuedUserName(Connection& c) {
    if (!hasColumn(c, "user_name")) return {};
    Statement st = c.prepare("SELECT coalesce(user_name, '') FROM rescue_session");
    return st.step() ? st.getText(0) : std::string();
}

SessionKind rescuedKind(Connection& c) {
    if (!hasColumn(c, "kind")) return SessionKind::Exercise;
    Statement st = c.prepare("SELECT kind FROM rescue_session");
    const auto kind = st.step() ? st.getOptionalText(0) : std::nullopt;
    return kind ? parseSessionKind(*kind) : SessionKind::Exercise;
}

std::optional<EndCause> rescuedEndCause(Connection& c) {
    if (!hasColumn(c, "end_code")) return std::nullopt;
    Statement st = c.prepare(
        "SELECT end_code, end_event, end_t, end_joint, end_value1, end_value2 FROM "
        "rescue_session");
    return st.step() ? readEndCause(st, 0) : std::nullopt;
}

RescuedSession readSession(Connection& c) {
    Statement st = c.prepare(
        "SELECT exercise_name, exercise_snapshot, controller_kind, config_snapshot, backend, "
        "realtime, status, end_reason, timing_json, metrics_json FROM rescue_session");
    if (!st.step()) throw ValidationError(fmt::format("rescue file '{}' has no session", c.path()));
    RescuedSession r;
    r.start.exercise_name = st.getText(0);
    r.start.exercise_snapshot = st.getText(1);
    r.start.controller_kind = st.getText(2);
    r.start.config_snapshot = st.getText(3);
    r.start.backend = st.getText(4);
    r.start.realtime = st.getInt(5) != 0;
    r.start.kind = rescuedKind(c);
    r.end.timing_json = st.getOptionalText(8).value_or("{}");
    r.end.metrics_json = st.getOptionalText(9).value_or("{}");
    r.user_name = rescuedUserName(c);
    const auto status = st.getOptionalText(6);
    if (!status || parseSessionStatus(*status) == SessionStatus::Running) {
        // Its process died before the end, as a session in the database whose process died
        // is marked (markRunningSessionsInterrupted): interrupted at the log's last t.
        Statement last = c.prepare("SELECT coalesce(max(t_last), 0.0) FROM rescue_chunk");
        const double last_t = last.step() ? last.getDouble(0) : 0.0;
        r.end.status = SessionStatus::Interrupted;
        r.end.end_cause = EndCause(EndCode::Interrupted);
        r.end.end_cause->value1 = last_t;
        r.end.end_reason = fmt::format(
            "its end was not recorded (the process stopped before it); the log holds what was "
            "committed, up to t = {:.3f} s",
            last_t);
        return r;
    }
    r.end.status = parseSessionStatus(*status);
    r.end.end_reason = st.getOptionalText(7).value_or("");
    r.end.end_cause = rescuedEndCause(c);
    return r;
}

std::int64_t subjectFor(Connection& db, const Subject& rescued,
                        const std::array<JointLimits, kJoints>& limits, bool& created) {
    SubjectRepository subjects(db);
    if (auto found = subjects.findByCode(rescued.code)) return found->id;
    created = true;
    return subjects.add(rescued, limits);
}

// The stored exercise of that name, or one made from the snapshot; none when the snapshot
// does not make a valid exercise here (the session keeps its snapshot either way).
std::optional<std::int64_t> exerciseFor(Connection& db, const RescuedSession& r,
                                        const std::array<JointLimits, kJoints>& limits,
                                        bool& created) {
    ExerciseRepository exercises(db);
    if (auto found = exercises.findByName(r.start.exercise_name)) return found->id;
    try {
        ExerciseRecord record = exerciseFromSnapshotYaml(r.start.exercise_snapshot);
        record.exercise.name = r.start.exercise_name;
        const std::int64_t id = exercises.add(record, limits);
        created = true;
        return id;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// Where the rescued log goes on in a session that already has one: after the server's last
// chunk. A chunk whose commit reached the server before its connection broke is also in the
// rescue file (the recorder could not know): it and its events are skipped.
struct LogContinues {
    std::int64_t next_seq = 0;
    std::int64_t committed_end_cycle = 0;  // the first cycle the server has not got
    bool skip_known_events = false;
};

LogContinues continuingAfterCommitted(Connection& c, std::int64_t session_id) {
    Statement st = c.prepare(
        "SELECT coalesce(max(seq) + 1, 0), coalesce(max(first_cycle + sample_count), 0) FROM "
        "telemetry_chunk WHERE session_id = ?");
    st.bind(1, session_id);
    st.step();
    return LogContinues{st.getInt(0), st.getInt(1), true};
}

bool eventKnown(Connection& c, std::int64_t session_id, Statement& rescued) {
    Statement st = c.prepare(
        "SELECT count(*) FROM session_event WHERE session_id = ? AND t = ? AND code = ? AND "
        "value1 = ? AND value2 = ? AND message = ?");
    st.bind(1, session_id).bind(2, rescued.getDouble(0)).bind(3, rescued.getInt(1));
    st.bind(4, rescued.getDouble(4)).bind(5, rescued.getDouble(5)).bind(6, rescued.getText(6));
    st.step();
    return st.getInt(0) > 0;
}

SessionEvent eventFrom(Statement& rescued) {
    SessionEvent e;
    e.t = rescued.getDouble(0);
    e.code = static_cast<EventCode>(rescued.getInt(1));
    e.joint = static_cast<int>(rescued.getOptionalInt(3).value_or(-1));
    e.values = {rescued.getDouble(4), rescued.getDouble(5)};
    const std::string text = rescued.getText(6);
    text.copy(e.message.data(), std::min(text.size(), e.message.size() - 1));
    return e;
}

// Copies the rescued log into the session; each copied event that stands for a therapist's
// command gets its audit row when `audit` is given (the loop wrote none while the server
// was away).
void copyLog(Connection& from, Connection& to, std::int64_t session_id, RescueImport& out,
             const LogContinues& at = {}, const SessionAudit* audit = nullptr) {
    Statement read = from.prepare(
        "SELECT seq, first_cycle, sample_count, t_first, t_last, layout_version, data FROM "
        "rescue_chunk ORDER BY seq");
    Statement put = to.prepare(
        "INSERT INTO telemetry_chunk (session_id, seq, first_cycle, sample_count, t_first, "
        "t_last, layout_version, data) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    std::int64_t seq = at.next_seq;
    while (read.step()) {
        if (read.getInt(1) < at.committed_end_cycle) continue;  // the server has it
        const std::vector<std::uint8_t> data = read.getBlob(6);
        put.reset();
        put.bind(1, session_id).bind(2, seq++).bind(3, read.getInt(1)).bind(4, read.getInt(2));
        put.bind(5, read.getDouble(3)).bind(6, read.getDouble(4)).bind(7, read.getInt(5));
        put.bind(8, std::span<const std::uint8_t>(data)).run();
        ++out.chunks;
        out.samples += read.getInt(2);
    }
    Statement events = from.prepare(
        "SELECT t, code, code_name, joint, value1, value2, message FROM rescue_event ORDER BY id");
    Statement add = to.prepare(
        "INSERT INTO session_event (session_id, t, code, code_name, joint, value1, value2, "
        "message) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    while (events.step()) {
        if (at.skip_known_events && eventKnown(to, session_id, events)) continue;
        add.reset();
        add.bind(1, session_id).bind(2, events.getDouble(0)).bind(3, events.getInt(1));
        add.bind(4, events.getText(2)).bind(5, events.getOptionalInt(3));
        add.bind(6, events.getDouble(4)).bind(7, events.getDouble(5)).bind(8, events.getText(6));
        add.run();
        ++out.events;
        if (audit != nullptr) auditSessionEvent(to, *audit, session_id, eventFrom(events));
    }
}

}  // namespace

// The rescue's own session, when it is still in this database: a server that went away
// before the session could be closed keeps its row (running, or marked interrupted since)
// with the log committed before, so the rescue's end and weights close that row rather than
// make a second one. None for a rescue of a lost file, or of another database.
std::optional<std::int64_t> sessionStillHere(Connection& db, Connection& rescue,
                                             const Subject& subject, std::int64_t lost_id) {
    Statement from = rescue.prepare("SELECT database_path FROM rescue");
    if (!db.isServer() || !from.step() || from.getText(0) != db.path()) {
        return std::nullopt;
    }
    Statement st = db.prepare(
        "SELECT count(*) FROM session s JOIN subject j ON j.id = s.subject_id WHERE s.id = ? "
        "AND j.code = ? AND s.status IN ('running', 'interrupted')");
    st.bind(1, lost_id).bind(2, subject.code);
    st.step();
    if (st.getInt(0) != 1) return std::nullopt;
    return lost_id;
}

RescueImport importRescue(Database& database, const std::string& path,
                          const std::array<JointLimits, kJoints>& limits) {
    return importRescue(database.connection(), path, limits);
}

RescueImport importRescue(Connection& db, const std::string& path,
                          const std::array<JointLimits, kJoints>& limits) {
    Connection rescue = openRescueFile(path);
    RescueImport out;
    out.lost_session_id = rescue.queryInt("SELECT session_id FROM rescue");
    const Subject subject = readSubject(rescue);
    RescuedSession session = readSession(rescue);
    out.subject_code = subject.code;
    out.exercise_name = session.start.exercise_name;
    out.status = toString(session.end.status);

    session.start.subject_id = subjectFor(db, subject, limits, out.subject_created);
    session.start.exercise_id = exerciseFor(db, session, limits, out.exercise_created);
    session.start.initial_weights_id.reset();  // an id of the lost file
    out.run_by = session.user_name;
    if (const auto account = AccountRepository(db).findByName(session.user_name)) {
        session.start.user_id = account->id;
        out.run_by_found = true;
    }
    const auto here = sessionStillHere(db, rescue, subject, out.lost_session_id);
    std::optional<SessionAudit> who;  // the rescued session's own audit rows, in place
    if (here) {
        who =
            SessionAudit{AuditUser{session.start.user_id,
                                   out.run_by_found ? session.user_name : kBeforeAccountsUserName},
                         subject.code};
        session.end.end_reason += fmt::format(
            " [the server went away before it was closed: the rest of its log, its end and its "
            "learned weights from the rescue file '{}']",
            path);
        Transaction tx(db);
        copyLog(rescue, db, *here, out, continuingAfterCommitted(db, *here), &*who);
        // Running again for a moment, inside this transaction, so that finish() closes it
        // as it closes any session (nobody else sees the step).
        db.prepare(
              "UPDATE session SET status = 'running' WHERE id = ? AND status IN "
              "('running', 'interrupted')")
            .bind(1, *here)
            .run();
        SessionRepository(db).finish(*here, session.end);
        tx.commit();
        out.session_id = *here;
        out.closed_in_place = true;
    } else {
        session.end.end_reason += fmt::format(
            " [imported from the rescue file '{}', session {} of "
            "the lost file]",
            path, out.lost_session_id);
        Transaction tx(db);
        SessionRepository sessions(db);
        out.session_id = sessions.begin(session.start);
        copyLog(rescue, db, out.session_id, out);
        sessions.finish(out.session_id, session.end);
        tx.commit();
    }
    std::optional<WeightsRecord> saved;
    Statement weights = rescue.prepare("SELECT controller_kind, blob FROM rescue_weights");
    if (weights.step()) {
        try {
            saved = WeightsRepository(db).save(session.start.subject_id, weights.getText(0),
                                               weights.getBlob(1), out.session_id);
            out.weights_version = saved->version;
        } catch (const DbError& e) {
            out.weights_refused = e.what();
        }
    }
    // Closed in place: its end in the audit trail as the station would have written it.
    if (who) {
        auditSessionEnd(db, *who, out.session_id, out.status, session.end.end_reason,
                        saved ? &*saved : nullptr);
    }
    return out;
}

}  // namespace exo::db
