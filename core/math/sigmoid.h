#pragma once
#include <cmath>

namespace exo {

// The logistic activation of the paper's hidden layers (section 5.2).
inline double logistic(double x) noexcept { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace exo
