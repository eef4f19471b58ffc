#include <gtest/gtest.h>

#include <numbers>

#include "db/db_error.h"
#include "db/exercise_repository.h"
#include "db/exercise_snapshot.h"
#include "db_test_support.h"
#include "engine_fixture.h"

namespace exo::db {
namespace {

using test::deviceLimits;
using test::OnEachEngine;
using test::subjectS2;

class Subjects : public OnEachEngine {};
class Exercises : public OnEachEngine {};
EXO_ON_EACH_ENGINE(Subjects);
EXO_ON_EACH_ENGINE(Exercises);

// The add must fail with a message containing `needle`, and store nothing.
template <typename Add>
void expectRefused(Connection& c, const std::string& table, Add add, const std::string& needle) {
    const auto before = c.queryInt("SELECT count(*) FROM " + table);
    try {
        add();
        FAIL() << "not refused; expected: " << needle;
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_EQ(c.queryInt("SELECT count(*) FROM " + table), before);
}

TEST_P(Subjects, AddListShowArchive) {
    Database db(location());
    SubjectRepository subjects(db.connection());
    Subject s = subjectS2();
    s.dominant_side = "right";
    s.rom[1] = RangeOfMotion{0.2, 2.0};
    s.notes = "left shoulder pain in 2024";
    const auto id = subjects.add(s, deviceLimits());
    EXPECT_GT(id, 0);
    const Subject back = subjects.getByCode("S2-0001");
    EXPECT_EQ(back.id, id);
    EXPECT_EQ(back.sex, 'M');
    EXPECT_EQ(back.birth_year, 1980);
    EXPECT_EQ(back.body_mass_kg, 95.0);
    EXPECT_EQ(back.height_m, 1.88);
    EXPECT_EQ(back.dominant_side, std::optional<std::string>("right"));
    EXPECT_FALSE(back.rom[0].has_value());
    EXPECT_EQ(back.rom[1], (RangeOfMotion{0.2, 2.0}));
    EXPECT_EQ(back.notes, s.notes);
    EXPECT_FALSE(back.created_at.empty());

    subjects.setArchived("S2-0001", true);
    EXPECT_TRUE(subjects.list(false).empty());
    ASSERT_EQ(subjects.list(true).size(), 1u);
    EXPECT_TRUE(subjects.list(true)[0].archived);
}

// verifies: RC-40
TEST_P(Subjects, InvalidSubjectsAreRefusedWithTheReason) {
    Database db(location());
    SubjectRepository subjects(db.connection());
    auto with = [&](auto change, const std::string& needle) {
        Subject s = subjectS2();
        change(s);
        expectRefused(
            db.connection(), "subject", [&] { subjects.add(s, deviceLimits()); }, needle);
    };
    with([](Subject& s) { s.code = ""; }, "1 to 32 characters");
    with([](Subject& s) { s.code = "Jane Doe"; }, "pseudonymous code");
    with([](Subject& s) { s.sex = 'X'; }, "must be F or M");
    with([](Subject& s) { s.birth_year = 1850; }, "birth year 1850 must be between 1900");
    with([](Subject& s) { s.body_mass_kg = 500.0; }, "S2-0001:");
    with([](Subject& s) { s.height_m = 0.3; }, "S2-0001:");
    with([](Subject& s) { s.dominant_side = "both"; }, "must be left or right");
    with([](Subject& s) { s.rom[0] = RangeOfMotion{1.0, 0.5}; }, "must be below max");
    with(
        [](Subject& s) {
            s.rom[1] = RangeOfMotion{-0.5, 2.0};
        },
        "joint 2 (elbow) [-0.5, 2] rad must lie inside the device's range");
    subjects.add(subjectS2(), deviceLimits());
    expectRefused(
        db.connection(), "subject", [&] { subjects.add(subjectS2(), deviceLimits()); },
        "already exists");
    EXPECT_THROW(subjects.setArchived("NOPE", true), ValidationError);
}

ExerciseRecord gentleExercise() {
    ExerciseRecord r;
    r.exercise.name = "gentle";
    r.exercise.duration = 30.0;
    r.exercise.joints[0] = {0.5, 0.2, 0.3, 0.1};
    r.exercise.joints[1] = {1.0, 0.3, 0.4, -std::numbers::pi / 2};
    r.exercise.start_position = Vec2(0.5, 0.8);
    r.ramp_in_s = 2.5;
    r.notes = "for week one";
    return r;
}

TEST_P(Exercises, RoundTripAndList) {
    Database db(location());
    ExerciseRepository exercises(db.connection());
    exercises.add(gentleExercise(), deviceLimits());
    const ExerciseRecord back = exercises.getByName("gentle");
    const ExerciseRecord want = gentleExercise();
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(back.exercise.joints[j].A, want.exercise.joints[j].A);
        EXPECT_EQ(back.exercise.joints[j].B, want.exercise.joints[j].B);
        EXPECT_EQ(back.exercise.joints[j].omega, want.exercise.joints[j].omega);
        EXPECT_EQ(back.exercise.joints[j].phi, want.exercise.joints[j].phi);
    }
    EXPECT_EQ(back.exercise.start_position, want.exercise.start_position);
    EXPECT_EQ(back.ramp_in_s, 2.5);
    EXPECT_EQ(back.notes, "for week one");
    EXPECT_FALSE(back.is_preset);
    const auto all = exercises.list();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].exercise.name, "gentle");
    EXPECT_EQ(all[1].exercise.name, "paper");
}

// verifies: RC-24
TEST_P(Exercises, InvalidExercisesAreRefusedWithTheReason) {
    Database db(location());
    ExerciseRepository exercises(db.connection());
    auto with = [&](auto change, const std::string& needle) {
        ExerciseRecord r = gentleExercise();
        change(r);
        expectRefused(
            db.connection(), "exercise", [&] { exercises.add(r, deviceLimits()); }, needle);
    };
    with([](ExerciseRecord& r) { r.exercise.name = ""; }, "1 to 64 characters");
    with([](ExerciseRecord& r) { r.exercise.duration = 0.0; }, "positive number of seconds");
    with([](ExerciseRecord& r) { r.ramp_in_s = 30.0; }, "shorter than the duration");
    with([](ExerciseRecord& r) { r.ramp_in_s = -1.0; }, "at least 0");
    with([](ExerciseRecord& r) { r.exercise.joints[1] = {2.2, 0.5, 0.5, 0.0}; }, "joint 2 (elbow)");
    with([](ExerciseRecord& r) { r.exercise.name = "paper"; }, "already exists");
}

TEST(ExerciseSnapshot, ReadsBackBitForBit) {
    const ExerciseRecord want = gentleExercise();
    const ExerciseRecord back = exerciseFromSnapshotYaml(exerciseSnapshotYaml(want));
    EXPECT_EQ(back.exercise.name, want.exercise.name);
    EXPECT_EQ(back.exercise.duration, want.exercise.duration);
    EXPECT_EQ(back.exercise.start_position, want.exercise.start_position);
    for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(back.exercise.joints[j].phi, want.exercise.joints[j].phi);
        EXPECT_EQ(back.exercise.joints[j].omega, want.exercise.joints[j].omega);
    }
    EXPECT_EQ(back.ramp_in_s, want.ramp_in_s);
    EXPECT_EQ(back.notes, want.notes);
}

}  // namespace
}  // namespace exo::db
