#include "core/exercise/line_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/LU>

namespace exo {
namespace {

constexpr double kLinkLength = 1.0;  // m, both links

// Inverse kinematics, elbow at q2 > 0; p must be within reach (0 < |p| < 2).
Vec2 inverseKinematics(const Vec2& p) noexcept {
    const double r2 = p.squaredNorm();
    const double c2 = std::clamp((r2 - 2.0) / 2.0, -1.0, 1.0);
    const double q2 = std::acos(c2);
    const double q1 = std::atan2(p[1], p[0]) - std::atan2(std::sin(q2), 1.0 + c2);
    return Vec2(q1, q2);
}

Mat2 jacobian(const Vec2& q) noexcept {
    const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
    const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
    Mat2 j;
    j << -s1 - s12, -s12, c1 + c12, c12;
    return j;
}

}  // namespace

LineTrajectory::LineTrajectory(const LineSpec& spec) : spec_(spec) {
    for (double s = 0.0; s <= 1.0; s += 0.01) {
        const double r = (spec.from + s * (spec.to - spec.from)).norm();
        if (!(r > 0.05 && r < 2.0 * kLinkLength - 0.05)) {
            throw std::invalid_argument(fmt::format(
                "the line passes {:.3f} m from joint 1: the arm reaches 0.05 to 1.95 m", r));
        }
    }
    if (!(spec.move_time > 0.0)) {
        throw std::invalid_argument("the line's move time must be positive");
    }
}

Vec2 LineTrajectory::tip(const Vec2& q) noexcept {
    return kLinkLength *
           Vec2(std::cos(q[0]) + std::cos(q[0] + q[1]), std::sin(q[0]) + std::sin(q[0] + q[1]));
}

DesiredState LineTrajectory::at(double t) const noexcept {
    // Quintic s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 on tau = t / T, held at 1 after.
    const double T = spec_.move_time;
    const double tau = std::clamp(t / T, 0.0, 1.0);
    const bool moving = t > 0.0 && t < T;
    const double s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    const double ds = moving ? 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / T : 0.0;
    const double dds = moving ? 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (T * T) : 0.0;
    const Vec2 delta = spec_.to - spec_.from;
    DesiredState d;
    d.q = inverseKinematics(spec_.from + s * delta);
    const Eigen::PartialPivLU<Mat2> j(jacobian(d.q));
    d.dq = j.solve(ds * delta);
    const double w1 = d.dq[0], w12 = d.dq[0] + d.dq[1];
    // dJ dq: the centripetal part of the tip acceleration.
    const Vec2 djdq(-std::cos(d.q[0]) * w1 * w1 - std::cos(d.q[0] + d.q[1]) * w12 * w12,
                    -std::sin(d.q[0]) * w1 * w1 - std::sin(d.q[0] + d.q[1]) * w12 * w12);
    d.ddq = j.solve(dds * delta - djdq);
    return d;
}

}  // namespace exo
