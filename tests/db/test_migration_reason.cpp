// Schema 9 (after issue 21): why a joint was not fitted, as a code with its figures. A file of
// version 8 keeps its fits: a joint not fitted keeps its English words and reads back with the
// code TextOnly (shown in those words), a fitted one with None; new fits store their code.
#include <gtest/gtest.h>

#include "db/db_error.h"
#include "db/impedance_repository.h"
#include "db/migrations.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

TEST(Migrations, ReasonCodeVersionKeepsVersion8sWordsAsTextOnly) {
    ASSERT_GE(latestSchemaVersion(), 9);
    test::TempDir dir;
    const std::string path = dir.file("v8.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        ASSERT_EQ(migrate(c, 8), 8);
        c.exec(
            "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
            "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
        c.exec(
            "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, "
            "controller_kind, config_snapshot, backend, realtime, status, ended_at, kind) "
            "VALUES (1, 'assessment', '', 'assessment-pd', '', 'sim', 0, 'completed', 'x', "
            "'assessment')");
        c.exec(
            "INSERT INTO session_impedance (session_id, from_assessment, estimator_version) "
            "VALUES (1, 1, 1)");
        c.exec(
            "INSERT INTO session_impedance_joint (session_id, joint, fitted, why_not, stiffness, "
            "damping, r2, samples, single_speed_band) VALUES (1, 0, 1, '', 3.0, 0.4, 0.98, "
            "42000, 0)");
        c.exec(
            "INSERT INTO session_impedance_joint (session_id, joint, fitted, why_not, samples, "
            "single_speed_band) VALUES (1, 1, 0, 'too slow: the elbow never moved faster than "
            "0.031 rad/s (a fit needs more than 0.05 rad/s)', 0, 0)");
    }
    Database db(path);
    EXPECT_EQ(db.openReport().version_before, 8);
    EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
    ImpedanceRepository repo(db.connection());
    const auto old = repo.find(1);
    ASSERT_TRUE(old.has_value());
    EXPECT_TRUE(old->joints[0].fitted);
    EXPECT_EQ(old->joints[0].reason.code, NotFittedCode::None);
    EXPECT_EQ(old->joints[0].stiffness.value, 3.0);
    EXPECT_FALSE(old->joints[1].fitted);
    EXPECT_EQ(old->joints[1].reason.code, NotFittedCode::TextOnly);
    EXPECT_EQ(old->joints[1].why_not,
              "too slow: the elbow never moved faster than 0.031 rad/s (a fit needs more than "
              "0.05 rad/s)");
    EXPECT_EQ(db.connection().queryInt(
                  "SELECT count(*) FROM session_impedance_joint WHERE why_not_measured IS NOT "
                  "NULL OR why_not_needed IS NOT NULL"),
              0);

    // A new fit of the same session stores its code and figures, and the text beside them.
    StoredImpedance imp = *old;
    imp.joints[1].reason = {NotFittedCode::TooSmallRange, 1, 0.12, 0.2};
    imp.joints[1].why_not = "too small a range";
    repo.save(imp);
    EXPECT_EQ(db.connection().queryInt(
                  "SELECT why_not_code FROM session_impedance_joint WHERE joint = 1"),
              static_cast<int>(NotFittedCode::TooSmallRange));
    const auto back = repo.find(1);
    EXPECT_EQ(back->joints[1].reason.code, NotFittedCode::TooSmallRange);
    EXPECT_EQ(back->joints[1].reason.measured, 0.12);
    EXPECT_EQ(back->joints[1].reason.needed, 0.2);
    // The text column's rule of schema 8 still holds: a joint not fitted has words.
    EXPECT_THROW(
        db.connection().exec("UPDATE session_impedance_joint SET why_not = '' WHERE joint = 1"),
        DbError);
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_integrity_check WHERE "
                                       "integrity_check <> 'ok'"),
              0);
}

}  // namespace
}  // namespace exo::db
