#pragma once
// A drive's CiA 402 state, decoded from its statusword, in the words a therapist reads on
// the session page's state bar.
#include <array>
#include <cstdint>

#include <QCoreApplication>
#include <QString>

#include "core/math/types.h"

namespace exo::ui {

// A class for its tr() context, which lupdate reads from the declaration (a translate()
// call with a context string in a lambda lands in the namespace's context instead).
class DriveStateText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::DriveState)
  public:
    // "enabled", "switched on (no torque)", "FAULT", ...
    static QString state(std::uint16_t statusword);
    // "shoulder: enabled · elbow: enabled".
    static QString drives(const std::array<std::uint16_t, kJoints>& statuswords);
};

}  // namespace exo::ui
