#pragma once
// A refused input as data: which field, which rule, the limit and the value. Each layer
// that validates (core's exercises, db's subjects and records) reports these; the CLI
// prints `message` (English), the GUI words the issue itself in the user's language.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace exo {

enum class ValidationRule {
    Required,        // empty
    TooLong,         // limit: the most characters
    BadCharacter,    // value: the character's code
    NotOneOf,        // a choice outside the accepted set
    NotFinite,       // not a number
    NotPositive,     // must be above 0
    BelowMinimum,    // value below limit
    AboveMaximum,    // value above limit
    OutOfRange,      // value outside [limit, limit_high]
    NotBelow,        // value must be below limit (a minimum below its maximum...)
    RampInTooShort,  // limit: the shortest ramp-in that keeps the joint's speed and acceleration
    Duplicate,       // a unique key already in use
    NotFound,        // no record with this key
};

struct ValidationIssue {
    std::string field;  // the input's name, as the config and the CLI spell it
    int joint = -1;     // 0 shoulder, 1 elbow; -1: not one joint's
    ValidationRule rule = ValidationRule::Required;
    double value = 0.0;
    double limit = 0.0;
    std::optional<double> limit_high;  // OutOfRange: the top of the accepted range
    std::string message;               // English, for the CLI and the logs
};

using ValidationIssues = std::vector<ValidationIssue>;

// Thrown by the validating functions: the first issue's message as what(), every issue
// found as data.
class InvalidInput : public std::invalid_argument {
  public:
    explicit InvalidInput(ValidationIssues issues)
        : std::invalid_argument(issues.empty() ? std::string("invalid input")
                                               : issues.front().message),
          issues_(std::move(issues)) {}
    const ValidationIssues& issues() const noexcept { return issues_; }

  private:
    ValidationIssues issues_;
};

// Throws InvalidInput when `issues` is not empty.
inline void throwIfAny(ValidationIssues issues) {
    if (!issues.empty()) throw InvalidInput(std::move(issues));
}

}  // namespace exo
