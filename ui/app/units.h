#pragma once
// The database stays in SI (rad); the screen shows degrees, always said.
#include <numbers>

#include <QString>

namespace exo::ui {

inline double toDegrees(double rad) { return rad * 180.0 / std::numbers::pi; }
inline double toRadians(double deg) { return deg * std::numbers::pi / 180.0; }

// "130°" (no decimals: what a therapist reads on a goniometer).
QString formatDegrees(double rad);
// "1.88 m", "72.5 kg" in the current locale.
QString formatNumber(double value, int decimals);

}  // namespace exo::ui
