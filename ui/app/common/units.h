#pragma once
// The database stays in SI (rad); the screen shows degrees, always said.
#include <QString>

#include "core/math/degrees.h"

namespace exo::ui {

using exo::toDegrees;
using exo::toRadians;

// "130°" (no decimals: what a therapist reads on a goniometer).
QString formatDegrees(double rad);
// "1.88 m", "72.5 kg" in the current locale.
QString formatNumber(double value, int decimals);

}  // namespace exo::ui
