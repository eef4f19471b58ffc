#include "core/exercise/end_feel_watch.h"

#include <cmath>

namespace exo {
namespace {

constexpr double kFilterTime = 0.02;  // s

}  // namespace

EndFeelWatch::EndFeelWatch(const ArmDynamics& rigid, const EndFeelLimits& limits, double period)
    : rigid_(rigid), limits_(limits), alpha_(period / (kFilterTime + period)) {}

ArmDynamics EndFeelWatch::rigidArm(const PlantParams& plant, const SubjectSpec& subject) {
    PlantParams rigid = plant;
    for (PassiveJoint& p : rigid.passive) p = PassiveJoint{};  // the tissue is what we measure
    return ArmDynamics(rigid, subject.body);
}

Vec2 EndFeelWatch::resistance(const ArmDynamics& rigid, const Vec2& q, const Vec2& dq,
                              const Vec2& ddq, const Vec2& torque) noexcept {
    const Vec2 arm = rigid.inertia(q) * ddq + rigid.coriolis(q, dq) * dq +
                     rigid.potentialTorque(q) + rigid.dissipation(dq);
    return torque - arm;
}

void EndFeelWatch::observe(const Vec2& q, const Vec2& dq, const Vec2& ddq_desired,
                           const Vec2& torque) noexcept {
    const Vec2 now = resistance(rigid_, q, dq, ddq_desired, torque);
    if (!now.allFinite()) return;  // the supervisor deals with a non-finite reading
    filtered_ = primed_ ? Vec2(filtered_ + alpha_ * (now - filtered_)) : now;
    torque_ = torque;
    primed_ = true;
}

std::optional<StretchEnd> EndFeelWatch::check(int joint, double direction) const noexcept {
    if (!primed_) return std::nullopt;
    const double limit = limits_.drive_share * limits_.drive_limit[joint];
    if (limit > 0.0 && std::fabs(torque_[joint]) >= limit) return StretchEnd::DriveLimit;
    if (direction * filtered_[joint] >= limits_.end_feel_torque[joint]) return StretchEnd::EndFeel;
    return std::nullopt;
}

}  // namespace exo
