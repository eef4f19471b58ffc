// `db backup`: a copy of a live database, taken while a session records, is one consistent
// moment of it (whole chunks only), passes its checks, and reads back as the original.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <thread>

#include "db/database_backup.h"
#include "db/db_error.h"
#include "db/session_recorder.h"
#include "db/session_repository.h"
#include "db/telemetry_log.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

TEST(DatabaseBackup, ACopyTakenWhileASessionRecordsIsOneMomentOfItAndPassesItsChecks) {
    TempDir dir;
    Database db(dir.file("clinic.sqlite"));
    const std::int64_t id = test::beginSession(db);
    SessionRecorder recorder(db.openAnotherConnection(), id);
    recorder.start();
    std::uint64_t k = 0;
    for (; k < 3000; ++k) recorder.append(test::sampleAt(k));
    // The session goes on recording while the copy is taken.
    std::thread session([&recorder, k]() mutable {
        for (; k < 20000; ++k) recorder.append(test::sampleAt(k));
    });
    const BackupReport report = backupDatabase(db, dir.file("backup.sqlite"));
    session.join();
    const RecorderStats stats = recorder.stop();
    ASSERT_EQ(stats.samples_written, 20000u);

    EXPECT_TRUE(report.ok()) << report.audit.problem;
    EXPECT_TRUE(report.integrity_problems.empty());
    EXPECT_TRUE(report.audit.ok);
    EXPECT_EQ(report.sessions, 1);
    EXPECT_EQ(report.schema_version, db.connection().queryInt("PRAGMA user_version"));
    EXPECT_EQ(report.log_samples % 1000, 0);  // whole chunks: one committed moment
    EXPECT_LE(report.log_samples, 20000);
    struct stat st {};
    ASSERT_EQ(::stat(report.path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);  // health data
    EXPECT_EQ(report.bytes, static_cast<std::int64_t>(st.st_size));

    // Restored (opened as the application's database), it reads back sample for sample.
    Database restored(report.path);
    const auto back = TelemetryLogReader(restored.connection()).readAll(id);
    ASSERT_EQ(static_cast<std::int64_t>(back.size()), report.log_samples);
    for (std::uint64_t j = 0; j < back.size(); j += 113)
        test::expectSameSample(back[j], test::sampleAt(j));
    EXPECT_EQ(SessionRepository(restored.connection()).get(id).subject_id,
              SessionRepository(db.connection()).get(id).subject_id);
}

TEST(DatabaseBackup, ABackupNeverOverwritesAFile) {
    TempDir dir;
    Database db(dir.file("clinic.sqlite"));
    const std::string target = dir.file("yesterday.sqlite");
    std::ofstream(target) << "yesterday's backup";
    try {
        backupDatabase(db, target);
        FAIL() << "an existing file was overwritten";
    } catch (const DbError& e) {
        EXPECT_NE(std::string(e.what()).find("never overwrites"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
    }
    std::ifstream in(target);
    std::string content;
    std::getline(in, content);
    EXPECT_EQ(content, "yesterday's backup");
    EXPECT_THROW(backupDatabase(db, dir.file("no/such/folder/b.sqlite")), DbError);
}

}  // namespace
}  // namespace exo::db
