#include "core/runtime/arm_hold.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/model/arm_dynamics.h"
#include "core/model/plant_choice.h"

namespace exo {

void HoldSettings::validate() const {
    for (int j = 0; j < kJoints; ++j) {
        for (double gain : {kp[j], kd[j], ki[j]}) {
            if (!std::isfinite(gain) || gain < 0.0) {
                throw std::invalid_argument(fmt::format(
                    "session.hold_kp, hold_kd and hold_ki must be zero or positive (joint {}: "
                    "{}, {}, {})",
                    j + 1, kp[j], kd[j], ki[j]));
            }
        }
    }
    if (!std::isfinite(integral_limit) || integral_limit < 0.0) {
        throw std::invalid_argument("session.hold_integral_limit must be zero or positive (N m)");
    }
    if (!std::isfinite(release_time) || release_time <= 0.0) {
        throw std::invalid_argument(
            fmt::format("session.hold_release_time must be a positive number of seconds (got {})",
                        release_time));
    }
    if (!std::isfinite(error_ok) || error_ok <= 0.0) {
        throw std::invalid_argument(fmt::format(
            "session.hold_error_ok must be a positive angle in rad (got {})", error_ok));
    }
}

ArmHold::ArmHold(std::shared_ptr<const PlantDynamics> model, const HoldSettings& settings)
    : model_(std::move(model)), settings_(settings) {
    if (!model_) throw std::invalid_argument("the arm's hold needs a model");
    settings.validate();
}

Vec2 ArmHold::torque(const Vec2& q, const Vec2& dq, const DesiredState& d, double dt) noexcept {
    const Vec2 e = d.q - q;
    const Vec2 de = d.dq - dq;
    const Vec2 model = model_->inertia(q) * d.ddq + model_->coriolis(q, dq) * d.dq +
                       model_->potentialTorque(q) + model_->dissipation(d.dq);
    integral_ = (integral_ + settings_.ki.cwiseProduct(e) * dt)
                    .cwiseMax(-settings_.integral_limit)
                    .cwiseMin(settings_.integral_limit);
    return model + settings_.kp.cwiseProduct(e) + settings_.kd.cwiseProduct(de) + integral_;
}

std::unique_ptr<ArmHold> armHoldFor(const PlantChoice& plant, const HoldSettings& settings) {
    if (!settings.enabled || plant.kind != PlantKind::Exo) return nullptr;
    auto model = std::make_shared<const ArmDynamics>(plant.params, plant.subject.body);
    return std::make_unique<ArmHold>(std::move(model), settings);
}

void HoldTransfer::begin(const Vec2& controller, const Vec2& hold) noexcept {
    // Below about 1 N m the ratio says nothing (a hanging arm has no gravity to share).
    constexpr double kSmallestTorque = 1.0;
    for (int j = 0; j < kJoints; ++j) {
        const double scale = std::max(hold[j] * hold[j], kSmallestTorque * kSmallestTorque);
        share_[j] = std::clamp(1.0 - controller[j] * hold[j] / scale, 0.0, 1.0);
        done_[j] = share_[j] <= 0.0;
    }
}

void HoldTransfer::advance(const Vec2& abs_error, double dt) noexcept {
    for (int j = 0; j < kJoints; ++j) {
        if (done_[j]) continue;
        const double drive = std::clamp(1.0 - abs_error[j] / settings_.error_ok, 0.0, 1.0);
        share_[j] = std::clamp(share_[j] - drive * dt / settings_.release_time, 0.0, 1.0);
        done_[j] = share_[j] <= 0.0;
    }
}

}  // namespace exo
