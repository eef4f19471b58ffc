#pragma once
// The built-in exercises (presets) described in the therapist's words, in their language; the
// paper each comes from only in a tooltip (issue 31). A preset's stored note keeps the
// reference, for the record and for a copy made from it.
#include <QCoreApplication>
#include <QString>

#include "db/exercise_repository.h"

namespace exo::ui {

class PresetText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::PresetText)
  public:
    // What the exercise is, for the Notes field and the library's tooltip: a preset's own
    // words, anything else's stored note.
    static QString note(const db::ExerciseRecord& record);
    // Where a preset comes from ("Jebri et al. 2020, section 5.2"); empty for the others.
    static QString source(const db::ExerciseRecord& record);
};

}  // namespace exo::ui
