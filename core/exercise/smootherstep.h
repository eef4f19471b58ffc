#pragma once
// The quintic smootherstep r(x) = 6x^5 - 15x^4 + 10x^3 on [0, 1], clamped outside: it rises
// from 0 to 1 with zero first and second derivatives at both ends, so whatever it scales
// starts and arrives without a jump in velocity or acceleration.
namespace exo {

struct SmootherStep {
    double r = 0.0;    // r(x)
    double dr = 0.0;   // dr/dx
    double ddr = 0.0;  // d2r/dx2
};

constexpr SmootherStep smootherStep(double x) noexcept {
    if (x <= 0.0) return {0.0, 0.0, 0.0};
    if (x >= 1.0) return {1.0, 0.0, 0.0};
    const double x2 = x * x;
    const double x3 = x2 * x;
    return {x3 * (x * (6.0 * x - 15.0) + 10.0), 30.0 * x2 * (x * (x - 2.0) + 1.0),
            60.0 * x * (x * (2.0 * x - 3.0) + 1.0)};
}

// The largest |dr/dx| (at x = 1/2) and |d2r/dx2| (at x = 1/2 -+ sqrt(3)/6) over [0, 1].
inline constexpr double kSmootherStepMaxSlope = 1.875;
inline constexpr double kSmootherStepMaxCurvature = 5.773502691896258;  // 10 / sqrt(3)

}  // namespace exo
