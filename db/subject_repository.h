#pragma once
// Subjects: a pseudonymous code (never a name), body figures, the range of motion the
// therapist allows. Archived subjects are kept (their sessions refer to them).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/body_segments.h"
#include "core/model/plant_params.h"
#include "db/connection.h"

namespace exo::db {

struct RangeOfMotion {
    double min = 0.0;  // rad
    double max = 0.0;  // rad
    bool operator==(const RangeOfMotion&) const = default;
};

struct Subject {
    std::int64_t id = 0;  // 0 until stored
    std::string code;
    char sex = 'F';  // 'F' or 'M'
    int birth_year = 0;
    double body_mass_kg = 0.0;
    double height_m = 0.0;
    std::optional<std::string> dominant_side;  // "left" or "right"
    // Per joint (shoulder, elbow); none: the device's limits apply.
    std::array<std::optional<RangeOfMotion>, kJoints> rom{};
    std::string notes;
    bool archived = false;
    std::string created_at;
    std::string updated_at;

    Anthropometry body() const { return {body_mass_kg, height_m}; }
};

// Throws ValidationError naming the field, its value and what is accepted.
// `device_limits`: a therapist's range must lie inside the device's.
void validateSubject(const Subject& s, const std::array<JointLimits, kJoints>& device_limits);

class SubjectRepository {
  public:
    explicit SubjectRepository(Connection& connection) : c_(connection) {}

    // Validates, then stores; returns the id. Throws ValidationError for a duplicate code.
    std::int64_t add(const Subject& s, const std::array<JointLimits, kJoints>& device_limits);
    // Validates, then replaces every field but the code (the key) and the archived flag.
    // Throws ValidationError when no subject has s.code.
    void update(const Subject& s, const std::array<JointLimits, kJoints>& device_limits);
    std::vector<Subject> list(bool include_archived) const;
    std::optional<Subject> findByCode(const std::string& code) const;
    // Throws ValidationError when no subject has this code.
    Subject getByCode(const std::string& code) const;
    void setArchived(const std::string& code, bool archived);

  private:
    Connection& c_;
};

}  // namespace exo::db
