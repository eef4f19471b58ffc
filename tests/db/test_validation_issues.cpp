// db's refusals as data: each subject field's fault with its rule and limits, a duplicate
// code or name as its own rule, and one subject's sessions read by one query.
#include <gtest/gtest.h>

#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/session_repository.h"
#include "db_test_support.h"

namespace exo::db {
namespace {

using test::deviceLimits;
using test::subjectS2;
using test::TempDir;

const ValidationIssue* issueOf(const ValidationIssues& issues, const char* field) {
    for (const auto& i : issues) {
        if (i.field == field) return &i;
    }
    return nullptr;
}

// verifies: RC-40
TEST(SubjectIssues, EachFieldHasItsOwn) {
    Subject s = subjectS2("Ana Lopez");
    s.body_mass_kg = 300.0;
    s.height_m = 0.5;
    s.birth_year = 1850;
    s.rom[1] = RangeOfMotion{1.0, 0.5};
    const ValidationIssues issues = subjectIssues(s, deviceLimits());
    EXPECT_EQ(issues.size(), 5u);
    const auto* code = issueOf(issues, subject_field::kCode);
    ASSERT_NE(code, nullptr);
    EXPECT_EQ(code->rule, ValidationRule::BadCharacter);
    EXPECT_EQ(code->value, ' ');
    const auto* mass = issueOf(issues, subject_field::kBodyMass);
    ASSERT_NE(mass, nullptr);
    EXPECT_EQ(mass->rule, ValidationRule::OutOfRange);
    EXPECT_EQ(mass->value, 300.0);
    EXPECT_EQ(mass->limit, kBodyMassMin);
    EXPECT_EQ(mass->limit_high, kBodyMassMax);
    const auto* height = issueOf(issues, subject_field::kHeight);
    ASSERT_NE(height, nullptr);
    EXPECT_EQ(height->limit, kHeightMin);
    EXPECT_EQ(height->limit_high, kHeightMax);
    const auto* year = issueOf(issues, subject_field::kBirthYear);
    ASSERT_NE(year, nullptr);
    EXPECT_EQ(year->limit, kBirthYearMin);
    const auto* rom = issueOf(issues, subject_field::kRangeOfMotion);
    ASSERT_NE(rom, nullptr);
    EXPECT_EQ(rom->joint, 1);
    EXPECT_EQ(rom->rule, ValidationRule::NotBelow);
    EXPECT_EQ(issueOf(issues, subject_field::kSex), nullptr);
}

TEST(SubjectIssues, TheThrownErrorCarriesThemWithItsEnglishText) {
    Subject s = subjectS2();
    s.height_m = 3.5;
    try {
        validateSubject(s, deviceLimits());
        FAIL() << "accepted";
    } catch (const ValidationError& e) {
        ASSERT_EQ(e.issues().size(), 1u);
        EXPECT_EQ(e.issues()[0].field, subject_field::kHeight);
        EXPECT_EQ(std::string(e.what()),
                  "subject S2-0001: height 3.5 m is outside the supported range 1.0..2.3 m");
    }
}

// verifies: RC-40
TEST(SubjectIssues, ADuplicateCodeIsItsOwnRule) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    SubjectRepository subjects(db.connection());
    subjects.add(subjectS2(), deviceLimits());
    try {
        subjects.add(subjectS2(), deviceLimits());
        FAIL() << "accepted";
    } catch (const ValidationError& e) {
        ASSERT_EQ(e.issues().size(), 1u);
        EXPECT_EQ(e.issues()[0].field, subject_field::kCode);
        EXPECT_EQ(e.issues()[0].rule, ValidationRule::Duplicate);
    }
}

TEST(ExerciseRecordIssues, ADuplicateNameIsItsOwnRule) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    ExerciseRecord r;
    r.exercise = paperProtocol();  // the preset is stored already
    try {
        ExerciseRepository(db.connection()).add(r, deviceLimits());
        FAIL() << "accepted";
    } catch (const ValidationError& e) {
        ASSERT_EQ(e.issues().size(), 1u);
        EXPECT_EQ(e.issues()[0].field, exercise_field::kName);
        EXPECT_EQ(e.issues()[0].rule, ValidationRule::Duplicate);
    }
}

TEST(ExerciseRecordIssues, ARampInNotShorterThanTheDuration) {
    ExerciseRecord r;
    r.exercise = paperProtocol();
    r.ramp_in_s = 50.0;
    const ValidationIssues issues = exerciseRecordIssues(r, deviceLimits());
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].field, exercise_field::kRampIn);
    EXPECT_EQ(issues[0].rule, ValidationRule::NotBelow);
    EXPECT_EQ(issues[0].limit, 40.0);
}

TEST(SessionsOfASubject, OneQueryNewestFirstOnlyTheirs) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    SubjectRepository subjects(db.connection());
    const auto a = subjects.add(subjectS2("A-1"), deviceLimits());
    const auto b = subjects.add(subjectS2("B-1"), deviceLimits());
    SessionRepository sessions(db.connection());
    auto begin = [&](std::int64_t subject) {
        SessionStart s;
        s.subject_id = subject;
        s.exercise_name = "paper";
        s.controller_kind = "nn-itsm";
        s.backend = "simulator";
        return sessions.begin(s);
    };
    const auto a1 = begin(a);
    begin(b);
    const auto a2 = begin(a);
    const auto mine = sessions.listForSubject(a);
    ASSERT_EQ(mine.size(), 2u);
    EXPECT_EQ(mine[0].id, a2);
    EXPECT_EQ(mine[1].id, a1);
    EXPECT_TRUE(sessions.listForSubject(b + 100).empty());
}

TEST(SubjectRemoval, OnlyWithoutSessions) {
    TempDir dir;
    Database db(dir.file("db.sqlite"));
    SubjectRepository subjects(db.connection());
    const auto id = subjects.add(subjectS2("A-1"), deviceLimits());
    subjects.add(subjectS2("B-1"), deviceLimits());
    SessionStart s;
    s.subject_id = id;
    s.exercise_name = "paper";
    s.controller_kind = "nn-itsm";
    s.backend = "simulator";
    SessionRepository(db.connection()).begin(s);
    EXPECT_THROW(subjects.remove("A-1"), ValidationError);
    subjects.remove("B-1");
    EXPECT_FALSE(subjects.findByCode("B-1").has_value());
    EXPECT_TRUE(subjects.findByCode("A-1").has_value());
}

}  // namespace
}  // namespace exo::db
