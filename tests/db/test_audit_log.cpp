// The audit trail: append-only, hash-chained, its head beside the chain; verify names the
// first row that does not match, or the rows removed from the end.
#include <gtest/gtest.h>

#include <string>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/db_error.h"
#include "db/transaction.h"
#include "db/utc_time.h"
#include "db_test_support.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

class AuditLog : public test::OnEachEngine {
  protected:
    // SQLite names a trigger alone, PostgreSQL with its table.
    void dropTrigger(Connection& c, const std::string& trigger) {
        c.exec(onServer() ? "DROP TRIGGER " + trigger + " ON audit" : "DROP TRIGGER " + trigger);
    }
};
EXO_ON_EACH_ENGINE(AuditLog);

std::int64_t appendMany(Connection& c, int n) {
    std::int64_t last = 0;
    for (int i = 1; i <= n; ++i) {
        AuditRecord r = auditRecord(AuditUser{}, audit_action::kSubjectEdit, audit_object::kSubject,
                                    "P-" + std::to_string(i % 3));
        r.subject_code = "P-" + std::to_string(i % 3);
        r.changes = R"({"notes":{"old":"a","new":"b"}})";
        last = audit::append(c, r);
    }
    return last;
}

// verifies: RC-34
TEST_P(AuditLog, AChainOfAppendsVerifies) {
    Database db(location());
    EXPECT_TRUE(audit::verify(db.connection()).ok);  // empty: holds
    EXPECT_EQ(appendMany(db.connection(), 20), 20);
    const AuditVerification v = audit::verify(db.connection());
    EXPECT_TRUE(v.ok) << v.problem;
    EXPECT_EQ(v.rows_checked, 20);
    const auto rows = audit::list(db.connection());
    ASSERT_EQ(rows.size(), 20u);
    EXPECT_EQ(rows[0].prev_hash, std::string(64, '0'));
    EXPECT_EQ(rows[1].prev_hash, rows[0].hash);
    EXPECT_EQ(rows[0].hash, audit::rowHash(rows[0]));
    EXPECT_EQ(rows[0].t_utc.size(), std::string("2026-12-17T16:40:10.123Z").size());
}

// verifies: RC-34
TEST_P(AuditLog, TriggersRefuseUpdateDeleteAndAHeadThatDoesNotFollow) {
    Database db(location());
    Connection& c = db.connection();
    appendMany(c, 3);
    EXPECT_THROW(c.exec("UPDATE audit SET changes = '{}' WHERE id = 2"), DbError);
    EXPECT_THROW(c.exec("DELETE FROM audit WHERE id = 3"), DbError);
    EXPECT_THROW(c.exec("UPDATE audit_head SET last_id = 2"), DbError);
    EXPECT_THROW(c.exec("DELETE FROM audit_head"), DbError);
    EXPECT_THROW(c.exec("INSERT INTO audit (id, t_utc, user_name, action, object_type, "
                        "object_id, changes, prev_hash, hash) VALUES (9, 'x', 'u', 'a', 'o', "
                        "'1', '{}', 'not the head', 'h')"),
                 DbError);
    EXPECT_TRUE(audit::verify(c).ok);
}

// verifies: RC-34
TEST_P(AuditLog, AnEditedRowIsNamed) {
    Database db(location());
    Connection& c = db.connection();
    appendMany(c, 20);
    dropTrigger(c, "audit_append_only_update");
    c.exec(R"(UPDATE audit SET changes = '{"notes":{"old":"a","new":"c"}}' WHERE id = 17)");
    const AuditVerification v = audit::verify(c);
    EXPECT_FALSE(v.ok);
    EXPECT_EQ(v.bad_row, 17);
    EXPECT_NE(v.problem.find("row 17"), std::string::npos) << v.problem;
}

// verifies: RC-34
TEST_P(AuditLog, ARowRemovedFromTheMiddleIsNamedByTheRowAfterIt) {
    Database db(location());
    Connection& c = db.connection();
    appendMany(c, 20);
    dropTrigger(c, "audit_append_only_delete");
    c.exec("DELETE FROM audit WHERE id = 9");
    const AuditVerification v = audit::verify(c);
    EXPECT_FALSE(v.ok);
    EXPECT_EQ(v.bad_row, 10);
    EXPECT_NE(v.problem.find("row 10"), std::string::npos) << v.problem;
}

// verifies: RC-34
TEST_P(AuditLog, RowsRemovedFromTheEndAreCaughtByTheHead) {
    Database db(location());
    Connection& c = db.connection();
    appendMany(c, 20);
    dropTrigger(c, "audit_append_only_delete");
    c.exec("DELETE FROM audit WHERE id >= 19");
    const AuditVerification v = audit::verify(c);
    EXPECT_FALSE(v.ok);
    EXPECT_NE(v.problem.find("ends at row 18"), std::string::npos) << v.problem;
    EXPECT_NE(v.problem.find("row 20"), std::string::npos) << v.problem;
    // A row appended afterwards follows the head, so the gap stays visible.
    appendMany(c, 1);
    EXPECT_EQ(audit::verify(c).bad_row, 21);
}

TEST_P(AuditLog, ARowCommitsAndRollsBackWithTheCallersTransaction) {
    Database db(location());
    Connection& c = db.connection();
    {
        Transaction tx(c);
        appendMany(c, 2);
        // An inner transaction (a repository's) is a savepoint: its failure undoes only it.
        try {
            Transaction inner(c);
            appendMany(c, 1);
            throw std::runtime_error("the edit failed");
        } catch (const std::runtime_error&) {
        }
        tx.commit();
    }
    {
        Transaction tx(c);
        appendMany(c, 5);
    }  // rolled back
    EXPECT_EQ(audit::list(c).size(), 2u);
    EXPECT_TRUE(audit::verify(c).ok);
}

TEST_P(AuditLog, ListFiltersBySubjectUserAndTime) {
    Database db(location());
    Connection& c = db.connection();
    AuditRecord old_row =
        auditRecord(AuditUser{}, audit_action::kSubjectCreate, audit_object::kSubject, "P-1");
    old_row.subject_code = "P-1";
    old_row.at = *parseIsoUtc("2026-01-01T10:00:00.000Z");
    audit::append(c, old_row);
    AuditRecord login = auditRecord(AuditUser{}, audit_action::kLogin, audit_object::kAccount,
                                    kBeforeAccountsUserName);
    login.user_name = "anna";
    login.user_id.reset();
    login.at = *parseIsoUtc("2026-06-01T10:00:00.000Z");
    audit::append(c, login);
    EXPECT_EQ(audit::list(c, {"P-1", std::nullopt, std::nullopt}).size(), 1u);
    EXPECT_EQ(audit::list(c, {std::nullopt, "anna", std::nullopt}).size(), 1u);
    EXPECT_EQ(audit::list(c, {std::nullopt, std::nullopt, "2026-03-01"}).size(), 1u);
    EXPECT_EQ(audit::list(c, {std::nullopt, std::nullopt, "2025-12-31"}).size(), 2u);
    EXPECT_THROW(checkIsoDateOrTime("yesterday"), std::invalid_argument);
    EXPECT_NO_THROW(checkIsoDateOrTime("2026-03-01"));
}

TEST_P(AuditLog, ChangesMustBeJson) {
    Database db(location());
    AuditRecord r = auditRecord(AuditUser{}, audit_action::kLogin, audit_object::kAccount, "x");
    r.changes = "not json";
    EXPECT_THROW(audit::append(db.connection(), r), DbError);
}

}  // namespace
}  // namespace exo::db
