#include "core/model/payload_arm.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/LU>

namespace exo {

void PayloadArmParams::validate() const {
    if (!std::isfinite(payload) || payload < 0.0) {
        throw std::invalid_argument(
            fmt::format("payload must be zero or a positive mass in kg (got {})", payload));
    }
    if (!std::isfinite(torque_limit) || torque_limit <= 0.0) {
        throw std::invalid_argument(fmt::format(
            "payload arm torque limit must be a positive number (got {})", torque_limit));
    }
}

Mat2 TwoLinkInertia::inertia(double q2) const noexcept {
    const double c2 = std::cos(q2);
    Mat2 m;
    m(0, 0) = a + 2.0 * b * c2;
    m(0, 1) = d + b * c2;
    m(1, 0) = m(0, 1);
    m(1, 1) = e;
    return m;
}

Mat2 TwoLinkInertia::coriolis(double q2, const Vec2& dq) const noexcept {
    const double h = b * std::sin(q2);
    Mat2 c;
    c(0, 0) = -h * dq[1];
    c(0, 1) = -h * (dq[0] + dq[1]);
    c(1, 0) = h * dq[0];
    c(1, 1) = 0.0;
    return c;
}

Mat2 PayloadArmDynamics::inertia(const Vec2& q) const noexcept {
    return kPayloadArmKnown.inertia(q[1]) + payload_ * kPayloadArmPerKg.inertia(q[1]);
}

Mat2 PayloadArmDynamics::coriolis(const Vec2& q, const Vec2& dq) const noexcept {
    return kPayloadArmKnown.coriolis(q[1], dq) + payload_ * kPayloadArmPerKg.coriolis(q[1], dq);
}

Vec2 PayloadArmDynamics::acceleration(const Vec2& q, const Vec2& dq,
                                      const Vec2& tau) const noexcept {
    return inertia(q).inverse() * (tau - coriolis(q, dq) * dq);
}

}  // namespace exo
