#include <gtest/gtest.h>

#include <fstream>

#include "db/account_repository.h"
#include "db/audit_log.h"
#include "db/audit_user.h"
#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/migrations.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

std::int64_t count(Connection& c, const std::string& table) {
    return c.queryInt("SELECT count(*) FROM " + table);
}

TEST(Migrations, EmptyFileReachesTheLatestVersionWithThePaperPreset) {
    TempDir dir;
    Database db(dir.file("new/exorehab.sqlite"));  // the folder is created too
    EXPECT_EQ(db.openReport().version_before, 0);
    EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
    EXPECT_EQ(db.connection().queryInt("PRAGMA user_version"), latestSchemaVersion());
    EXPECT_EQ(db.connection().queryInt("PRAGMA application_id"), kApplicationId);
    EXPECT_EQ(db.connection().queryInt("PRAGMA foreign_keys"), 1);
    const auto paper = ExerciseRepository(db.connection()).getByName("paper");
    EXPECT_TRUE(paper.is_preset);
    const Exercise expected = paperProtocol();
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(paper.exercise.joints[j].A, expected.joints[j].A);
        EXPECT_EQ(paper.exercise.joints[j].phi, expected.joints[j].phi);
    }
    EXPECT_EQ(paper.exercise.duration, expected.duration);
    EXPECT_EQ(paper.exercise.start_position.has_value(), expected.start_position.has_value());
}

TEST(Migrations, ReopeningTheLatestVersionChangesNothing) {
    TempDir dir;
    const std::string path = dir.file("db.sqlite");
    { Database db(path); }
    Database again(path);
    EXPECT_EQ(again.openReport().version_before, latestSchemaVersion());
    EXPECT_EQ(count(again.connection(), "exercise"), 1);
}

// A file made by each earlier build (migrations up to `from`, with data of that
// version) is brought to the latest version with its data kept.
// verifies: RC-30
TEST(Migrations, EveryEarlierVersionIsMigratedKeepingItsData) {
    for (const Migration& m : migrations()) {
        const int from = m.version;
        if (from == latestSchemaVersion()) continue;
        SCOPED_TRACE("from version " + std::to_string(from));
        TempDir dir;
        const std::string path = dir.file("old.sqlite");
        {
            Connection c(path, Connection::Mode::ReadWriteCreate);
            ASSERT_EQ(migrate(c, from), from);
            c.exec(
                "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
                "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
            if (from >= 2) {
                c.exec(
                    "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, "
                    "controller_kind, config_snapshot, backend, realtime, status, ended_at) "
                    "VALUES (1, 'paper', '', 'nn-itsm', '', 'sim', 0, 'completed', 'x')");
            }
        }
        Database db(path);
        EXPECT_EQ(db.openReport().version_before, from);
        EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
        EXPECT_TRUE(SubjectRepository(db.connection()).findByCode("OLD-1").has_value());
        EXPECT_EQ(count(db.connection(), "exercise"), 1);  // the preset, seeded once
        EXPECT_EQ(count(db.connection(), "learned_weights"), 0);
        EXPECT_EQ(count(db.connection(), "session"), from >= 2 ? 1 : 0);
        EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_foreign_key_check"), 0);
    }
}

// Version 5 loosens the status check in place: the 1 kHz log of an older session stays (a
// rebuilt table would have cascade-deleted it), and 'ended_early' is now accepted.
TEST(Migrations, EndedEarlyStatusKeepsEveryOlderSessionAndItsLog) {
    TempDir dir;
    const std::string path = dir.file("v4.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        ASSERT_EQ(migrate(c, 4), 4);
        c.exec(
            "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
            "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
        c.exec(
            "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, "
            "controller_kind, config_snapshot, backend, realtime, status, ended_at) "
            "VALUES (1, 'paper', '', 'nn-itsm', '', 'sim', 0, 'aborted', 'x')");
        c.exec(
            "INSERT INTO telemetry_chunk (session_id, seq, first_cycle, sample_count, t_first, "
            "t_last, layout_version, data) VALUES (1, 0, 0, 1, 0, 0, 2, x'00')");
        EXPECT_THROW(c.exec("UPDATE session SET status = 'ended_early'"), DbError);
    }
    Database db(path);
    EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
    EXPECT_EQ(count(db.connection(), "telemetry_chunk"), 1);
    db.connection().exec("UPDATE session SET status = 'ended_early' WHERE id = 1");
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM session WHERE status = 'ended_early'"),
              1);
    EXPECT_THROW(db.connection().exec("UPDATE session SET status = 'finished'"), DbError);
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_integrity_check WHERE "
                                       "integrity_check <> 'ok'"),
              0);
}

// Version 6 adds a session's end as a code: the rows of a version-5 file keep their text and
// have no code (the GUI shows them as stored); a session closed afterwards keeps both.
TEST(Migrations, EndCauseKeepsOlderSessionsAsTextAndStoresNewOnesAsCodes) {
    TempDir dir;
    const std::string path = dir.file("v5.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        ASSERT_EQ(migrate(c, 5), 5);
        c.exec(
            "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
            "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
        for (const char* status : {"completed", "aborted"}) {
            c.exec(std::string("INSERT INTO session (subject_id, exercise_name, "
                               "exercise_snapshot, controller_kind, config_snapshot, backend, "
                               "realtime, status, ended_at, end_reason) VALUES (1, 'paper', '', "
                               "'nn-itsm', '', 'sim', 0, '") +
                   status + "', 'x', 'emergency_stop at t = 7.091 s: emergency stop')");
        }
        c.exec(
            "INSERT INTO telemetry_chunk (session_id, seq, first_cycle, sample_count, t_first, "
            "t_last, layout_version, data) VALUES (2, 0, 0, 1, 0, 0, 2, x'00')");
    }
    Database db(path);
    EXPECT_EQ(db.openReport().version_before, 5);
    EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
    EXPECT_EQ(count(db.connection(), "telemetry_chunk"), 1);
    SessionRepository sessions(db.connection());
    const auto old = sessions.list();
    ASSERT_EQ(old.size(), 2u);
    for (const SessionRecord& r : old) {
        EXPECT_FALSE(r.end_cause.has_value()) << r.id;
        EXPECT_EQ(r.end_reason, "emergency_stop at t = 7.091 s: emergency stop");
    }

    SessionStart start;
    start.subject_id = 1;
    start.exercise_name = "paper";
    start.controller_kind = "nn-itsm";
    start.backend = "sim";
    const std::int64_t id = sessions.begin(start);
    SessionEnd end;
    end.status = SessionStatus::Aborted;
    end.end_reason = "position_limit at t = 3.500 s: joint 2 (elbow) ...";
    EndCause cause(EndCode::SafeState);
    cause.event_code = static_cast<int>(EventCode::PositionLimit);
    cause.t = 3.5;
    cause.joint = 1;
    cause.value1 = 1.9;
    cause.value2 = 1.8;
    end.end_cause = cause;
    sessions.finish(id, end);
    const SessionRecord r = sessions.get(id);
    ASSERT_TRUE(r.end_cause.has_value());
    EXPECT_EQ(r.end_cause->code, EndCode::SafeState);
    EXPECT_EQ(r.end_cause->event_code, static_cast<int>(EventCode::PositionLimit));
    EXPECT_DOUBLE_EQ(r.end_cause->t, 3.5);
    EXPECT_EQ(r.end_cause->joint, std::optional<int>(1));
    EXPECT_DOUBLE_EQ(r.end_cause->value1, 1.9);
    EXPECT_DOUBLE_EQ(r.end_cause->value2, 1.8);
    EXPECT_EQ(r.end_reason, end.end_reason);  // the English text stays for the CLI
}

// One number each, in order, from 1 with no gap: every branch's migrations have landed, and a
// gap would be a schema version some database may hold with other tables.
TEST(Migrations, MigrationsAreNumberedInOrder) {
    int expected = 1;
    for (const Migration& m : migrations()) EXPECT_EQ(m.version, expected++) << m.description;
    EXPECT_EQ(migrations().front().version, 1);
}

void expectRefusedAndUntouched(const std::string& path, const std::string& needle) {
    const auto before = test::fileBytes(path);
    try {
        Database db(path);
        FAIL() << "opening " << path << " was not refused";
    } catch (const DbError& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("left untouched"), std::string::npos) << e.what();
    }
    EXPECT_EQ(test::fileBytes(path), before);
}

// verifies: RC-30
TEST(Migrations, NewerVersionIsRefusedAndLeftUntouched) {
    TempDir dir;
    const std::string path = dir.file("newer.sqlite");
    {
        Database db(path);
        db.connection().exec("PRAGMA user_version = 99");
    }
    expectRefusedAndUntouched(path, "schema version 99, newer than this build reads");
}

// verifies: RC-30
TEST(Migrations, AnotherApplicationsSqliteFileIsRefusedAndLeftUntouched) {
    TempDir dir;
    const std::string path = dir.file("other.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        c.exec("PRAGMA application_id = 1234; CREATE TABLE notes (text TEXT)");
    }
    expectRefusedAndUntouched(path, "another application");
}

// verifies: RC-30
TEST(Migrations, AnSqliteFileWithTablesButNoApplicationIdIsRefused) {
    TempDir dir;
    const std::string path = dir.file("plain.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        c.exec("CREATE TABLE subject (name TEXT)");
    }
    expectRefusedAndUntouched(path, "another application");
}

// verifies: RC-30
TEST(Migrations, AFileThatIsNotSqliteIsRefusedAndLeftUntouched) {
    TempDir dir;
    const std::string path = dir.file("notes.txt");
    std::ofstream(path) << "patient notes, not a database, long enough to have a header......"
                           "......................................................................";
    expectRefusedAndUntouched(path, "is not an ExoRehab database");
}

TEST(DefaultPath, IsUnderXdgDataHomeAndItsFolderIsCreated) {
    TempDir dir;
    const char* old_xdg = std::getenv("XDG_DATA_HOME");
    const std::string saved = old_xdg ? old_xdg : "";
    ::setenv("XDG_DATA_HOME", dir.file("data").c_str(), 1);
    const std::string path = defaultDatabasePath();
    EXPECT_EQ(path, dir.file("data/exorehab/exorehab.sqlite"));
    EXPECT_TRUE(std::filesystem::is_directory(dir.file("data/exorehab")));
    if (old_xdg) {
        ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
    } else {
        ::unsetenv("XDG_DATA_HOME");
    }
}

}  // namespace
}  // namespace exo::db

namespace exo::db {
namespace {

// Version 7 adds accounts and the audit trail: the sessions of a version-6 file are
// attributed to the "before accounts" pseudo-user, who cannot log in; the trail starts empty
// and verifies; new sessions name their user.
TEST(Migrations, AccountsAttributeOlderSessionsToThePseudoUser) {
    test::TempDir dir;
    const std::string path = dir.file("v6.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        ASSERT_EQ(migrate(c, 6), 6);
        c.exec(
            "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
            "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
        for (int i = 0; i < 3; ++i) {
            c.exec(
                "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, "
                "controller_kind, config_snapshot, backend, realtime, status, ended_at) "
                "VALUES (1, 'paper', '', 'nn-itsm', '', 'sim', 0, 'completed', 'x')");
        }
    }
    Database db(path);
    EXPECT_EQ(db.openReport().version_before, 6);
    EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
    const auto sessions = SessionRepository(db.connection()).list();
    ASSERT_EQ(sessions.size(), 3u);
    for (const auto& s : sessions) {
        EXPECT_EQ(s.user_id, kBeforeAccountsUserId);
        EXPECT_EQ(s.user_name, kBeforeAccountsUserName);
        EXPECT_EQ(s.user_display_name, kBeforeAccountsDisplayName);
    }
    AccountRepository accounts(db.connection());
    EXPECT_EQ(accounts.realAccountCount(), 0);
    const auto pseudo = accounts.findById(kBeforeAccountsUserId);
    ASSERT_TRUE(pseudo);
    EXPECT_TRUE(pseudo->disabled);
    EXPECT_TRUE(pseudo->password_hash.empty());
    EXPECT_TRUE(audit::verify(db.connection()).ok);
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_foreign_key_check"), 0);

    AccountRow anna;
    anna.user_name = "anna";
    anna.display_name = "Anna";
    anna.role = "therapist";
    anna.password_hash = "$argon2id$v=19$m=8,t=1,p=1$x$y";
    SessionStart start;
    start.subject_id = sessions[0].subject_id;
    start.exercise_name = "paper";
    start.controller_kind = "nn-itsm";
    start.backend = "sim";
    start.user_id = accounts.insert(anna);
    const std::int64_t id = SessionRepository(db.connection()).begin(start);
    EXPECT_EQ(SessionRepository(db.connection()).get(id).user_name, "anna");
}

}  // namespace
}  // namespace exo::db
