#pragma once
// Angles: the code and the database work in radians; people read degrees. One conversion.
#include <numbers>

namespace exo {

constexpr double toDegrees(double rad) noexcept { return rad * 180.0 / std::numbers::pi; }
constexpr double toRadians(double deg) noexcept { return deg * std::numbers::pi / 180.0; }

}  // namespace exo
