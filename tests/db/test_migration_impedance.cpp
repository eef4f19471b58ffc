// Schema 8 (issue 21): the session's kind and the fitted impedance, on a file of the version
// before it. Version 7 is issue 20's; until it is merged the version before 8 is 6 here.
#include <gtest/gtest.h>

#include "db/db_error.h"
#include "db/impedance_repository.h"
#include "db/migrations.h"
#include "db/session_repository.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

int versionBefore(int version) {
    int before = 0;
    for (const Migration& m : migrations())
        if (m.version < version) before = m.version;
    return before;
}

TEST(Migrations, ImpedanceVersionKeepsOlderSessionsAsOrdinaryExercisesAndStoresFits) {
    ASSERT_GE(latestSchemaVersion(), 8);
    const int before = versionBefore(8);
    test::TempDir dir;
    const std::string path = dir.file("v7.sqlite");
    {
        Connection c(path, Connection::Mode::ReadWriteCreate);
        ASSERT_EQ(migrate(c, before), before);
        c.exec(
            "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m) "
            "VALUES ('OLD-1', 'F', 1970, 60, 1.6)");
        c.exec(
            "INSERT INTO session (subject_id, exercise_name, exercise_snapshot, "
            "controller_kind, config_snapshot, backend, realtime, status, ended_at) "
            "VALUES (1, 'paper', '', 'nn-itsm', '', 'sim', 0, 'completed', 'x')");
        c.exec(
            "INSERT INTO telemetry_chunk (session_id, seq, first_cycle, sample_count, t_first, "
            "t_last, layout_version, data) VALUES (1, 0, 0, 1, 0, 0, 2, x'00')");
        EXPECT_THROW(c.exec("SELECT kind FROM session"), DbError);
    }
    Database db(path);
    EXPECT_EQ(db.openReport().version_before, before);
    EXPECT_EQ(db.openReport().version_after, latestSchemaVersion());
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM telemetry_chunk"), 1);
    SessionRepository sessions(db.connection());
    EXPECT_EQ(sessions.get(1).kind, SessionKind::Exercise);

    // The old session's log can now be fitted and stored.
    StoredImpedance imp;
    imp.session_id = 1;
    for (StoredJointImpedance& j : imp.joints) {
        j.reason.code = NotFittedCode::TooShort;
        j.why_not = "too short";
    }
    ImpedanceRepository(db.connection()).save(imp);
    EXPECT_EQ(ImpedanceRepository(db.connection()).listForSubject(1).size(), 1u);
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_foreign_key_check"), 0);
    EXPECT_EQ(db.connection().queryInt("SELECT count(*) FROM pragma_integrity_check WHERE "
                                       "integrity_check <> 'ok'"),
              0);
}

}  // namespace
}  // namespace exo::db
