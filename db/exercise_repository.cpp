#include "db/exercise_repository.h"

#include <cmath>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/statement.h"
#include "db/transaction.h"

namespace exo::db {
namespace {

void readJoints(Connection& c, ExerciseRecord& r) {
    Statement st = c.prepare(
        "SELECT joint, a_rad, b_rad, omega_rad_s, phi_rad FROM exercise_joint "
        "WHERE exercise_id = ? ORDER BY joint");
    st.bind(1, r.id);
    int found = 0;
    while (st.step()) {
        const auto j = st.getInt(0);
        if (j < 0 || j >= kJoints) continue;
        r.exercise.joints[j] = {st.getDouble(1), st.getDouble(2), st.getDouble(3), st.getDouble(4)};
        ++found;
    }
    if (found != kJoints) {
        throw DbError(fmt::format("database '{}': exercise '{}' has {} joint rows instead of {}",
                                  c.path(), r.exercise.name, found, kJoints));
    }
}

std::vector<ExerciseRecord> query(Connection& c, const std::string& where,
                                  const std::string& name) {
    Statement st = c.prepare(
        "SELECT id, name, duration_s, ramp_in_s, start_q1, start_q2, is_preset, notes, "
        "created_at FROM exercise " +
        where + " ORDER BY name");
    if (!where.empty()) st.bind(1, name);
    std::vector<ExerciseRecord> out;
    while (st.step()) {
        ExerciseRecord r;
        r.id = st.getInt(0);
        r.exercise.name = st.getText(1);
        r.exercise.duration = st.getDouble(2);
        r.ramp_in_s = st.getDouble(3);
        r.exercise.ramp_in = r.ramp_in_s;
        if (!st.isNull(4) && !st.isNull(5))
            r.exercise.start_position = Vec2(st.getDouble(4), st.getDouble(5));
        r.is_preset = st.getInt(6) != 0;
        r.notes = st.getText(7);
        r.created_at = st.getText(8);
        out.push_back(std::move(r));
    }
    for (auto& r : out) readJoints(c, r);
    return out;
}

}  // namespace

Exercise runnableExercise(const ExerciseRecord& r) {
    Exercise e = r.exercise;
    e.ramp_in = r.ramp_in_s;
    return e;
}

ValidationIssues exerciseRecordIssues(const ExerciseRecord& r,
                                      const std::array<JointLimits, kJoints>& device_limits) {
    const Exercise& e = r.exercise;
    ValidationIssues out;
    if (e.name.empty() || e.name.size() > kExerciseNameMaxLength) {
        out.push_back({exercise_field::kName, -1,
                       e.name.empty() ? ValidationRule::Required : ValidationRule::TooLong,
                       static_cast<double>(e.name.size()),
                       static_cast<double>(kExerciseNameMaxLength), std::nullopt,
                       fmt::format("exercise name '{}' must have 1 to {} characters", e.name,
                                   kExerciseNameMaxLength)});
    }
    if (!std::isfinite(e.duration) || e.duration <= 0.0) {
        out.push_back({exercise_field::kDuration, -1, ValidationRule::NotPositive, e.duration, 0.0,
                       std::nullopt,
                       fmt::format("exercise '{}': duration {} s must be a positive number of "
                                   "seconds",
                                   e.name, e.duration)});
        return out;
    }
    if (!std::isfinite(r.ramp_in_s) || r.ramp_in_s < 0.0 || r.ramp_in_s >= e.duration) {
        out.push_back(
            {exercise_field::kRampIn, -1,
             r.ramp_in_s >= e.duration ? ValidationRule::NotBelow : ValidationRule::BelowMinimum,
             r.ramp_in_s, r.ramp_in_s >= e.duration ? e.duration : 0.0, std::nullopt,
             fmt::format("exercise '{}': ramp_in (ramp-in) {} s must be at least 0 and "
                         "shorter than the duration ({} s)",
                         e.name, r.ramp_in_s, e.duration)});
        return out;
    }
    for (ValidationIssue& i : exerciseIssues(runnableExercise(r), device_limits)) {
        i.message = fmt::format("exercise '{}': {}", e.name, i.message);
        out.push_back(std::move(i));
    }
    return out;
}

void validateExerciseRecord(const ExerciseRecord& r,
                            const std::array<JointLimits, kJoints>& device_limits) {
    if (ValidationIssues issues = exerciseRecordIssues(r, device_limits); !issues.empty()) {
        throw ValidationError(std::move(issues));
    }
}

std::int64_t insertExerciseRow(Connection& c, const ExerciseRecord& r) {
    const Exercise& e = r.exercise;
    Statement st = c.prepare(
        "INSERT INTO exercise (name, duration_s, ramp_in_s, start_q1, start_q2, is_preset, notes) "
        "VALUES (?, ?, ?, ?, ?, ?, ?)");
    st.bind(1, e.name).bind(2, e.duration).bind(3, r.ramp_in_s);
    if (e.start_position) {
        st.bind(4, (*e.start_position)[0]).bind(5, (*e.start_position)[1]);
    } else {
        st.bindNull(4).bindNull(5);
    }
    st.bind(6, r.is_preset ? 1 : 0).bind(7, r.notes).run();
    const std::int64_t id = c.lastInsertId();
    Statement joint = c.prepare(
        "INSERT INTO exercise_joint (exercise_id, joint, a_rad, b_rad, omega_rad_s, phi_rad) "
        "VALUES (?, ?, ?, ?, ?, ?)");
    for (int j = 0; j < kJoints; ++j) {
        const JointSinusoid& s = e.joints[j];
        joint.reset();
        joint.bind(1, id).bind(2, j).bind(3, s.A).bind(4, s.B).bind(5, s.omega).bind(6, s.phi);
        joint.run();
    }
    return id;
}

std::int64_t ExerciseRepository::add(const ExerciseRecord& r,
                                     const std::array<JointLimits, kJoints>& device_limits) {
    validateExerciseRecord(r, device_limits);
    if (findByName(r.exercise.name)) {
        throw ValidationError(ValidationIssue{
            exercise_field::kName, -1, ValidationRule::Duplicate, 0.0, 0.0, std::nullopt,
            fmt::format("an exercise named '{}' already exists: names are unique, choose another",
                        r.exercise.name)});
    }
    Transaction tx(c_);
    const std::int64_t id = insertExerciseRow(c_, r);
    tx.commit();
    return id;
}

void ExerciseRepository::remove(const std::string& name) {
    const ExerciseRecord r = getByName(name);
    if (r.is_preset) {
        throw ValidationError(fmt::format("exercise '{}' is a preset and cannot be removed", name));
    }
    // Sessions keep their own snapshot; their link to the exercise goes (ON DELETE SET NULL).
    c_.prepare("DELETE FROM exercise WHERE id = ?").bind(1, r.id).run();
}

std::vector<ExerciseRecord> ExerciseRepository::list() const { return query(c_, "", ""); }

std::optional<ExerciseRecord> ExerciseRepository::findByName(const std::string& name) const {
    auto found = query(c_, "WHERE name = ?", name);
    if (found.empty()) return std::nullopt;
    return found.front();
}

ExerciseRecord ExerciseRepository::getByName(const std::string& name) const {
    auto r = findByName(name);
    if (!r) {
        throw ValidationError(ValidationIssue{
            exercise_field::kName, -1, ValidationRule::NotFound, 0.0, 0.0, std::nullopt,
            fmt::format("no exercise named '{}' (see `exorehab-cli exercise list`; the paper's "
                        "protocol is 'paper')",
                        name)});
    }
    return *r;
}

}  // namespace exo::db
