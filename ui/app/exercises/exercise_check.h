#pragma once
// Whether an exercise fits the chosen subject and the device, explained in words that
// name the joint and the limit ("Elbow: the exercise reaches 152° but P-0042's allowed
// range ends at 130°"). The rules are core's exerciseIssues and db's
// exerciseRecordIssues; their typed issues (field, rule, limit, value) are worded here.
#include <optional>

#include <QCoreApplication>
#include <QStringList>

#include "db/exercise_repository.h"
#include "db/subject_repository.h"

namespace exo::ui {

struct ExerciseVerdict {
    QStringList motion;  // range, speed, acceleration, start: one sentence per fault
    QString name;        // the name field's fault
    QString ramp_in;     // the ramp-in field's fault
    QString summary;     // one sentence: what it was checked against, and the outcome
    bool ok() const { return motion.isEmpty() && name.isEmpty() && ramp_in.isEmpty(); }
};

// The device's limits narrowed to the range the therapist allows `subject` (if any).
std::array<JointLimits, kJoints> narrowedLimits(const std::array<JointLimits, kJoints>& device,
                                                const std::optional<db::Subject>& subject);

class ExerciseCheck {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::ExerciseCheck)
  public:
    explicit ExerciseCheck(const std::array<JointLimits, kJoints>& device_limits)
        : device_(device_limits) {}

    // `subject`: narrows the device's range to the range the therapist allows.
    ExerciseVerdict check(const db::ExerciseRecord& record,
                          const std::optional<db::Subject>& subject) const;
    // Adds each issue to the verdict's field or motion list (a store's refusal, such as a
    // duplicate name, as well as the check's). `subject`: whose range the limits were.
    void place(const ValidationIssues& issues, const std::optional<db::Subject>& subject,
               ExerciseVerdict& v) const;

    static QString jointName(int joint);

  private:
    QString wordMotion(const ValidationIssue& issue,
                       const std::optional<db::Subject>& subject) const;

    std::array<JointLimits, kJoints> device_;
};

}  // namespace exo::ui
