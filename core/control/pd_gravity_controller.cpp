#include "core/control/pd_gravity_controller.h"

#include <stdexcept>

namespace exo {
namespace {

const PdGravityParams& validated(const PdGravityParams& p) {
    p.validate();
    return p;
}

const LinearModel& required(const std::shared_ptr<const LinearModel>& model) {
    if (!model) throw std::invalid_argument("the PD + gravity controller needs a plant model");
    return *model;
}

}  // namespace

PdGravityController::PdGravityController(const PdGravityParams& params,
                                         std::shared_ptr<const LinearModel> model,
                                         const ParamVector& theta)
    : params_(validated(params)),
      model_(std::move(model)),
      theta_(kKind, required(model_), theta) {}

void PdGravityController::loadLearnedState(std::span<const std::uint8_t> blob) {
    LearnedParameters check = theta_;
    check.load(blob);
}

ControlOutput PdGravityController::step(const ControlInput& in) noexcept {
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const Vec2 zero = Vec2::Zero();
    Regressor Y;
    ControlOutput out;
    out.u_model = model_->torque(in.q, zero, zero, zero, theta_.value(), Y);
    out.u_robust = -params_.kp.cwiseProduct(e) - params_.kd.cwiseProduct(de);
    out.u = out.u_model + out.u_robust;
    out.s_norm = (de + e).norm();
    return out;
}

}  // namespace exo
