#pragma once
// The paper's x^gamma for gamma = q/p with odd q, p (seed 000, footnote 3): the real
// odd root, sign(x)*|x|^gamma. std::pow of a negative base with a fractional
// exponent is NaN, so never call it directly on a signed value.
#include <cmath>

#include "core/math/types.h"

namespace exo {

inline double oddPower(double x, double gamma) noexcept {
    const double magnitude = std::pow(std::fabs(x), gamma);
    return x < 0.0 ? -magnitude : magnitude;
}

inline Vec2 oddPower(const Vec2& x, double gamma) noexcept {
    return Vec2(oddPower(x[0], gamma), oddPower(x[1], gamma));
}

}  // namespace exo
