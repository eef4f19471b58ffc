#pragma once
// Which field of the subject form is at fault, and why, in the form's words. The rules
// are the database's (db::subjectIssues): its typed issues name the field, the rule and
// the limits, and this class words each one through tr(); it never reads db's text.
#include <array>
#include <map>
#include <optional>

#include <QCoreApplication>
#include <QString>

#include "core/model/plant_params.h"
#include "db/subject_repository.h"

namespace exo::ui {

enum class SubjectField { Code, Sex, BirthYear, Mass, Height, DominantSide, RomShoulder, RomElbow };

using SubjectFieldErrors = std::map<SubjectField, QString>;

class SubjectFieldCheck {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::SubjectFieldCheck)
  public:
    explicit SubjectFieldCheck(const std::array<JointLimits, kJoints>& device_limits)
        : limits_(device_limits) {}

    // Empty when the database would accept `draft`.
    SubjectFieldErrors check(const db::Subject& draft) const;
    // Each issue on its field, in the form's words (a store's refusal, e.g. a duplicate
    // code, as well as the check's). Issues of no field of the form are left out.
    SubjectFieldErrors place(const ValidationIssues& issues) const;

    // The form's field an issue is about; none for a field the form does not show.
    static std::optional<SubjectField> fieldOf(const ValidationIssue& issue);
    QString word(const ValidationIssue& issue) const;

  private:
    std::array<JointLimits, kJoints> limits_;
};

}  // namespace exo::ui
