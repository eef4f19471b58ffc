// The two engines behind Connection: the placeholders' rewriting and the server URI's
// refusals (no server needed), then the repositories and the engine's own behaviour on
// SQLite and on the tests' PostgreSQL server (engine_fixture.h), one test source for both.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "core/control/learned_state_blob.h"
#include "core/control/nn_itsm_controller.h"
#include "db/account_repository.h"
#include "db/commissioning_repository.h"
#include "db/database_location.h"
#include "db/db_error.h"
#include "db/migrations.h"
#include "db/pg_placeholders.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db/station_check_repository.h"
#include "db/telemetry_log.h"
#include "db/transaction.h"
#include "db/weights_repository.h"
#include "db_test_support.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

using test::deviceLimits;
using test::Engine;
using test::OnEachEngine;
using test::subjectS2;

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const DbError& e) {
        return e.what();
    }
    return "(no DbError)";
}

TEST(PgPlaceholders, AreNumberedAsSqliteNumbersThem) {
    const RewrittenSql r = rewritePlaceholders("SELECT a FROM t WHERE b = ? AND c = ? OR d = ?");
    EXPECT_EQ(r.sql, "SELECT a FROM t WHERE b = $1 AND c = $2 OR d = $3");
    EXPECT_EQ(r.parameter_count, 3);
    const RewrittenSql n = rewritePlaceholders("WHERE (?1 IS NULL OR x = ?1) AND y = ?3 AND z = ?");
    EXPECT_EQ(n.sql, "WHERE ($1 IS NULL OR x = $1) AND y = $3 AND z = $4");
    EXPECT_EQ(n.parameter_count, 4);
}

TEST(PgPlaceholders, LeaveQuotedTextAndCommentsAlone) {
    const RewrittenSql r = rewritePlaceholders(
        "SELECT 'is it?', 'it''s ? here', \"odd?name\" -- why?\n FROM t /* ? */ WHERE a = ?");
    EXPECT_EQ(r.sql,
              "SELECT 'is it?', 'it''s ? here', \"odd?name\" -- why?\n FROM t /* ? */ WHERE a = "
              "$1");
    EXPECT_EQ(r.parameter_count, 1);
    EXPECT_EQ(rewritePlaceholders("SELECT 1").parameter_count, 0);
}

TEST(DatabaseLocation, TellsAServerUriFromAFile) {
    EXPECT_TRUE(isServerUri("postgresql://station@clinic-db/exorehab"));
    EXPECT_TRUE(isServerUri("postgres:///exorehab?host=/run/postgresql"));
    EXPECT_FALSE(isServerUri("/var/lib/exorehab/exorehab.sqlite"));
    EXPECT_FALSE(isServerUri("postgresql.sqlite"));
    EXPECT_FALSE(isServerUri("./postgres://x"));
}

TEST(ServerUri, AMalformedOneSaysWhatIsExpected) {
    const std::string m = messageOf([] {
        Connection c("postgresql://station@clinic-db/exorehab?nosuch=1",
                     Connection::Mode::ReadWrite);
    });
    EXPECT_NE(m.find("malformed"), std::string::npos) << m;
    EXPECT_NE(m.find("nosuch"), std::string::npos) << m;
    EXPECT_NE(m.find("expected postgresql://"), std::string::npos) << m;
}

TEST(ServerUri, APasswordIsRefusedAndNeverRepeated) {
    for (const std::string uri : {"postgresql://station:s3cr3t-pw@clinic-db/exorehab",
                                  "postgresql://clinic-db/exorehab?password=s3cr3t-pw",
                                  "postgresql://clinic-db/exorehab?sslpassword=s3cr3t-pw",
                                  "postgresql://station:s3cr3t-pw@clinic-db/exorehab?nosuch=1"}) {
        const std::string m = messageOf([&] { Connection c(uri, Connection::Mode::ReadWrite); });
        EXPECT_EQ(m.find("s3cr3t-pw"), std::string::npos) << m;
        EXPECT_TRUE(m.find(".pgpass") != std::string::npos ||
                    m.find("malformed") != std::string::npos)
            << m;
    }
}

TEST(ServerUri, AnUnreachableServerSaysWhatToCheck) {
    const std::string m = messageOf([] {
        Connection c("postgresql:///exorehab?host=/nonexistent-exorehab-socket-dir",
                     Connection::Mode::ReadWrite);
    });
    EXPECT_NE(m.find("cannot connect to the database server"), std::string::npos) << m;
    EXPECT_NE(m.find("/nonexistent-exorehab-socket-dir"), std::string::npos) << m;
    EXPECT_NE(m.find("check that the server runs"), std::string::npos) << m;
}

class Engines : public OnEachEngine {};
EXO_ON_EACH_ENGINE(Engines);

TEST_P(Engines, ANewDatabaseIsAtTheLatestSchemaVersionAndReopensUnchanged) {
    {
        Database db(location());
        EXPECT_EQ(db.openReport().version_before, 0);
        EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
        EXPECT_EQ(schemaVersion(db.connection()), latestSchemaVersion());
        EXPECT_EQ(db.connection().isServer(), onServer());
        EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM exercise WHERE is_preset = 1"), 1);
        EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM account"), 1);  // the pseudo-user
    }
    Database again(location());
    EXPECT_EQ(again.openReport().version_before, latestSchemaVersion());
    EXPECT_EQ(again.connection().queryInt("SELECT count(*) FROM exercise"), 1);
}

TEST_P(Engines, ValuesReadBackAsWritten) {
    Database db(location());
    Connection& c = db.connection();
    c.exec(
        "CREATE TABLE probe (id INTEGER PRIMARY KEY, i BIGINT, d DOUBLE PRECISION, t TEXT, "
        "b BYTEA)");
    const std::vector<double> doubles = {0.1 + 0.2,
                                         1e-300,
                                         -2.5,
                                         4.9e-324,
                                         std::numeric_limits<double>::max(),
                                         std::numeric_limits<double>::infinity()};
    const std::vector<std::uint8_t> blob = {0, 1, 0x5c, 0x78, 0xff, 0, 39, 63};
    const std::string text = "it's a \"?\" -- é, 漢字";
    int id = 0;
    for (double d : doubles) {
        ++id;
        c.prepare("INSERT INTO probe (id, i, d, t, b) VALUES (?, ?, ?, ?, ?)")
            .bind(1, id)
            .bind(2, std::numeric_limits<std::int64_t>::min() + id)
            .bind(3, d)
            .bind(4, text)
            .bind(5, std::span<const std::uint8_t>(blob))
            .run();
    }
    c.prepare("INSERT INTO probe (id, b) VALUES (?, ?)")
        .bind(1, 100)
        .bind(2, std::span<const std::uint8_t>())
        .run();
    Statement st = c.prepare(
        "SELECT i, d, t, b, i IS NULL FROM probe WHERE id < ?2 AND id >= ?1 "
        "ORDER BY id");
    st.bind(1, 1).bind(2, 100);
    std::size_t k = 0;
    while (st.step()) {
        EXPECT_EQ(st.getInt(0), std::numeric_limits<std::int64_t>::min() + 1 + static_cast<int>(k));
        EXPECT_EQ(st.getDouble(1), doubles.at(k));
        EXPECT_EQ(st.getText(2), text);
        EXPECT_EQ(st.getBlob(3), blob);
        EXPECT_EQ(st.getInt(4), 0);
        ++k;
    }
    EXPECT_EQ(k, doubles.size());
    Statement empty = c.prepare("SELECT b, i, d, t FROM probe WHERE id = 100");
    ASSERT_TRUE(empty.step());
    EXPECT_TRUE(empty.getBlob(0).empty());
    EXPECT_FALSE(empty.isNull(0));  // an empty blob, not NULL
    EXPECT_TRUE(empty.isNull(1));
    EXPECT_EQ(empty.getOptionalDouble(2), std::nullopt);
    EXPECT_EQ(empty.getOptionalText(3), std::nullopt);
    EXPECT_FALSE(empty.step());
}

TEST_P(Engines, TransactionsSavepointsAndTheLastInsertId) {
    Database db(location());
    Connection& c = db.connection();
    SubjectRepository subjects(c);
    EXPECT_FALSE(c.inTransaction());
    {
        Transaction tx(c);
        EXPECT_TRUE(c.inTransaction());
        const auto first = subjects.add(subjectS2("S2-0001"), deviceLimits());
        EXPECT_EQ(c.lastInsertId(), first);
        try {
            Transaction inner(c);
            subjects.add(subjectS2("S2-0002"), deviceLimits());
            throw std::runtime_error("the inner edit failed");
        } catch (const std::runtime_error&) {
        }
        // A statement the engine refuses inside the savepoint: rolling back to it lets the
        // outer transaction go on (PostgreSQL would otherwise refuse all until ROLLBACK).
        try {
            Transaction inner(c);
            subjects.add(subjectS2("S2-0004"), deviceLimits());
            c.exec("INSERT INTO subject (code) VALUES ('no sex, no birth year')");
            inner.commit();
        } catch (const DbError&) {
        }
        EXPECT_EQ(c.queryInt("SELECT count(*) FROM subject"), 1);
        tx.commit();
    }
    EXPECT_FALSE(c.inTransaction());
    {
        Transaction tx(c);
        subjects.add(subjectS2("S2-0003"), deviceLimits());
    }  // rolled back
    ASSERT_EQ(subjects.list(true).size(), 1u);
    EXPECT_EQ(subjects.list(true)[0].code, "S2-0001");
    c.exec("UPDATE subject SET notes = 'x'");
    EXPECT_EQ(c.changes(), 1);
    // A failed statement's message is the engine's, and the connection goes on.
    const std::string m = messageOf([&] { c.exec("INSERT INTO subject (code) VALUES ('x')"); });
    EXPECT_NE(m.find("sex"), std::string::npos) << m;
    if (onServer()) {
        EXPECT_NE(m.find("SQLSTATE 23502"), std::string::npos) << m;
    }
    EXPECT_EQ(c.queryInt("SELECT count(*) FROM subject"), 1);
    EXPECT_FALSE(c.fileHasMoved());
}

TEST_P(Engines, AFailureCarriesTheNearestSqliteCode) {
    Database db(location());
    Connection& c = db.connection();
    auto codeOf = [&](const std::string& sql) {
        try {
            c.exec(sql);
        } catch (const DbError& e) {
            return e.sqliteCode();
        }
        return 0;
    };
    EXPECT_EQ(codeOf("INSERT INTO subject (code) VALUES ('x')"), SQLITE_CONSTRAINT);
    EXPECT_EQ(codeOf("DELETE FROM audit_head"), SQLITE_CONSTRAINT);  // a trigger's refusal
    EXPECT_EQ(codeOf("SELECT * FROM no_such_table"), SQLITE_ERROR);
}

SessionStart startOf(std::int64_t subject) {
    SessionStart s;
    s.subject_id = subject;
    s.exercise_id = 1;
    s.exercise_name = "paper";
    s.exercise_snapshot = "name: paper\n";
    s.controller_kind = "nn-itsm";
    s.config_snapshot = "controller: nn-itsm\n";
    s.backend = "sim";
    return s;
}

TEST_P(Engines, SessionsBeginFinishAndReadBack) {
    Database db(location());
    Connection& c = db.connection();
    const auto subject = SubjectRepository(c).add(subjectS2(), deviceLimits());
    SessionRepository sessions(c);
    const auto id = sessions.begin(startOf(subject));
    EXPECT_EQ(sessions.get(id).status, SessionStatus::Running);
    SessionEnd end;
    end.status = SessionStatus::Stopped;
    end.end_reason = "stopped by the therapist";
    end.end_cause = EndCause(EndCode::Stopped);
    end.end_cause->t = 12.5;
    end.end_cause->joint = 1;
    end.end_cause->value1 = 12.5;
    end.end_cause->value2 = 30.0;
    end.exercise = ExerciseTime{12.5, 30.0};
    sessions.finish(id, end);
    EXPECT_THROW(sessions.finish(id, end), DbError);  // no longer running
    sessions.setNote(id, "tired today");
    const SessionRecord r = sessions.get(id);
    EXPECT_EQ(r.status, SessionStatus::Stopped);
    EXPECT_EQ(r.subject_code, "S2-0001");
    EXPECT_EQ(r.note, "tired today");
    ASSERT_TRUE(r.end_cause.has_value());
    EXPECT_EQ(r.end_cause->code, EndCode::Stopped);
    EXPECT_EQ(r.end_cause->joint, std::optional<int>(1));
    ASSERT_TRUE(r.exercise.has_value());
    EXPECT_EQ(r.exercise->delivered, 12.5);
    EXPECT_EQ(r.started_at.size(), std::string("2026-12-17T16:40:10.123Z").size()) << r.started_at;
    ASSERT_TRUE(r.ended_at.has_value());
    EXPECT_EQ(r.ended_at->size(), r.started_at.size()) << *r.ended_at;
    EXPECT_EQ(r.ended_at->back(), 'Z');
    EXPECT_GE(*r.ended_at, r.started_at);
    EXPECT_EQ(r.user_name, kBeforeAccountsUserName);
    EXPECT_EQ(sessions.listForSubject(subject).size(), 1u);
    EXPECT_THROW(sessions.get(id + 1000), ValidationError);
}

TEST_P(Engines, ALogAndItsEventsReadBackSampleForSample) {
    Database db(location());
    Connection& c = db.connection();
    const auto subject = SubjectRepository(c).add(subjectS2(), deviceLimits());
    const auto id = SessionRepository(c).begin(startOf(subject));
    std::vector<TelemetrySample> samples;
    for (std::uint64_t k = 0; k < 2500; ++k) samples.push_back(test::sampleAt(k));
    {
        TelemetryLogWriter writer(c, id);
        for (std::size_t at = 0; at < samples.size(); at += 1000) {
            Transaction tx(c);
            writer.appendChunk(
                std::span(samples).subspan(at, std::min<std::size_t>(1000, samples.size() - at)));
            tx.commit();
        }
        SessionEvent e;
        e.t = 1.25;
        e.code = EventCode::StateChanged;
        e.joint = 1;
        e.values = {0.5, -0.25};
        std::snprintf(e.message.data(), e.message.size(), "%s", "state: it's running");
        writer.appendEvent(e);
        EXPECT_EQ(writer.chunksWritten(), 3);
    }
    TelemetryLogReader reader(c);
    const auto back = reader.readAll(id);
    ASSERT_EQ(back.size(), samples.size());
    for (std::size_t k = 0; k < samples.size(); k += 97)
        test::expectSameSample(back[k], samples[k]);
    test::expectSameSample(back.back(), samples.back());
    const auto totals = reader.totals(id);
    EXPECT_EQ(totals.chunks, 3);
    EXPECT_EQ(totals.samples, 2500);
    EXPECT_EQ(totals.last_cycle, 2499);
    EXPECT_EQ(totals.t_last, samples.back().t);
    const auto events = reader.events(id);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].message, "state: it's running");
    EXPECT_EQ(events[0].joint, std::optional<int>(1));
    EXPECT_EQ(events[0].value2, -0.25);
}

std::vector<std::uint8_t> stateWithValue(const Controller& c, double value) {
    LearnedState s = decodeLearnedState(c.saveLearnedState());
    for (auto& v : s.values) v = value;
    return encodeLearnedState(s);
}

TEST_P(Engines, WeightsAreVersionedPerSubject) {
    Database db(location());
    Connection& c = db.connection();
    const auto subject = SubjectRepository(c).add(subjectS2(), deviceLimits());
    SessionRepository sessions(c);
    const auto session = sessions.begin(startOf(subject));
    WeightsRepository weights(c);
    NnItsmController controller{NnItsmParams{}};
    const auto a = stateWithValue(controller, 0.0);  // zero bytes in the blob
    const auto b = stateWithValue(controller, 0.125);
    const WeightsRecord first = weights.save(subject, "nn-itsm", a, std::nullopt);
    const WeightsRecord second = weights.save(subject, "nn-itsm", b, session);
    const auto second_subject = SubjectRepository(c).add(subjectS2("S2-0002"), deviceLimits());
    const WeightsRecord other = weights.save(second_subject, "nn-itsm", a, std::nullopt);
    EXPECT_EQ(first.version, 1);
    EXPECT_EQ(second.version, 2);
    EXPECT_EQ(other.version, 1);
    EXPECT_EQ(second.blob, b);
    const auto all = weights.list(subject);
    ASSERT_EQ(all.size(), 2u);
    std::map<std::int64_t, WeightsRecord> by_id;
    for (const auto& w : all) by_id[w.id] = w;
    EXPECT_EQ(by_id.at(first.id).blob, a);
    EXPECT_EQ(by_id.at(second.id).blob, b);
    const auto learned = weights.learnedIn(session);
    ASSERT_TRUE(learned.has_value());
    EXPECT_EQ(learned->id, second.id);
    EXPECT_EQ(learned->session_status, SessionStatus::Running);
    EXPECT_FALSE(learned->fromFinishedSession());
    // Only a finished session's set is taken for the next session.
    EXPECT_FALSE(weights.latestMatching(subject, controller).match.has_value());
    sessions.finish(session, SessionEnd{});
    const auto lookup = weights.latestMatching(subject, controller);
    ASSERT_TRUE(lookup.match.has_value());
    EXPECT_EQ(lookup.match->id, second.id);
    EXPECT_EQ(lookup.match->blob, b);
}

TEST_P(Engines, AccountsAndTheirLockouts) {
    Database db(location());
    AccountRepository accounts(db.connection());
    AccountRow anna;
    anna.user_name = "anna";
    anna.display_name = "Anna K.";
    anna.role = "therapist";
    anna.password_hash = "$argon2id$v=19$m=65536,t=2,p=1$c2FsdA$aGFzaA";
    const auto id = accounts.insert(anna);
    EXPECT_GT(id, 0);
    EXPECT_EQ(accounts.realAccountCount(), 1);
    accounts.setFailures(id, 3, "2026-12-24T22:00:00.000Z");
    accounts.setDisabled(id, true);
    const auto back = accounts.findByName("anna");
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->id, id);
    EXPECT_EQ(back->password_hash, anna.password_hash);
    EXPECT_EQ(back->failed_attempts, 3);
    EXPECT_EQ(back->locked_until, std::optional<std::string>("2026-12-24T22:00:00.000Z"));
    EXPECT_TRUE(back->disabled);
    EXPECT_FALSE(back->created_at.empty());
    EXPECT_FALSE(accounts.findByName("nobody").has_value());
    EXPECT_THROW(accounts.insert(anna), DbError);  // the name is unique
    EXPECT_EQ(accounts.list().size(), 1u);
}

TEST_P(Engines, CommissioningAndStationChecksKeepTheirFigures) {
    Database db(location());
    Connection& c = db.connection();
    CommissioningRow row;
    row.station = "room-2";
    row.backend = "can-emulated";
    row.ok = true;
    row.outcome = "commissioned";
    row.no_patient_confirmed = "--no-patient";
    row.shoulder_serial = 0xFFFFFFF0u;  // above INT32_MAX
    row.elbow_serial = 7;
    row.record_json = "{}";
    CommissioningRepository(c).insert(row);
    const auto rows = CommissioningRepository(c).list("room-2");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].shoulder_serial, 0xFFFFFFF0u);
    EXPECT_EQ(rows[0].created_at.size(), std::string("2026-12-17T16:40:10.123Z").size());
    StationCheckRow check;
    check.station = "room-2";
    check.checked_at = "2026-12-24T21:00:00.000Z";
    check.ok = true;
    check.wakeup_p99_us = 41.75;
    check.longest_gap_ms = 1.0 / 3.0;
    check.result_json = "{}";
    StationCheckRepository(c).insert(check);
    const auto latest = StationCheckRepository(c).latest("room-2");
    ASSERT_TRUE(latest.has_value());
    EXPECT_EQ(latest->longest_gap_ms, 1.0 / 3.0);
    EXPECT_EQ(latest->user_id, std::nullopt);
    EXPECT_EQ(StationCheckRepository(c).list("room-2", 10).size(), 1u);
}

// The server's schema against SQLite's, table by table: the same columns, NOT NULL where
// SQLite has it, the same named indexes and triggers (the server has two more, for TRUNCATE,
// and the change notices to the other stations, schema 15).
class ServerSchema : public OnEachEngine {};  // and the server connection's own settings
INSTANTIATE_TEST_SUITE_P(Engines, ServerSchema, ::testing::Values(Engine::Postgres),
                         test::engineName);

TEST_P(ServerSchema, HasSqlitesColumnsIndexesAndTriggers) {
    test::TempDir dir;
    Database lite(dir.file("reference.sqlite"));
    Database server(location());
    using Columns = std::set<std::string>;
    std::map<std::string, Columns> lite_columns;
    std::map<std::string, Columns> server_columns;
    {
        Statement t = lite.connection().prepare(
            "SELECT m.name, p.name, p.\"notnull\" OR p.pk FROM sqlite_schema m, "
            "pragma_table_info(m.name) p WHERE m.type = 'table'");
        while (t.step()) {
            lite_columns[t.getText(0)].insert(t.getText(1) + (t.getInt(2) ? " not null" : ""));
        }
    }
    {
        Statement t = server.connection().prepare(
            "SELECT table_name, column_name, is_nullable FROM information_schema.columns "
            "WHERE table_schema = current_schema()");
        while (t.step()) {
            server_columns[t.getText(0)].insert(t.getText(1) +
                                                (t.getText(2) == "NO" ? " not null" : ""));
        }
    }
    server_columns.erase("schema_version");  // SQLite's PRAGMA user_version
    EXPECT_EQ(server_columns, lite_columns);
    auto names = [](Connection& c, const std::string& sql) {
        std::set<std::string> out;
        Statement s = c.prepare(sql);
        while (s.step()) out.insert(s.getText(0));
        return out;
    };
    EXPECT_EQ(names(server.connection(),
                    "SELECT indexname FROM pg_indexes WHERE schemaname = current_schema() AND "
                    "indexname NOT LIKE '%\\_pkey' AND indexname NOT LIKE '%\\_key'"),
              names(lite.connection(),
                    "SELECT name FROM sqlite_schema WHERE type = 'index' AND sql IS NOT NULL"));
    std::set<std::string> lite_triggers =
        names(lite.connection(), "SELECT name FROM sqlite_schema WHERE type = 'trigger'");
    lite_triggers.insert({"audit_append_only_truncate", "audit_head_kept_truncate"});
    lite_triggers.insert({"subject_notify", "exercise_notify", "session_notify",
                          "session_impedance_notify", "learned_weights_notify", "audit_notify"});
    EXPECT_EQ(names(server.connection(), "SELECT tgname FROM pg_trigger WHERE NOT tgisinternal"),
              lite_triggers);
    EXPECT_EQ(schemaVersion(server.connection()), schemaVersion(lite.connection()));
}

TEST_P(ServerSchema, AForeignDatabaseIsRefusedAndLeftUntouched) {
    {
        Connection c(location(), Connection::Mode::ReadWrite);
        c.exec("CREATE TABLE their_table (x INTEGER)");
    }
    const std::string m = messageOf([&] { Database db(location()); });
    EXPECT_NE(m.find("not an ExoRehab database"), std::string::npos) << m;
    Connection c(location(), Connection::Mode::ReadWrite);
    EXPECT_EQ(c.queryInt("SELECT count(*) FROM pg_tables WHERE schemaname = current_schema()"), 1);
}

TEST_P(ServerSchema, ANewerVersionIsRefused) {
    { Database db(location()); }
    {
        Connection c(location(), Connection::Mode::ReadWrite);
        c.exec("UPDATE schema_version SET version = 99");
    }
    const std::string m = messageOf([&] { Database db(location()); });
    EXPECT_NE(m.find("schema version 99, newer than this build reads"), std::string::npos) << m;
}

TEST_P(ServerSchema, AReadOnlyConnectionCannotWrite) {
    { Database db(location()); }
    Connection c(location(), Connection::Mode::ReadOnly);
    EXPECT_EQ(c.queryInt("SELECT count(*) FROM subject"), 0);
    const std::string m = messageOf([&] { c.exec("DELETE FROM subject"); });
    EXPECT_NE(m.find("read-only"), std::string::npos) << m;
    try {
        c.exec("DELETE FROM subject");
    } catch (const DbError& e) {
        EXPECT_EQ(e.sqliteCode(), SQLITE_READONLY);
    }
}

TEST_P(ServerSchema, KeepalivesAndTheUserTimeoutAreSetUnlessTheUriSetsThem) {
    Connection ours(location(), Connection::Mode::ReadWrite);
    EXPECT_EQ(ours.clientOption("keepalives"), std::optional<std::string>("1"));
    EXPECT_EQ(ours.clientOption("keepalives_idle"), std::optional<std::string>("10"));
    EXPECT_EQ(ours.clientOption("keepalives_interval"), std::optional<std::string>("5"));
    EXPECT_EQ(ours.clientOption("keepalives_count"), std::optional<std::string>("3"));
    EXPECT_EQ(ours.clientOption("tcp_user_timeout"), std::optional<std::string>("30000"));
    EXPECT_EQ(ours.clientOption("password"), std::nullopt);
    Connection theirs(location() + "&keepalives_idle=60&tcp_user_timeout=5000",
                      Connection::Mode::ReadWrite);
    EXPECT_EQ(theirs.clientOption("keepalives_idle"), std::optional<std::string>("60"));
    EXPECT_EQ(theirs.clientOption("tcp_user_timeout"), std::optional<std::string>("5000"));
    EXPECT_EQ(theirs.clientOption("keepalives_count"), std::optional<std::string>("3"));
    test::TempDir dir;
    EXPECT_EQ(Connection(dir.file("x.sqlite"), Connection::Mode::ReadWriteCreate)
                  .clientOption("keepalives"),
              std::nullopt);
}

}  // namespace
}  // namespace exo::db
