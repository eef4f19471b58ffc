#pragma once
// The numbers a therapist reads during a session, large and with their units: each
// joint's measured and desired angle (degrees) and applied torque (N m).
#include "core/runtime/session_types.h"

class QLabel;
class QWidget;

namespace exo::ui {

QLabel* makeReadoutLabel(QWidget* parent);
void updateReadout(QLabel* label, const TelemetrySample& sample);
void clearReadout(QLabel* label);  // no numbers: no session is running or shown

}  // namespace exo::ui
