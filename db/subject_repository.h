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
#include "core/validation/validation_issue.h"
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

// The names of a subject's fields in its ValidationIssues, and the bounds they are held to.
namespace subject_field {
inline constexpr const char* kCode = "code";
inline constexpr const char* kSex = "sex";
inline constexpr const char* kBirthYear = "birth_year";
inline constexpr const char* kBodyMass = "body_mass_kg";
inline constexpr const char* kHeight = "height_m";
inline constexpr const char* kDominantSide = "dominant_side";
inline constexpr const char* kRangeOfMotion = "rom";  // `joint` says which
}  // namespace subject_field
inline constexpr std::size_t kSubjectCodeMaxLength = 32;
inline constexpr int kBirthYearMin = 1900;

// Every field's fault (a field may have one at most); empty when the subject is valid.
// `device_limits`: a therapist's range must lie inside the device's.
ValidationIssues subjectIssues(const Subject& s,
                               const std::array<JointLimits, kJoints>& device_limits);
// Throws ValidationError carrying subjectIssues (the first one's message as what()).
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
    // Removes a subject who has no sessions (undoing their registration). Throws
    // ValidationError for an unknown code or one with sessions.
    void remove(const std::string& code);

  private:
    Connection& c_;
};

}  // namespace exo::db
