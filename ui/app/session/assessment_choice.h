#pragma once
// The Session page's "Passive stretch assessment" (issue 21): an entry of its exercise list
// that runs the assessment protocol instead of a stored exercise, told from the exercises by
// its item data, not by its (translated) name.
#include <QCoreApplication>

class QComboBox;

namespace exo::ui {

class AssessmentChoice {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::AssessmentChoice)
  public:
    static void addTo(QComboBox* exercises);  // at the end of the list
    static bool isChosen(const QComboBox* exercises);
};

}  // namespace exo::ui
