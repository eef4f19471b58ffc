// `db copy`: a station's file moved into a clinic server. Sessions whose logs are in layouts
// 1, 2 and 3 arrive with their chunks as they were (bytes and layout), their events, weights
// and impedance; a subject the server has identical is merged; the file's audit rows are
// re-chained on the server with their own times, then the verdict row; a clash writes nothing.
#include <gtest/gtest.h>

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "db/account_repository.h"
#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/database_copy.h"
#include "db/db_error.h"
#include "db/statement.h"
#include "db/telemetry_chunk_codec.h"
#include "db/telemetry_log.h"
#include "db/transaction.h"
#include "db/utc_time.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

Subject subjectA() {
    Subject s;
    s.code = "S-A";
    s.sex = 'F';
    s.birth_year = 1970;
    s.body_mass_kg = 60.0;
    s.height_m = 1.65;
    return s;
}

// Writes `samples` of a session in layout `layout` (the current one, or rewritten in an older
// one as a file recorded before it holds them).
void writeLog(Connection& c, std::int64_t session, std::uint64_t first, int layout) {
    {
        Transaction tx(c);
        TelemetryLogWriter writer(c, session);
        for (int chunk = 0; chunk < 2; ++chunk) {
            std::vector<TelemetrySample> samples;
            for (std::uint64_t k = 0; k < 500; ++k)
                samples.push_back(test::sampleAt(first + chunk * 500 + k));
            writer.appendChunk(samples);
        }
        SessionEvent e;
        e.t = 0.25;
        std::snprintf(e.message.data(), e.message.size(), "an event");
        writer.appendEvent(e);
        tx.commit();
    }
    if (layout == kTelemetryLayoutVersion) return;
    Statement select = c.prepare("SELECT id, data FROM telemetry_chunk WHERE session_id = ?");
    select.bind(1, session);
    Statement update =
        c.prepare("UPDATE telemetry_chunk SET data = ?, layout_version = ? WHERE id = ?");
    while (select.step()) {
        const auto blob = encodeTelemetryChunk(decodeTelemetryChunk(select.getBlob(1)),
                                               static_cast<std::uint16_t>(layout));
        update.reset();
        update.bind(1, std::span<const std::uint8_t>(blob)).bind(2, layout);
        update.bind(3, select.getInt(0)).run();
    }
}

struct Chunk {
    std::int64_t seq, layout;
    std::vector<std::uint8_t> data;
    bool operator==(const Chunk&) const = default;
};

std::vector<Chunk> chunksOf(Connection& c, std::int64_t session) {
    Statement st = c.prepare(
        "SELECT seq, layout_version, data FROM telemetry_chunk WHERE session_id = ? ORDER BY seq");
    st.bind(1, session);
    std::vector<Chunk> out;
    while (st.step()) out.push_back({st.getInt(0), st.getInt(1), st.getBlob(2)});
    return out;
}

// The station's therapist's account, in the file (a therapist) or already on the server.
AccountRow tina(const std::string& role) {
    AccountRow row;
    row.user_name = "tina";
    row.display_name = "Tina T.";
    row.role = role;
    return row;
}

class DatabaseCopyOnServer : public test::OnServer {
  protected:
    // A station's file: subjects S-A and S2-0001, an account, three sessions in layouts
    // 1, 2 and 3, weights the third started from, an impedance row, audit rows.
    std::string makeStation() {
        const std::string path = dir().file("station.sqlite");
        Database db(path);
        Connection& c = db.connection();
        const std::int64_t tina_id = AccountRepository(c).insert(tina("therapist"));
        SubjectRepository subjects(c);
        const std::int64_t a = subjects.add(subjectA(), test::deviceLimits());
        const std::int64_t b = subjects.add(test::subjectS2(), test::deviceLimits());
        SessionRepository sessions(c);
        for (int layout = 1; layout <= 3; ++layout) {
            SessionStart start;
            start.subject_id = layout == 2 ? b : a;
            start.exercise_name = "paper";
            start.exercise_id = 1;
            start.controller_kind = "nn-itsm";
            start.backend = "sim";
            start.user_id = tina_id;
            const std::int64_t id = sessions.begin(start);
            session_ids.push_back(id);
            writeLog(c, id, static_cast<std::uint64_t>(layout) * 10000, layout);
            SessionEnd end;
            end.status = SessionStatus::Completed;
            sessions.finish(id, end);
            if (layout == 1) {
                c.prepare(
                     "INSERT INTO learned_weights (subject_id, controller_kind, version, "
                     "session_id, blob) VALUES (?, 'nn-itsm', 1, ?, ?)")
                    .bind(1, a)
                    .bind(2, id)
                    .bind(3, std::span<const std::uint8_t>(weights_blob))
                    .run();
            }
            if (layout == 3) {
                c.prepare(
                     "UPDATE session SET initial_weights_id = (SELECT max(id) FROM "
                     "learned_weights) WHERE id = ?")
                    .bind(1, id)
                    .run();
                c.prepare(
                     "INSERT INTO session_impedance (session_id, from_assessment, "
                     "estimator_version) VALUES (?, 1, 1)")
                    .bind(1, id)
                    .run();
                c.prepare(
                     "INSERT INTO session_impedance_joint (session_id, joint, fitted, "
                     "why_not, samples, single_speed_band) VALUES (?, 0, 0, 'too few', 12, 0)")
                    .bind(1, id)
                    .run();
                c.prepare(
                     "INSERT INTO assessment_segment (session_id, seq, joint, band, start_s, "
                     "end_s, velocity) VALUES (?, 0, 0, 'slow', 0.0, 1.0, 0.5)")
                    .bind(1, id)
                    .run();
            }
        }
        for (int i = 0; i < 3; ++i) {
            AuditRecord r = auditRecord(AuditUser{tina_id, "tina"}, audit_action::kSubjectEdit,
                                        audit_object::kSubject, std::to_string(a));
            r.subject_code = "S-A";
            r.at = *parseIsoUtc(fmt::format("2026-0{}-01T10:00:00.123Z", i + 1));
            r.station = "room-1";
            audit::append(c, r);
        }
        return path;
    }
    std::vector<std::int64_t> session_ids;
    std::vector<std::uint8_t> weights_blob{1, 2, 3, 4, 5};
};

// Issue 28, item 6.
TEST_F(DatabaseCopyOnServer, CopiesEverySessionAsItWasMergingTheIdenticalSubject) {
    const std::string file = makeStation();
    Database server(location());
    Connection& s = server.connection();
    const std::int64_t merged = SubjectRepository(s).add(subjectA(), test::deviceLimits());
    const DatabaseCopy copy = copyDatabase(file, server, AuditUser{});
    EXPECT_TRUE(copy.source_chain.ok) << copy.source_chain.problem;
    EXPECT_EQ(copy.rows.at("session"), 3);
    EXPECT_EQ(copy.rows.at("subject"), 1);
    EXPECT_EQ(copy.rows.at("merged subject"), 1);
    EXPECT_EQ(copy.rows.at("telemetry_chunk"), 6);
    EXPECT_EQ(copy.samples, 3000);
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM subject WHERE code = 'S-A'"), 1);

    Database station(file);
    Statement map = s.prepare("SELECT id, subject_id FROM session ORDER BY id");
    std::vector<std::int64_t> server_ids;
    while (map.step()) server_ids.push_back(map.getInt(0));
    ASSERT_EQ(server_ids.size(), 3u);
    TelemetryLogReader from(station.connection());
    TelemetryLogReader to(s);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto before = chunksOf(station.connection(), session_ids[i]);
        const auto after = chunksOf(s, server_ids[i]);
        ASSERT_EQ(before.size(), 2u);
        EXPECT_EQ(before.front().layout, static_cast<std::int64_t>(i + 1));
        EXPECT_TRUE(before == after) << "session " << i;
        const auto a = from.readAll(session_ids[i]);
        const auto b = to.readAll(server_ids[i]);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) test::expectSameSample(a[k], b[k]);
        EXPECT_EQ(to.events(server_ids[i]).size(), 1u);
    }
    EXPECT_EQ(
        s.queryInt("SELECT subject_id FROM session WHERE id = " + std::to_string(server_ids[0])),
        merged);
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM session s JOIN account a ON a.id = s.user_id "
                         "WHERE a.user_name = 'tina'"),
              3);
    // The weights, their session and the session that started from them, mapped.
    EXPECT_EQ(
        s.queryInt("SELECT count(*) FROM learned_weights w JOIN session s ON s.id = "
                   "w.session_id WHERE s.id = " +
                   std::to_string(server_ids[0]) + " AND w.subject_id = " + std::to_string(merged)),
        1);
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM session s JOIN learned_weights w ON w.id = "
                         "s.initial_weights_id WHERE s.id = " +
                         std::to_string(server_ids[2])),
              1);
    for (const char* table :
         {"session_impedance", "session_impedance_joint", "assessment_segment"}) {
        EXPECT_EQ(s.queryInt(fmt::format("SELECT count(*) FROM {} WHERE session_id = {}", table,
                                         server_ids[2])),
                  1)
            << table;
    }
    // The audit trail: the file's rows with their times and station, then the verdict.
    EXPECT_TRUE(audit::verify(s).ok) << audit::verify(s).problem;
    const auto rows = audit::list(s);
    ASSERT_GE(rows.size(), 4u);
    const AuditRow& last = rows.back();
    EXPECT_EQ(last.id, copy.verdict_row);
    EXPECT_EQ(last.action, audit_action::kDatabaseCopy);
    const auto changes = nlohmann::json::parse(last.changes);
    EXPECT_EQ(changes["source_chain"], "holds");
    EXPECT_EQ(changes["from"], file);
    EXPECT_EQ(changes["source_head"], copy.source_head);
    const AuditRow& edited = rows[rows.size() - 2];
    EXPECT_EQ(edited.t_utc, "2026-03-01T10:00:00.123Z");
    EXPECT_EQ(edited.clock, "station");
    EXPECT_EQ(edited.station, "room-1");
    EXPECT_EQ(edited.object_id, std::to_string(merged));
    EXPECT_EQ(edited.user_id, AccountRepository(s).findByName("tina")->id);
    // Copied again: refused, its sessions are there already.
    try {
        copyDatabase(file, server, AuditUser{});
        FAIL() << "copied twice";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("was already copied"), std::string::npos) << e.what();
    }
    // Nor once the file has recorded more: the sessions copied then would come twice.
    {
        AuditRecord r = auditRecord(AuditUser{}, audit_action::kSessionNote, audit_object::kSession,
                                    std::to_string(session_ids[0]));
        audit::append(station.connection(), r);
    }
    try {
        copyDatabase(file, server, AuditUser{});
        FAIL() << "copied twice after recording more";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("and has recorded since"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM session"), 3);
    EXPECT_EQ(changes["source_first_row"], copy.source_first_row);
    EXPECT_EQ(copy.source_first_row.rfind("row 1, sha256 ", 0), 0u) << copy.source_first_row;
}

// Issue 28, item 6.
TEST_F(DatabaseCopyOnServer, AClashingSubjectIsRefusedAndTheServerIsUnchanged) {
    const std::string file = makeStation();
    Database server(location());
    Connection& s = server.connection();
    Subject other = subjectA();
    other.birth_year = 1971;
    SubjectRepository(s).add(other, test::deviceLimits());
    const std::int64_t audit_before = s.queryInt("SELECT count(*) FROM audit");
    try {
        copyDatabase(file, server, AuditUser{});
        FAIL() << "a clash was copied";
    } catch (const ValidationError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("subject 'S-A'"), std::string::npos) << what;
        EXPECT_NE(what.find("birth_year: 1970 in the file, 1971 on the server"), std::string::npos)
            << what;
    }
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM session"), 0);
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM subject"), 1);
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM account WHERE user_name = 'tina'"), 0);
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM audit"), audit_before);
}

// Issue 28, item 6: the file's weights of a subject the server already has weights of follow
// the server's versions (never two version 1 of one controller for one subject), and the
// session that started from them still names them.
TEST_F(DatabaseCopyOnServer, WeightsOfAMergedSubjectAreNumberedAfterTheServersOwn) {
    const std::string file = makeStation();
    Database server(location());
    Connection& s = server.connection();
    const std::int64_t merged = SubjectRepository(s).add(subjectA(), test::deviceLimits());
    s.prepare(
         "INSERT INTO learned_weights (subject_id, controller_kind, version, session_id, blob) "
         "VALUES (?, 'nn-itsm', 1, NULL, ?), (?, 'nn-itsm', 2, NULL, ?)")
        .bind(1, merged)
        .bind(2, std::span<const std::uint8_t>(weights_blob))
        .bind(3, merged)
        .bind(4, std::span<const std::uint8_t>(weights_blob))
        .run();
    const DatabaseCopy copy = copyDatabase(file, server, AuditUser{});
    ASSERT_EQ(copy.renumbered_weights.size(), 1u);
    EXPECT_NE(copy.renumbered_weights[0].find("nn-itsm: version 1 -> 3"), std::string::npos)
        << copy.renumbered_weights[0];
    EXPECT_EQ(s.queryInt(fmt::format(
                  "SELECT count(*) FROM learned_weights WHERE subject_id = {} AND version = 3 AND "
                  "session_id IS NOT NULL",
                  merged)),
              1);
    EXPECT_EQ(s.queryInt(fmt::format("SELECT count(DISTINCT version) FROM learned_weights WHERE "
                                     "subject_id = {}",
                                     merged)),
              3);
    EXPECT_EQ(s.queryInt("SELECT w.version FROM session x JOIN learned_weights w ON w.id = "
                         "x.initial_weights_id"),
              3);
}

// Issue 28, item 6: an account of the same user name that differs (here its role) is a clash
// as a subject is: refused, both rows named, nothing written. An identical one is merged, its
// password and lock-out staying the server's.
TEST_F(DatabaseCopyOnServer, AnAccountThatDiffersIsAClashAndAnIdenticalOneIsMerged) {
    const std::string file = makeStation();
    Database server(location());
    Connection& s = server.connection();
    const std::int64_t id = AccountRepository(s).insert(tina("admin"));
    try {
        copyDatabase(file, server, AuditUser{});
        FAIL() << "a clashing account was copied";
    } catch (const ValidationError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("account 'tina'"), std::string::npos) << what;
        EXPECT_NE(what.find("role: 'therapist' in the file, 'admin' on the server"),
                  std::string::npos)
            << what;
    }
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM session"), 0);
    s.prepare("UPDATE account SET role = 'therapist' WHERE id = ?").bind(1, id).run();
    const DatabaseCopy copy = copyDatabase(file, server, AuditUser{});
    EXPECT_EQ(copy.rows.at("merged account"), 2);  // and the "before accounts" pseudo-user
    EXPECT_EQ(s.queryInt("SELECT count(*) FROM account WHERE user_name = 'tina'"), 1);
    EXPECT_EQ(s.queryInt(fmt::format("SELECT count(*) FROM session WHERE user_id = {}", id)), 3);
}

// Issue 28, item 6.
TEST_F(DatabaseCopyOnServer, ABrokenSourceChainIsCopiedAndTheVerdictSaysSo) {
    const std::string file = makeStation();
    {
        Connection c(file, Connection::Mode::ReadWrite);
        c.exec("DROP TRIGGER audit_append_only_update");
        c.exec("UPDATE audit SET changes = '{\"forged\":1}' WHERE id = 2");
    }
    Database server(location());
    const DatabaseCopy copy = copyDatabase(file, server, AuditUser{});
    EXPECT_FALSE(copy.source_chain.ok);
    EXPECT_TRUE(audit::verify(server.connection()).ok);
    const auto changes = nlohmann::json::parse(audit::list(server.connection()).back().changes);
    EXPECT_NE(changes["source_chain"].get<std::string>().find("row 2"), std::string::npos);
}

// Issue 28, item 6.
TEST_F(DatabaseCopyOnServer, RefusesWhatIsNotAStationsFileOrAServer) {
    Database server(location());
    EXPECT_THROW(copyDatabase(dir().file("missing.sqlite"), server, AuditUser{}), ValidationError);
    const std::string file = makeStation();
    Database station(file);
    EXPECT_THROW(copyDatabase(file, station, AuditUser{}), ValidationError);
}

}  // namespace
}  // namespace exo::db
