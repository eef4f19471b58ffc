#pragma once
// Exercises: per-joint sinusoids, duration, ramp-in. The paper's protocol is the
// preset named `paper`, seeded by the first migration.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/exercise/exercise.h"
#include "db/connection.h"

namespace exo::db {

struct ExerciseRecord {
    std::int64_t id = 0;     // 0 until stored
    Exercise exercise;       // exercise.name is the record's unique name
    double ramp_in_s = 0.0;  // amplitude ramps from 0 to full over this time (the record's)
    std::string notes;
    bool is_preset = false;
    std::string created_at;
};

// The exercise a session runs: the record's motion with the record's ramp-in applied
// (ramp_in_s is what the editor and the row hold; exercise.ramp_in follows it).
Exercise runnableExercise(const ExerciseRecord& r);

inline constexpr std::size_t kExerciseNameMaxLength = 64;

// Every fault of the record (its name, duration and ramp-in) and of its motion (core's
// exerciseIssues, fields in exo::exercise_field); empty when valid.
ValidationIssues exerciseRecordIssues(const ExerciseRecord& r,
                                      const std::array<JointLimits, kJoints>& device_limits);
// Throws ValidationError carrying exerciseRecordIssues (the first one's message as what()).
void validateExerciseRecord(const ExerciseRecord& r,
                            const std::array<JointLimits, kJoints>& device_limits);

// The row and its joints, unvalidated (for migrations); returns the id.
std::int64_t insertExerciseRow(Connection& c, const ExerciseRecord& r);

class ExerciseRepository {
  public:
    explicit ExerciseRepository(Connection& connection) : c_(connection) {}

    // Validates, refuses a name in use, stores in one transaction; returns the id.
    std::int64_t add(const ExerciseRecord& r,
                     const std::array<JointLimits, kJoints>& device_limits);
    // Removes a stored exercise that is not a preset (undoing its creation); sessions that
    // ran it keep their snapshot. Throws ValidationError for a preset or an unknown name.
    void remove(const std::string& name);
    std::vector<ExerciseRecord> list() const;
    std::optional<ExerciseRecord> findByName(const std::string& name) const;
    // Throws ValidationError when no exercise has this name.
    ExerciseRecord getByName(const std::string& name) const;

  private:
    Connection& c_;
};

}  // namespace exo::db
