#include "ui/app/session/assessment_choice.h"

#include <QComboBox>

#include "services/session/run_request.h"

namespace exo::ui {

void AssessmentChoice::addTo(QComboBox* exercises) {
    exercises->addItem(tr("Passive stretch assessment"),
                       QString::fromLatin1(services::kAssessmentKind));
    exercises->setItemData(exercises->count() - 1,
                           tr("Slow and fast passive stretches of each joint: measures the "
                              "arm's stiffness, damping and reflex resistance"),
                           Qt::ToolTipRole);
}

bool AssessmentChoice::isChosen(const QComboBox* exercises) {
    return exercises->currentData().toString() == QLatin1String(services::kAssessmentKind);
}

}  // namespace exo::ui
