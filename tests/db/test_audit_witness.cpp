// The audit chain against heads witnessed before: a chain rewritten with every hash
// recomputed passes audit::verify() but no longer holds a witnessed head.
#include <gtest/gtest.h>

#include <string>

#include "db/audit_actions.h"
#include "db/audit_log.h"
#include "db/audit_witness.h"
#include "db/db_error.h"
#include "db/statement.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

void appendMany(Connection& c, int n) {
    for (int i = 1; i <= n; ++i) {
        AuditRecord r = auditRecord(AuditUser{}, audit_action::kSubjectEdit, audit_object::kSubject,
                                    "P-" + std::to_string(i));
        r.changes = R"({"notes":{"old":"a","new":"b"}})";
        audit::append(c, r);
    }
}

// What whoever owns the file can do: drop the triggers, edit a row, recompute every hash
// from it on, and move the head: a chain that holds together again.
void rewriteFromRow(Connection& c, std::int64_t first, const std::string& user_name) {
    c.exec(
        "DROP TRIGGER audit_append_only_update; DROP TRIGGER audit_head_follows_chain; "
        "UPDATE audit SET user_name = '" +
        user_name + "' WHERE id = " + std::to_string(first));
    std::string prev;
    for (AuditRow row : audit::list(c)) {
        if (row.id < first) {
            prev = row.hash;
            continue;
        }
        row.prev_hash = prev;
        row.hash = audit::rowHash(row);
        Statement st = c.prepare("UPDATE audit SET prev_hash = ?1, hash = ?2 WHERE id = ?3");
        st.bind(1, row.prev_hash).bind(2, row.hash).bind(3, row.id).run();
        prev = row.hash;
    }
    Statement head = c.prepare("UPDATE audit_head SET hash = ?1 WHERE id = 1");
    head.bind(1, prev).run();
}

// verifies: RC-34
TEST(AuditWitness, ARewrittenChainThatVerifiesStillDisagreesWithAHeadWitnessedBefore) {
    TempDir dir;
    Database db(dir.file("a.sqlite"));
    appendMany(db.connection(), 5);
    const audit::Head at_five = audit::currentHead(db.connection());
    EXPECT_EQ(at_five.row, 5);
    // A report's line, copied with its surroundings, is a witness.
    const std::string report_text =
        "The audit trail when this report was made\n" + audit::headLine(at_five) + "\n";
    const auto witnessed = audit::parseWitnessedHeads(report_text);
    ASSERT_EQ(witnessed.size(), 1u);
    EXPECT_EQ(witnessed[0].line, 2);
    EXPECT_TRUE(audit::checkWitnessedHeads(db.connection(), witnessed).ok());

    appendMany(db.connection(), 3);  // the trail goes on: the witnessed row is still there
    EXPECT_TRUE(audit::checkWitnessedHeads(db.connection(), witnessed).ok());

    rewriteFromRow(db.connection(), 2, "mallory");
    const AuditVerification v = audit::verify(db.connection());
    EXPECT_TRUE(v.ok) << "the rewrite should hold together: " << v.problem;
    const audit::WitnessCheck check = audit::checkWitnessedHeads(db.connection(), witnessed);
    ASSERT_FALSE(check.ok());
    ASSERT_EQ(check.disagreements.size(), 1u);
    EXPECT_NE(check.disagreements[0].find("line 2: row 5"), std::string::npos)
        << check.disagreements[0];
    EXPECT_NE(check.disagreements[0].find("rewritten"), std::string::npos);
}

TEST(AuditWitness, AWitnessedRowThatIsGoneIsNamedAndAFileWithoutHeadsIsRefused) {
    TempDir dir;
    Database db(dir.file("a.sqlite"));
    appendMany(db.connection(), 2);
    const std::string far_ahead = "audit head: row 9, sha256 " + std::string(64, 'a');
    const auto check =
        audit::checkWitnessedHeads(db.connection(), audit::parseWitnessedHeads(far_ahead));
    ASSERT_EQ(check.disagreements.size(), 1u);
    EXPECT_NE(check.disagreements[0].find("row 9 was witnessed but is not in the chain"),
              std::string::npos)
        << check.disagreements[0];
    EXPECT_THROW(audit::parseWitnessedHeads("nothing here\nrow 3 but no hash\n"), ValidationError);
    // Upper-case hex, as some tools print it, is the same hash.
    std::string upper = audit::headLine(audit::currentHead(db.connection()));
    for (char& ch : upper) ch = static_cast<char>(std::toupper(ch));
    EXPECT_TRUE(
        audit::checkWitnessedHeads(db.connection(), audit::parseWitnessedHeads(upper)).ok());
}

}  // namespace
}  // namespace exo::db
