#include "ui/app/exercises/exercise_check.h"

#include <algorithm>
#include <cmath>

#include "ui/app/common/units.h"

namespace exo::ui {
namespace {

QString rate(double value, int decimals) { return formatNumber(value, decimals); }

bool is(const ValidationIssue& issue, const char* field) { return issue.field == field; }

// Rounded up to the tenth of a second shown, so that the advice is enough.
double tenthUp(double seconds) { return std::ceil(seconds * 10.0 - 1e-9) / 10.0; }

}  // namespace

std::array<JointLimits, kJoints> narrowedLimits(const std::array<JointLimits, kJoints>& device,
                                                const std::optional<db::Subject>& subject) {
    std::array<JointLimits, kJoints> limits = device;
    if (!subject) return limits;
    for (size_t j = 0; j < limits.size(); ++j) {
        if (!subject->rom[j]) continue;
        limits[j].position_min = subject->rom[j]->min;
        limits[j].position_max = subject->rom[j]->max;
    }
    return limits;
}

QString ExerciseCheck::jointName(int joint) { return joint == 0 ? tr("Shoulder") : tr("Elbow"); }

QString ExerciseCheck::wordMotion(const ValidationIssue& issue,
                                  const std::optional<db::Subject>& subject) const {
    namespace f = exercise_field;
    const int j = std::max(issue.joint, 0);
    const QString joint = jointName(j);
    const bool subject_range = subject && subject->rom[static_cast<size_t>(j)].has_value();
    const QString who = subject_range ? QString::fromStdString(subject->code) : QString();
    if (is(issue, f::kDuration)) return tr("The duration must be a positive number of seconds.");
    if (is(issue, f::kSinusoid)) {
        return tr("%1: the centre A, the amplitude B, the frequency omega and the phase phi must "
                  "be numbers.")
            .arg(joint);
    }
    if (is(issue, f::kOmega)) {
        return tr("%1: the frequency omega must be zero or positive; use the phase phi to shift "
                  "the motion.")
            .arg(joint);
    }
    if (is(issue, f::kPosition) && issue.rule == ValidationRule::AboveMaximum) {
        const QString reach = formatDegrees(issue.value);
        const QString end = formatDegrees(issue.limit);
        return subject_range ? tr("%1: the exercise reaches %2 but %3's allowed range ends at %4.")
                                   .arg(joint, reach, who, end)
                             : tr("%1: the exercise reaches %2 but the device's range ends at %3.")
                                   .arg(joint, reach, end);
    }
    if (is(issue, f::kPosition)) {
        const QString reach = formatDegrees(issue.value);
        const QString start = formatDegrees(issue.limit);
        return subject_range
                   ? tr("%1: the exercise goes down to %2 but %3's allowed range starts at %4.")
                         .arg(joint, reach, who, start)
                   : tr("%1: the exercise goes down to %2 but the device's range starts at %3.")
                         .arg(joint, reach, start);
    }
    if (is(issue, f::kVelocity)) {
        return tr("%1: the peak speed is %2 rad/s (%3°/s), above the device's speed limit of "
                  "%4 rad/s (%5°/s). Lower the amplitude B or the frequency omega.")
            .arg(joint, rate(issue.value, 2), rate(toDegrees(issue.value), 0), rate(issue.limit, 2),
                 rate(toDegrees(issue.limit), 0));
    }
    if (is(issue, f::kAcceleration)) {
        return tr("%1: the peak acceleration is %2 rad/s², above the device's acceleration "
                  "limit of %3 rad/s². Lower the frequency omega or the amplitude B.")
            .arg(joint, rate(issue.value, 2), rate(issue.limit, 2));
    }
    if (is(issue, f::kStartPosition)) {
        const QString q0 = formatDegrees(issue.value);
        const QString range = tr("%1 to %2")
                                  .arg(formatDegrees(issue.limit),
                                       formatDegrees(issue.limit_high.value_or(issue.limit)));
        return subject_range ? tr("%1: the start position %2 is outside %3's allowed range (%4).")
                                   .arg(joint, q0, who, range)
                             : tr("%1: the start position %2 is outside the device's range (%3).")
                                   .arg(joint, q0, range);
    }
    return tr("%1: the exercise is outside the device's limits.").arg(joint);
}

void ExerciseCheck::place(const ValidationIssues& issues, const std::optional<db::Subject>& subject,
                          ExerciseVerdict& v) const {
    namespace f = exercise_field;
    double ramp_needed = 0.0;
    for (const ValidationIssue& issue : issues) {
        if (is(issue, f::kName)) {
            v.name = issue.rule == ValidationRule::Duplicate
                         ? tr("Another exercise already has this name: choose another.")
                         : tr("Give the exercise a name of 1 to %1 characters.")
                               .arg(db::kExerciseNameMaxLength);
        } else if (is(issue, f::kRampIn) && issue.rule == ValidationRule::RampInTooShort) {
            ramp_needed = std::max(ramp_needed, issue.limit);
            v.motion << tr("%1: the ramp-in of %2 s is too short: the motion would rise faster "
                           "than the device's speed or acceleration limit allows.")
                            .arg(jointName(issue.joint), rate(issue.value, 1));
        } else if (is(issue, f::kRampIn)) {
            v.ramp_in = issue.rule == ValidationRule::NotBelow
                            ? tr("The ramp-in must be shorter than the duration (%1 s).")
                                  .arg(rate(issue.limit, 1))
                            : tr("The ramp-in must be 0 s (none) or more.");
        } else {
            v.motion << wordMotion(issue, subject);
        }
    }
    if (ramp_needed > 0.0) {
        v.ramp_in =
            tr("Make the ramp-in longer (at least %1 s).").arg(rate(tenthUp(ramp_needed), 1));
    }
}

ExerciseVerdict ExerciseCheck::check(const db::ExerciseRecord& record,
                                     const std::optional<db::Subject>& subject) const {
    ExerciseVerdict v;
    place(db::exerciseRecordIssues(record, narrowedLimits(device_, subject)), subject, v);
    const QString against =
        subject ? tr("%1's allowed range").arg(QString::fromStdString(subject->code))
                : tr("the device's range (no subject chosen)");
    v.summary = v.motion.isEmpty() && v.ramp_in.isEmpty()
                    ? tr("Fits %1 and the device's speed and acceleration limits.").arg(against)
                    : tr("Does not fit %1 or the device's limits:").arg(against);
    return v;
}

}  // namespace exo::ui
