// Health data: the database folder is 0700 and the file 0600 (CLI and GUI both open it
// through db::Database), whatever the umask allows.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "db/database.h"
#include "db/db_error.h"
#include "db/subject_repository.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::TempDir;

unsigned modeOf(const std::string& path) {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
    return st.st_mode & 07777u;
}

// A permissive umask, so that the modes below are ours and not the environment's.
class FilePermissions : public ::testing::Test {
  protected:
    void SetUp() override { old_umask_ = ::umask(022); }
    void TearDown() override { ::umask(old_umask_); }

  private:
    mode_t old_umask_ = 022;
};

// verifies: RC-38
TEST_F(FilePermissions, NewFileIs0600AndNewFoldersAre0700) {
    TempDir dir;
    const std::string file = dir.file("a/b/exorehab.sqlite");
    {
        Database db(file);
        SubjectRepository(db.connection()).add(test::subjectS2(), test::deviceLimits());
        EXPECT_EQ(modeOf(file), 0600u);
        EXPECT_EQ(modeOf(file + "-wal"), 0600u);  // SQLite gives it the file's mode
    }
    EXPECT_EQ(modeOf(dir.file("a")), 0700u);
    EXPECT_EQ(modeOf(dir.file("a/b")), 0700u);
}

// verifies: RC-38
TEST_F(FilePermissions, DefaultFolderIs0700) {
    TempDir dir;
    const char* old = std::getenv("XDG_DATA_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_DATA_HOME", dir.file("data").c_str(), 1);
    const std::string path = defaultDatabasePath();
    { Database db(path); }
    if (old) {
        ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
    } else {
        ::unsetenv("XDG_DATA_HOME");
    }
    EXPECT_EQ(path, dir.file("data/exorehab/exorehab.sqlite"));
    EXPECT_EQ(modeOf(dir.file("data/exorehab")), 0700u);
    EXPECT_EQ(modeOf(path), 0600u);
}

// verifies: RC-38
TEST_F(FilePermissions, OurWorldReadableFileIsNarrowedTo0600) {
    TempDir dir;
    const std::string file = dir.file("old.sqlite");
    { Database db(file); }
    ASSERT_EQ(::chmod(file.c_str(), 0644), 0);
    { Database db(file); }
    EXPECT_EQ(modeOf(file), 0600u);
}

TEST_F(FilePermissions, AForeignFileKeepsItsMode) {
    TempDir dir;
    const std::string file = dir.file("notes.txt");
    std::ofstream(file) << "not a database, " << std::string(200, 'x') << "\n";
    ASSERT_EQ(::chmod(file.c_str(), 0644), 0);
    EXPECT_THROW(Database db(file), DbError);
    EXPECT_EQ(modeOf(file), 0644u);
}

TEST(SubjectUpdate, ReplacesTheFieldsAndValidates) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    SubjectRepository subjects(db.connection());
    Subject s = test::subjectS2();
    subjects.add(s, test::deviceLimits());
    s.body_mass_kg = 80.0;
    s.dominant_side = "left";
    s.rom[0] = RangeOfMotion{0.1, 1.5};
    s.notes = "better";
    subjects.update(s, test::deviceLimits());
    const Subject back = subjects.getByCode(s.code);
    EXPECT_EQ(back.body_mass_kg, 80.0);
    EXPECT_EQ(back.dominant_side, std::optional<std::string>("left"));
    EXPECT_EQ(back.rom[0], (RangeOfMotion{0.1, 1.5}));
    EXPECT_EQ(back.notes, "better");

    Subject tall = back;
    tall.height_m = 3.5;
    EXPECT_THROW(subjects.update(tall, test::deviceLimits()), ValidationError);
    EXPECT_EQ(subjects.getByCode(s.code).height_m, back.height_m);
    Subject unknown = back;
    unknown.code = "NOPE";
    EXPECT_THROW(subjects.update(unknown, test::deviceLimits()), ValidationError);
}

}  // namespace
}  // namespace exo::db
