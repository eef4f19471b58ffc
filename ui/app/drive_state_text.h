#pragma once
// A drive's CiA 402 state, decoded from its statusword, in the words a therapist reads on
// the session page's state bar.
#include <array>
#include <cstdint>

#include <QString>

#include "core/math/types.h"

namespace exo::ui {

// "enabled", "switched on (no torque)", "FAULT", ...
QString driveStateText(std::uint16_t statusword);
// "shoulder: enabled · elbow: enabled".
QString drivesText(const std::array<std::uint16_t, kJoints>& statuswords);

}  // namespace exo::ui
