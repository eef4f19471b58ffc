#include "core/control/gain_conditions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace exo {
namespace {

// The parameters that change M or C somewhere: only these span corners of the box.
std::vector<int> inertialParameters(const LinearModel& model, const ParamVector& lo) {
    std::vector<int> found;
    const Vec2 q(0.3, 0.7), x(0.6, -0.4);
    for (int i = 0; i < model.parameterCount(); ++i) {
        ParamVector bumped = lo;
        bumped[i] += 1.0;
        const double change = (model.inertia(q, bumped) - model.inertia(q, lo)).norm() +
                              (model.coriolis(q, x, bumped) - model.coriolis(q, x, lo)).norm();
        if (change > 1e-12) found.push_back(i);
    }
    return found;
}

}  // namespace

Vec2 singularValues(const Mat2& a) noexcept {
    const double e = 0.5 * (a(0, 0) + a(1, 1)), f = 0.5 * (a(0, 0) - a(1, 1));
    const double g = 0.5 * (a(1, 0) + a(0, 1)), h = 0.5 * (a(1, 0) - a(0, 1));
    const double q = std::hypot(e, h), r = std::hypot(f, g);
    return Vec2(q + r, std::fabs(q - r));
}

ModelBounds modelBounds(const LinearModel& model, const ParamVector& lo, const ParamVector& hi,
                        const BoundsGrid& grid) {
    const int p = model.parameterCount();
    if (lo.size() != p || hi.size() != p) {
        throw std::invalid_argument(
            fmt::format("the parameter box needs {} lower and upper values", p));
    }
    for (int i = 0; i < p; ++i) {
        if (!(lo[i] <= hi[i])) {
            throw std::invalid_argument(
                fmt::format("parameter {}: the lower bound {} is above the upper bound {}", i + 1,
                            lo[i], hi[i]));
        }
    }
    const std::vector<int> varying = inertialParameters(model, lo);
    const long corners = 1L << varying.size();
    constexpr double pi = std::numbers::pi;
    ModelBounds b{std::numeric_limits<double>::infinity(), 0.0, 0.0};
    for (long c = 0; c < corners; ++c) {
        ParamVector theta = lo;
        for (std::size_t k = 0; k < varying.size(); ++k) {
            if (c & (1L << k)) theta[varying[k]] = hi[varying[k]];
        }
        for (int i1 = 0; i1 < grid.q1_points; ++i1) {
            for (int i2 = 0; i2 < grid.q2_points; ++i2) {
                const Vec2 q(-pi + 2.0 * pi * i1 / grid.q1_points,
                             -pi + 2.0 * pi * i2 / grid.q2_points);
                const Vec2 sm = singularValues(model.inertia(q, theta));
                b.M_M = std::max(b.M_M, sm[0]);
                b.M_m = std::min(b.M_m, sm[1]);
                for (int k = 0; k < grid.direction_points; ++k) {
                    const double angle = pi * k / grid.direction_points;
                    const Vec2 x(std::cos(angle), std::sin(angle));
                    b.C_M = std::max(b.C_M, singularValues(model.coriolis(q, x, theta))[0]);
                }
            }
        }
    }
    return b;
}

GainVerdict checkGains(const ModelBounds& bounds, double lambda0, const Vec2& kp, const Vec2& kd) {
    GainVerdict v;
    v.kd_m = kd.minCoeff();
    v.kd_M = kd.maxCoeff();
    v.kp_m = kp.minCoeff();
    v.damping_bound = v.kd_m / (3.0 * bounds.M_M + 2.0 * bounds.C_M);
    v.stiffness_bound = 4.0 * v.kp_m / (v.kd_M + v.kd_m);
    v.lambda0_max_4 = std::min(v.damping_bound, v.stiffness_bound);
    v.lambda0_max_7 = std::sqrt(4.0 * bounds.M_m * v.kp_m) / bounds.M_M;
    v.holds_4 = lambda0 > 0.0 && lambda0 < v.lambda0_max_4;
    v.holds_7 =
        lambda0 > 0.0 && lambda0 * lambda0 < 4.0 * bounds.M_m * v.kp_m / (bounds.M_M * bounds.M_M);
    return v;
}

}  // namespace exo
