#include "ui/app/subjects/subject_field_check.h"

#include <QLocale>

#include "ui/app/common/units.h"

namespace exo::ui {
namespace {

bool is(const ValidationIssue& issue, const char* field) { return issue.field == field; }

QString number(double v) { return QLocale().toString(v, 'g', 6); }

}  // namespace

std::optional<SubjectField> SubjectFieldCheck::fieldOf(const ValidationIssue& issue) {
    namespace f = db::subject_field;
    if (is(issue, f::kCode)) return SubjectField::Code;
    if (is(issue, f::kSex)) return SubjectField::Sex;
    if (is(issue, f::kBirthYear)) return SubjectField::BirthYear;
    if (is(issue, f::kBodyMass)) return SubjectField::Mass;
    if (is(issue, f::kHeight)) return SubjectField::Height;
    if (is(issue, f::kDominantSide)) return SubjectField::DominantSide;
    if (is(issue, f::kRangeOfMotion)) {
        return issue.joint == 0 ? SubjectField::RomShoulder : SubjectField::RomElbow;
    }
    return std::nullopt;
}

QString SubjectFieldCheck::word(const ValidationIssue& issue) const {
    const auto field = fieldOf(issue);
    const QString high = number(issue.limit_high.value_or(issue.limit));
    switch (field.value_or(SubjectField::Code)) {
        case SubjectField::Code:
            switch (issue.rule) {
                case ValidationRule::Required:
                    return tr("Enter a code (1 to %1 characters)").arg(issue.limit);
                case ValidationRule::TooLong:
                    return tr("The code must have at most %1 characters").arg(issue.limit);
                case ValidationRule::Duplicate:
                    return tr("Another subject already has this code: choose another");
                case ValidationRule::NotFound:
                    return tr("No subject has this code any more");
                default:
                    return tr(
                        "Use letters, digits, '-' and '_' only: a pseudonymous code, never a name");
            }
        case SubjectField::Sex:
            return tr("Choose F or M");
        case SubjectField::BirthYear:
            return tr("Birth year must be between %1 and %2")
                .arg(static_cast<int>(issue.limit))
                .arg(static_cast<int>(issue.limit_high.value_or(issue.limit)));
        case SubjectField::Mass:
            return tr("Body mass must be between %1 and %2 kg").arg(number(issue.limit), high);
        case SubjectField::Height:
            return tr("Height must be between %1 and %2 m").arg(number(issue.limit), high);
        case SubjectField::DominantSide:
            return tr("Choose left or right");
        case SubjectField::RomShoulder:
        case SubjectField::RomElbow: {
            if (issue.rule == ValidationRule::NotBelow) {
                return tr("The minimum must be below the maximum");
            }
            return tr("The range must lie inside the device's range, %1 to %2")
                .arg(formatDegrees(issue.limit),
                     formatDegrees(issue.limit_high.value_or(issue.limit)));
        }
    }
    return {};
}

SubjectFieldErrors SubjectFieldCheck::place(const ValidationIssues& issues) const {
    SubjectFieldErrors errors;
    for (const ValidationIssue& issue : issues) {
        const auto field = fieldOf(issue);
        if (field && !errors.contains(*field)) errors[*field] = word(issue);
    }
    return errors;
}

SubjectFieldErrors SubjectFieldCheck::check(const db::Subject& draft) const {
    return place(db::subjectIssues(draft, limits_));
}

}  // namespace exo::ui
