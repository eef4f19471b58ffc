#include "db/subject_repository.h"

#include <cctype>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "db/db_error.h"
#include "db/sql_dialect.h"
#include "db/statement.h"

namespace exo::db {
namespace {

constexpr const char* kColumns =
    "id, code, sex, birth_year, body_mass_kg, height_m, dominant_side, rom_shoulder_min, "
    "rom_shoulder_max, rom_elbow_min, rom_elbow_max, notes, archived, created_at, updated_at";

int currentYear() {
    const auto today = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
    return static_cast<int>(std::chrono::year_month_day(today).year());
}

Subject readSubject(const Statement& s) {
    Subject r;
    r.id = s.getInt(0);
    r.code = s.getText(1);
    r.sex = s.getText(2).empty() ? '?' : s.getText(2)[0];
    r.birth_year = static_cast<int>(s.getInt(3));
    r.body_mass_kg = s.getDouble(4);
    r.height_m = s.getDouble(5);
    r.dominant_side = s.getOptionalText(6);
    for (int j = 0; j < kJoints; ++j) {
        const auto lo = s.getOptionalDouble(7 + 2 * j);
        const auto hi = s.getOptionalDouble(8 + 2 * j);
        if (lo && hi) r.rom[j] = RangeOfMotion{*lo, *hi};
    }
    r.notes = s.getText(11);
    r.archived = s.getInt(12) != 0;
    r.created_at = s.getText(13);
    r.updated_at = s.getText(14);
    return r;
}

}  // namespace

namespace {

ValidationIssue issue(const char* field, int joint, ValidationRule rule, double value, double limit,
                      std::optional<double> limit_high, std::string message) {
    return {field, joint, rule, value, limit, limit_high, std::move(message)};
}

void checkCode(const std::string& code, ValidationIssues& out) {
    if (code.empty() || code.size() > kSubjectCodeMaxLength) {
        out.push_back(
            issue(subject_field::kCode, -1,
                  code.empty() ? ValidationRule::Required : ValidationRule::TooLong,
                  static_cast<double>(code.size()), static_cast<double>(kSubjectCodeMaxLength),
                  std::nullopt,
                  fmt::format(
                      "subject code '{}' must have 1 to {} characters (letters, digits, '-', '_')",
                      code, kSubjectCodeMaxLength)));
        return;
    }
    for (char ch : code) {
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') {
            out.push_back(issue(subject_field::kCode, -1, ValidationRule::BadCharacter,
                                static_cast<unsigned char>(ch), 0.0, std::nullopt,
                                fmt::format("subject code '{}' has '{}': use letters, digits, "
                                            "'-' and '_' only (a pseudonymous code, never a name)",
                                            code, ch)));
            return;
        }
    }
}

void checkBody(const Subject& s, ValidationIssues& out) {
    if (!std::isfinite(s.body_mass_kg) || s.body_mass_kg < kBodyMassMin ||
        s.body_mass_kg > kBodyMassMax) {
        out.push_back(issue(subject_field::kBodyMass, -1, ValidationRule::OutOfRange,
                            s.body_mass_kg, kBodyMassMin, kBodyMassMax,
                            fmt::format("subject {}: body mass {} kg is outside the supported "
                                        "range {}..{} kg",
                                        s.code, s.body_mass_kg, kBodyMassMin, kBodyMassMax)));
    }
    if (!std::isfinite(s.height_m) || s.height_m < kHeightMin || s.height_m > kHeightMax) {
        out.push_back(issue(subject_field::kHeight, -1, ValidationRule::OutOfRange, s.height_m,
                            kHeightMin, kHeightMax,
                            fmt::format("subject {}: height {} m is outside the supported range "
                                        "{:.1f}..{:.1f} m",
                                        s.code, s.height_m, kHeightMin, kHeightMax)));
    }
}

void checkRanges(const Subject& s, const std::array<JointLimits, kJoints>& device_limits,
                 ValidationIssues& out) {
    for (int j = 0; j < kJoints; ++j) {
        if (!s.rom[j]) continue;
        const RangeOfMotion& r = *s.rom[j];
        const JointLimits& d = device_limits[j];
        if (!std::isfinite(r.min) || !std::isfinite(r.max) || r.min >= r.max) {
            out.push_back(issue(
                subject_field::kRangeOfMotion, j, ValidationRule::NotBelow, r.min, r.max,
                std::nullopt,
                fmt::format("range of motion of joint {} ({}): min {} rad must be below max {} rad",
                            j + 1, kJointNames[j], r.min, r.max)));
        } else if (r.min < d.position_min || r.max > d.position_max) {
            out.push_back(issue(
                subject_field::kRangeOfMotion, j, ValidationRule::OutOfRange,
                r.min < d.position_min ? r.min : r.max, d.position_min, d.position_max,
                fmt::format("range of motion of joint {} ({}) [{}, {}] rad must lie inside the "
                            "device's range [{}, {}] rad",
                            j + 1, kJointNames[j], r.min, r.max, d.position_min, d.position_max)));
        }
    }
}

}  // namespace

ValidationIssues subjectIssues(const Subject& s,
                               const std::array<JointLimits, kJoints>& device_limits) {
    ValidationIssues out;
    checkCode(s.code, out);
    if (s.sex != 'F' && s.sex != 'M') {
        out.push_back(issue(subject_field::kSex, -1, ValidationRule::NotOneOf, s.sex, 0.0,
                            std::nullopt, fmt::format("subject sex '{}' must be F or M", s.sex)));
    }
    const int year = currentYear();
    if (s.birth_year < kBirthYearMin || s.birth_year > year) {
        out.push_back(issue(subject_field::kBirthYear, -1, ValidationRule::OutOfRange, s.birth_year,
                            kBirthYearMin, year,
                            fmt::format("subject birth year {} must be between {} and {}",
                                        s.birth_year, kBirthYearMin, year)));
    }
    if (s.dominant_side && *s.dominant_side != "left" && *s.dominant_side != "right") {
        out.push_back(issue(
            subject_field::kDominantSide, -1, ValidationRule::NotOneOf, 0.0, 0.0, std::nullopt,
            fmt::format("subject dominant side '{}' must be left or right", *s.dominant_side)));
    }
    checkBody(s, out);
    checkRanges(s, device_limits, out);
    return out;
}

void validateSubject(const Subject& s, const std::array<JointLimits, kJoints>& device_limits) {
    if (ValidationIssues issues = subjectIssues(s, device_limits); !issues.empty()) {
        throw ValidationError(std::move(issues));
    }
}

namespace {

ValidationError unknownCode(const std::string& code) {
    return ValidationError(
        issue(subject_field::kCode, -1, ValidationRule::NotFound, 0.0, 0.0, std::nullopt,
              fmt::format("no subject with code '{}' (see `exorehab-cli subject list`)", code)));
}

}  // namespace

std::int64_t SubjectRepository::add(const Subject& s,
                                    const std::array<JointLimits, kJoints>& device_limits) {
    validateSubject(s, device_limits);
    if (findByCode(s.code)) {
        throw ValidationError(issue(
            subject_field::kCode, -1, ValidationRule::Duplicate, 0.0, 0.0, std::nullopt,
            fmt::format("a subject with code '{}' already exists: codes are unique, choose another",
                        s.code)));
    }
    Statement st = c_.prepare(
        "INSERT INTO subject (code, sex, birth_year, body_mass_kg, height_m, dominant_side, "
        "rom_shoulder_min, rom_shoulder_max, rom_elbow_min, rom_elbow_max, notes) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    st.bind(1, s.code).bind(2, std::string(1, s.sex)).bind(3, s.birth_year);
    st.bind(4, s.body_mass_kg).bind(5, s.height_m).bind(6, s.dominant_side);
    for (int j = 0; j < kJoints; ++j) {
        if (s.rom[j]) {
            st.bind(7 + 2 * j, s.rom[j]->min).bind(8 + 2 * j, s.rom[j]->max);
        } else {
            st.bindNull(7 + 2 * j).bindNull(8 + 2 * j);
        }
    }
    st.bind(11, s.notes);
    st.run();
    return c_.lastInsertId();
}

void SubjectRepository::update(const Subject& s,
                               const std::array<JointLimits, kJoints>& device_limits) {
    validateSubject(s, device_limits);
    getByCode(s.code);
    Statement st = c_.prepare(fmt::format(
        "UPDATE subject SET sex = ?, birth_year = ?, body_mass_kg = ?, height_m = ?, "
        "dominant_side = ?, rom_shoulder_min = ?, rom_shoulder_max = ?, rom_elbow_min = ?, "
        "rom_elbow_max = ?, notes = ?, updated_at = {} WHERE code = ?",
        utcNowSql(c_)));
    st.bind(1, std::string(1, s.sex)).bind(2, s.birth_year);
    st.bind(3, s.body_mass_kg).bind(4, s.height_m).bind(5, s.dominant_side);
    for (int j = 0; j < kJoints; ++j) {
        if (s.rom[j]) {
            st.bind(6 + 2 * j, s.rom[j]->min).bind(7 + 2 * j, s.rom[j]->max);
        } else {
            st.bindNull(6 + 2 * j).bindNull(7 + 2 * j);
        }
    }
    st.bind(10, s.notes).bind(11, s.code);
    st.run();
}

std::vector<Subject> SubjectRepository::list(bool include_archived) const {
    Statement st = c_.prepare(fmt::format("SELECT {} FROM subject {} ORDER BY code", kColumns,
                                          include_archived ? "" : "WHERE archived = 0"));
    std::vector<Subject> out;
    while (st.step()) out.push_back(readSubject(st));
    return out;
}

std::optional<Subject> SubjectRepository::findByCode(const std::string& code) const {
    Statement st = c_.prepare(fmt::format("SELECT {} FROM subject WHERE code = ?", kColumns));
    st.bind(1, code);
    if (!st.step()) return std::nullopt;
    return readSubject(st);
}

Subject SubjectRepository::getByCode(const std::string& code) const {
    auto s = findByCode(code);
    if (!s) throw unknownCode(code);
    return *s;
}

void SubjectRepository::remove(const std::string& code) {
    const Subject s = getByCode(code);
    Statement count = c_.prepare("SELECT COUNT(*) FROM session WHERE subject_id = ?");
    count.bind(1, s.id);
    count.step();
    if (count.getInt(0) > 0) {
        throw ValidationError(fmt::format(
            "subject '{}' has sessions and cannot be removed: archive it instead", code));
    }
    c_.prepare("DELETE FROM subject WHERE id = ?").bind(1, s.id).run();
}

void SubjectRepository::setArchived(const std::string& code, bool archived) {
    getByCode(code);
    Statement st = c_.prepare(fmt::format(
        "UPDATE subject SET archived = ?, updated_at = {} WHERE code = ?", utcNowSql(c_)));
    st.bind(1, archived ? 1 : 0).bind(2, code).run();
}

}  // namespace exo::db
