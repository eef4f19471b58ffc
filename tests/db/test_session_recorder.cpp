#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/db_error.h"
#include "db/migrations.h"
#include "db/session_recorder.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db/telemetry_log.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

SessionStart startFor(std::int64_t subject) {
    SessionStart start;
    start.subject_id = subject;
    start.exercise_name = "paper";
    start.exercise_snapshot = "exercise: {}";
    start.controller_kind = "nn-itsm";
    start.config_snapshot = "{}";
    start.backend = "sim";
    return start;
}

std::int64_t beginSession(Database& db) {
    const auto subject =
        SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());
    return SessionRepository(db.connection()).begin(startFor(subject));
}

// The feed's side of a test: every sample handed to the recorder, in order (append() waits
// while the disk is behind: nothing is dropped); stops early once recording has failed.
void pushAll(SessionRecorder& recorder, std::uint64_t first, std::uint64_t count,
             bool stop_on_failure = false) {
    for (std::uint64_t k = first; k < first + count; ++k) {
        if (stop_on_failure && recorder.failed()) return;
        recorder.append(test::sampleAt(k));
    }
}

SessionEvent eventAt(double t, EventCode code, const char* message) {
    SessionEvent e;
    e.t = t;
    e.code = code;
    e.joint = 1;
    e.values = {0.5, 2.4};
    std::snprintf(e.message.data(), e.message.size(), "%s", message);
    return e;
}

// verifies: RC-31
TEST(SessionRecorder, WritesEverySampleAndEventInChunks) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    const auto id = beginSession(db);
    SessionRecorder recorder(db.openAnotherConnection(), id);
    recorder.start();
    recorder.append(eventAt(0.0, EventCode::StateChanged, "idle -> running"));
    pushAll(recorder, 0, 2500);
    recorder.append(eventAt(2.4, EventCode::PositionLimit, "elbow at 2.5 rad beyond 2.4"));
    const RecorderStats stats = recorder.stop();
    EXPECT_FALSE(recorder.failed());
    EXPECT_EQ(stats.samples_written, 2500u);
    EXPECT_EQ(stats.chunks_written, 3u);  // 1000 + 1000 + 500
    EXPECT_EQ(stats.events_written, 2u);

    TelemetryLogReader reader(db.connection());
    const auto back = reader.readAll(id);
    ASSERT_EQ(back.size(), 2500u);
    for (std::uint64_t k = 0; k < back.size(); ++k)
        test::expectSameSample(back[k], test::sampleAt(k));
    const auto stored = reader.events(id);
    ASSERT_EQ(stored.size(), 2u);
    EXPECT_EQ(stored[1].code_name, "position_limit");
    EXPECT_EQ(stored[1].joint, std::optional<int>(1));
    EXPECT_EQ(stored[1].value2, 2.4);
    EXPECT_EQ(stored[1].message, "elbow at 2.5 rad beyond 2.4");
    const auto totals = reader.totals(id);
    EXPECT_EQ(totals.chunks, 3);
    EXPECT_EQ(totals.samples, 2500);
    EXPECT_EQ(totals.first_cycle, 0);
    EXPECT_EQ(totals.last_cycle, 2499);
    EXPECT_EQ(totals.t_last, 2.499);
}

// verifies: RC-32
TEST(SessionRecorder, AFullDiskStopsRecordingWithTheReasonAndKeepsCommittedChunks) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    const auto id = beginSession(db);
    Connection limited = db.openAnotherConnection();
    // SQLite's stand-in for a full disk: the file may not grow past this many pages.
    const auto pages = limited.queryInt("PRAGMA page_count");
    limited.exec("PRAGMA max_page_count = " + std::to_string(pages + 60));
    SessionRecorder recorder(std::move(limited), id);
    recorder.start();
    pushAll(recorder, 0, 200000, true);
    const RecorderStats stats = recorder.stop();
    ASSERT_TRUE(recorder.failed());
    EXPECT_EQ(recorder.failureSqliteCode(), 13);  // SQLITE_FULL
    EXPECT_NE(recorder.failureReason().find("recording stopped at t = "), std::string::npos)
        << recorder.failureReason();
    EXPECT_NE(recorder.failureReason().find("full"), std::string::npos) << recorder.failureReason();
    EXPECT_GT(stats.samples_written, 0u);
    EXPECT_LT(stats.samples_written, 200000u);

    // What was committed before the failure reads back intact from another connection.
    Database reopened(dir.file("db.sqlite"));
    EXPECT_EQ(reopened.connection().queryInt("SELECT count(*) FROM pragma_integrity_check "
                                             "WHERE integrity_check != 'ok'"),
              0);
    const auto back = TelemetryLogReader(reopened.connection()).readAll(id);
    ASSERT_EQ(back.size(), stats.samples_written);
    for (std::uint64_t k = 0; k < back.size(); k += 97)
        test::expectSameSample(back[k], test::sampleAt(k));
}

// verifies: RC-31
TEST(CrashRecovery, RunningSessionsOfAGoneProcessBecomeInterruptedWithTheirLog) {
    TempDir dir;
    const std::string path = dir.file("db.sqlite");
    std::int64_t crashed = 0, live = 0;
    {
        Database db(path);
        crashed = beginSession(db);
        live = SessionRepository(db.connection()).begin(startFor(1));
        {
            TelemetryLogWriter writer(db.connection(), crashed);
            std::vector<TelemetrySample> chunk;
            for (std::uint64_t k = 0; k < 1500; ++k) chunk.push_back(test::sampleAt(k));
            writer.appendChunk(chunk);
        }
        // The first session's owner: a process that has exited.
        const pid_t child = ::fork();
        if (child == 0) ::_exit(0);
        ::waitpid(child, nullptr, 0);
        Statement st = db.connection().prepare("UPDATE session SET owner_pid = ? WHERE id = ?");
        st.bind(1, static_cast<std::int64_t>(child)).bind(2, crashed).run();
    }
    Database db(path);
    EXPECT_EQ(db.openReport().sessions_interrupted, 1);
    SessionRepository sessions(db.connection());
    const SessionRecord r = sessions.get(crashed);
    EXPECT_EQ(r.status, SessionStatus::Interrupted);
    ASSERT_TRUE(r.end_reason.has_value());
    EXPECT_NE(r.end_reason->find("up to t = 1.499 s"), std::string::npos) << *r.end_reason;
    ASSERT_TRUE(r.end_cause.has_value());  // the same as data, for the GUI to word
    EXPECT_EQ(r.end_cause->code, EndCode::Interrupted);
    EXPECT_DOUBLE_EQ(r.end_cause->value1, 1.499);
    EXPECT_EQ(TelemetryLogReader(db.connection()).readAll(crashed).size(), 1500u);
    // This process still owns the other one: it is running, not interrupted.
    EXPECT_EQ(sessions.get(live).status, SessionStatus::Running);
    // The end's audit row, which the dead process never wrote, and the chain still holds.
    int ends = 0;
    for (const AuditRow& row : audit::list(db.connection())) {
        if (row.action != audit_action::kSessionEnd) continue;
        ++ends;
        EXPECT_EQ(row.object_id, std::to_string(crashed));
        EXPECT_EQ(row.user_name, r.user_name);
        EXPECT_NE(row.changes.find("\"status\":\"interrupted\""), std::string::npos) << row.changes;
        EXPECT_NE(row.changes.find("up to t = 1.499 s"), std::string::npos) << row.changes;
    }
    EXPECT_EQ(ends, 1);
    EXPECT_TRUE(audit::verify(db.connection()).ok);
}

// verifies: RC-31
TEST(CrashRecovery, ASessionFromBeforeARebootIsInterrupted) {
    TempDir dir;
    const std::string path = dir.file("db.sqlite");
    {
        Database db(path);
        const auto id = beginSession(db);
        Statement st =
            db.connection().prepare("UPDATE session SET owner_boot_id = 'old' WHERE id = ?");
        st.bind(1, id).run();
    }
    Database db(path);
    EXPECT_EQ(db.openReport().sessions_interrupted, 1);
}

TEST(Sessions, FinishIsRefusedForASessionThatIsNotRunning) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    const auto id = beginSession(db);
    SessionRepository sessions(db.connection());
    sessions.finish(id, {SessionStatus::Completed, "done", "{}", "{}", {}, {}});
    EXPECT_THROW(sessions.finish(id, {SessionStatus::Aborted, "again", "{}", "{}", {}, {}}),
                 DbError);
    EXPECT_EQ(sessions.get(id).status, SessionStatus::Completed);
    EXPECT_TRUE(sessions.get(id).ended_at.has_value());
}

TEST(Sessions, NoteIsSavedAfterTheEndAndReadBack) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    const auto id = beginSession(db);
    SessionRepository sessions(db.connection());
    EXPECT_EQ(sessions.get(id).note, "");  // the default
    sessions.finish(id, {SessionStatus::Completed, "done", "{}", "{}", {}, {}});
    sessions.setNote(id, "tolerated well; elbow stiff at the end");
    EXPECT_EQ(sessions.get(id).note, "tolerated well; elbow stiff at the end");
    sessions.setNote(id, "");
    EXPECT_EQ(sessions.get(id).note, "");
    EXPECT_THROW(sessions.setNote(id + 100, "lost"), ValidationError);
}

TEST(Sessions, NoteMigrationKeepsAnOldSessionWithAnEmptyNote) {
    TempDir dir;
    const std::string path = dir.file("old.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        ASSERT_EQ(migrate(c, 3), 3);
        c.exec(
            "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
            "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
        c.exec(
            "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, "
            "controller_kind, config_snapshot, backend, realtime, status, ended_at) "
            "VALUES (1, 'paper', '', 'nn-itsm', '', 'sim', 0, 'completed', 'x')");
    }
    Database db(path);
    const auto rows = SessionRepository(db.connection()).list();
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].exercise_name, "paper");
    EXPECT_EQ(rows[0].note, "");
}

}  // namespace
}  // namespace exo::db
