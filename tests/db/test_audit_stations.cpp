// The audit trail with several stations (schema 14): each row names its station and its
// clock and is hashed in format 2; rows hashed before (format 1) still verify; on a server
// two stations appending at once keep one chain, and the stations' role cannot edit it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/audit_witness.h"
#include "db/database.h"
#include "db/db_error.h"
#include "db/migrations.h"
#include "db/pg_station_role.h"
#include "db/statement.h"
#include "db/station_witness.h"
#include "db/utc_time.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

AuditRecord editOf(const std::string& code) {
    AuditRecord r =
        auditRecord(AuditUser{}, audit_action::kSubjectEdit, audit_object::kSubject, code);
    r.subject_code = code;
    r.changes = R"({"notes":{"old":"a","new":"b"}})";
    return r;
}

class AuditStations : public test::OnEachEngine {};
EXO_ON_EACH_ENGINE(AuditStations);

// verifies: RC-34
TEST_P(AuditStations, NewRowsNameTheirStationAndClockInTheirHash) {
    const test::StationName station("room-2");
    Database db(location());
    Connection& c = db.connection();
    audit::append(c, editOf("P-1"));
    AuditRecord rescued = editOf("P-1");
    rescued.at = *parseIsoUtc("2026-01-01T10:00:00.000Z");  // a rescue keeps its own time
    audit::append(c, rescued);
    const auto rows = audit::list(c);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].station, "room-2");
    EXPECT_EQ(rows[0].hash_format, kAuditHashFormat);
    EXPECT_EQ(rows[0].clock, onServer() ? "server" : "station");
    EXPECT_EQ(rows[1].clock, "station");
    EXPECT_EQ(rows[1].t_utc, "2026-01-01T10:00:00.000Z");
    EXPECT_TRUE(audit::verify(c).ok);
    // The station and the clock are hashed: a row moved to another station is named.
    c.exec("DROP TRIGGER audit_append_only_update" + std::string(onServer() ? " ON audit" : ""));
    c.exec("UPDATE audit SET station = 'room-1' WHERE id = 1");
    const AuditVerification v = audit::verify(c);
    EXPECT_FALSE(v.ok);
    EXPECT_EQ(v.bad_row, 1);
}

// verifies: RC-34
TEST_P(AuditStations, RowsHashedBeforeSchema14StillVerifyAfterTheMigration) {
    {
        Connection c(location(), Connection::Mode::ReadWriteCreate);
        migrate(c, 13);
        // Two rows as version 13 wrote them: no station, no clock, hashed in format 1.
        std::string prev(64, '0');
        for (int id = 1; id <= 2; ++id) {
            AuditRow row;
            row.id = id;
            row.t_utc = "2026-12-20T09:00:0" + std::to_string(id) + ".000Z";
            row.user_id = kBeforeAccountsUserId;
            row.user_name = kBeforeAccountsUserName;
            row.action = audit_action::kSubjectCreate;
            row.object_type = audit_object::kSubject;
            row.object_id = "P-" + std::to_string(id);
            row.changes = "{}";
            row.prev_hash = prev;
            row.hash_format = 1;
            row.hash = audit::rowHash(row);
            c.prepare(
                 "INSERT INTO audit (id, t_utc, user_id, user_name, action, object_type, "
                 "object_id, changes, prev_hash, hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
                .bind(1, row.id)
                .bind(2, row.t_utc)
                .bind(3, row.user_id)
                .bind(4, row.user_name)
                .bind(5, row.action)
                .bind(6, row.object_type)
                .bind(7, row.object_id)
                .bind(8, row.changes)
                .bind(9, row.prev_hash)
                .bind(10, row.hash)
                .run();
            prev = row.hash;
        }
    }
    Database db(location());  // migrates to the latest version
    EXPECT_EQ(db.openReport().version_before, 13);
    Connection& c = db.connection();
    audit::append(c, editOf("P-1"));
    const auto rows = audit::list(c);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].hash_format, 1);
    EXPECT_FALSE(rows[0].station.has_value());
    EXPECT_EQ(rows[2].hash_format, kAuditHashFormat);
    const AuditVerification v = audit::verify(c);
    EXPECT_TRUE(v.ok) << v.problem;
    EXPECT_EQ(v.rows_checked, 3);
}

class AuditOnServer : public test::OnServer {};

// Two stations (two connections, two threads) appending at the same moments: without the
// chain's lock both would read one head and the second's row would fail (or fork the chain).
// verifies: RC-34
TEST_F(AuditOnServer, TwoStationsAppendingAtOnceKeepOneChain) {
    { Database create(location()); }
    constexpr int kEach = 40;
    std::vector<std::string> errors(2);
    std::vector<std::thread> stations;
    for (int s = 0; s < 2; ++s) {
        stations.emplace_back([&, s] {
            try {
                Database db(location());
                for (int i = 0; i < kEach; ++i) {
                    AuditRecord r = editOf("P-" + std::to_string(s));
                    r.station = s == 0 ? "room-1" : "room-2";
                    audit::append(db.connection(), r);
                }
            } catch (const std::exception& e) {
                errors[s] = e.what();
            }
        });
    }
    for (auto& t : stations) t.join();
    EXPECT_EQ(errors[0], "");
    EXPECT_EQ(errors[1], "");
    Database db(location());
    const AuditVerification v = audit::verify(db.connection());
    EXPECT_TRUE(v.ok) << v.problem;
    EXPECT_EQ(v.rows_checked, 2 * kEach);
    const auto rows = audit::list(db.connection());
    int room1 = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].id, static_cast<std::int64_t>(i + 1));
        if (i > 0) {
            EXPECT_GE(rows[i].t_utc, rows[i - 1].t_utc) << "the server's clock orders them";
        }
        room1 += rows[i].station == "room-1";
    }
    EXPECT_EQ(room1, kEach);
}

// A database owned by `owner`, a station's login role in exorehab_station; their URIs.
struct ClinicRoles {
    std::string owner_uri;
    std::string station_uri;
};

ClinicRoles makeClinic(const std::string& database, const std::string& superuser_uri,
                       const std::string& socket_dir) {
    Connection admin(superuser_uri, Connection::Mode::ReadWrite);
    admin.exec(R"sql(
DO $$ BEGIN
  IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'clinic_owner') THEN
    CREATE ROLE clinic_owner LOGIN;
  END IF;
  IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'exorehab_station') THEN
    CREATE ROLE exorehab_station NOLOGIN;
  END IF;
  IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'room_1') THEN
    CREATE ROLE room_1 LOGIN IN ROLE exorehab_station;
  END IF;
END $$)sql");
    admin.exec("CREATE DATABASE " + database + " OWNER clinic_owner");
    const auto uri = [&](const std::string& user) {
        return "postgresql:///" + database + "?host=" + socket_dir + "&user=" + user;
    };
    return {uri("clinic_owner"), uri("room_1")};
}

// verifies: RC-34
TEST_F(AuditOnServer, TheStationsRoleAppendsButCannotEditTheTrail) {
    const ClinicRoles clinic = makeClinic("clinic_roles", superuserUri(), server().socketDir());
    {
        Database owner(clinic.owner_uri);  // creates the schema and grants the stations' role
        audit::append(owner.connection(), editOf("P-1"));
    }
    Database station(clinic.station_uri);
    Connection& c = station.connection();
    audit::append(c, editOf("P-2"));  // the head moves by the owner's trigger
    EXPECT_TRUE(audit::verify(c).ok);
    for (const char* edit :
         {"UPDATE audit SET changes = '{}' WHERE id = 1", "DELETE FROM audit WHERE id = 2",
          "TRUNCATE audit", "UPDATE audit_head SET last_id = 1", "DELETE FROM audit_head",
          "ALTER TABLE audit DISABLE TRIGGER USER"}) {
        try {
            c.exec(edit);
            ADD_FAILURE() << "the station's role could: " << edit;
        } catch (const DbError& e) {
            const std::string what = e.what();
            EXPECT_TRUE(what.find("permission denied") != std::string::npos ||
                        what.find("must be owner") != std::string::npos)
                << edit << ": " << what;
        }
    }
    EXPECT_FALSE(grantStationRole(c)) << "a station does not own the schema";
    // A superuser can get past roles and triggers: the chain names the row it changed.
    Connection super("postgresql:///clinic_roles?host=" + server().socketDir() + "&user=exorehab",
                     Connection::Mode::ReadWrite);
    super.exec("ALTER TABLE audit DISABLE TRIGGER audit_append_only_update");
    super.exec(R"(UPDATE audit SET changes = '{"notes":{"old":"a","new":"x"}}' WHERE id = 2)");
    const AuditVerification v = audit::verify(c);
    EXPECT_FALSE(v.ok);
    EXPECT_EQ(v.bad_row, 2);
}

// Whoever owns the server can rewrite a row and recompute every hash after it: the chain then
// verifies, but the head this station wrote down after its last commit no longer matches.
// verifies: RC-34
TEST_F(AuditOnServer, AStationsOwnLastHeadCatchesARecomputedChain) {
    Database db(location());
    Connection& c = db.connection();
    for (int i = 0; i < 3; ++i) audit::append(c, editOf("P-1"));
    const auto path = stationWitnessPath(c);
    ASSERT_TRUE(path.has_value());
    EXPECT_EQ(c.witnessProblem(), "");
    std::ifstream in(*path);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const auto witnessed = audit::parseWitnessedHeads(text);
    ASSERT_EQ(witnessed.size(), 1u) << text;
    EXPECT_EQ(witnessed[0].head.row, 3);
    EXPECT_EQ(witnessed[0].head.hash, audit::currentHead(c).hash);
    EXPECT_TRUE(audit::checkWitnessedHeads(c, witnessed).ok());
    {  // the forger, as the server's superuser: row 2 changed, rows 2 and 3 and the head rehashed
        Connection super(location(), Connection::Mode::ReadWrite);
        super.exec(
            "ALTER TABLE audit DISABLE TRIGGER USER; ALTER TABLE audit_head DISABLE "
            "TRIGGER USER");
        auto rows = audit::list(super);
        rows[1].changes = R"({"notes":{"old":"a","new":"forged"}})";
        for (std::size_t i = 1; i < rows.size(); ++i) {
            rows[i].prev_hash = rows[i - 1].hash;
            rows[i].hash = audit::rowHash(rows[i]);
            super.prepare("UPDATE audit SET changes = ?, prev_hash = ?, hash = ? WHERE id = ?")
                .bind(1, rows[i].changes)
                .bind(2, rows[i].prev_hash)
                .bind(3, rows[i].hash)
                .bind(4, rows[i].id)
                .run();
        }
        super.prepare("UPDATE audit_head SET hash = ? WHERE id = 1").bind(1, rows[2].hash).run();
    }
    EXPECT_TRUE(audit::verify(c).ok) << "the recomputed chain holds together by itself";
    const audit::WitnessCheck check = audit::checkWitnessedHeads(c, witnessed);
    EXPECT_FALSE(check.ok());
}

}  // namespace
}  // namespace exo::db
