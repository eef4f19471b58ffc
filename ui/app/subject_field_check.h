#pragma once
// Which field of the subject form is at fault, and why, in the form's words. The rules
// are the database's (db::validateSubject): each field is checked on its own, inside a
// subject that is valid everywhere else, so that every faulty field gets its message.
#include <array>
#include <map>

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

  private:
    // The database's message for `field` alone, empty when it accepts it.
    std::string databaseMessage(const db::Subject& draft, SubjectField field) const;
    QString reword(const db::Subject& draft, SubjectField field, const QString& db_message) const;

    std::array<JointLimits, kJoints> limits_;
};

}  // namespace exo::ui
