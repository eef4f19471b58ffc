#include "core/control/slotine_li_controller.h"

#include <stdexcept>

namespace exo {
namespace {

const SlotineLiParams& validated(const SlotineLiParams& p) {
    p.validate();
    return p;
}

const LinearModel& required(const std::shared_ptr<const LinearModel>& model) {
    if (!model) throw std::invalid_argument("the Slotine-Li controller needs a plant model");
    return *model;
}

}  // namespace

SlotineLiController::SlotineLiController(const SlotineLiParams& params,
                                         std::shared_ptr<const LinearModel> model,
                                         const ParamVector& initial_estimate)
    : params_(validated(params)),
      model_(std::move(model)),
      theta_(kKind, required(model_), initial_estimate) {}

ControlOutput SlotineLiController::step(const ControlInput& in) noexcept {
    const double lambda = params_.lambda0;
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const Vec2 dq_r = in.desired.dq - lambda * e;
    const Vec2 ddq_r = in.desired.ddq - lambda * de;
    const Vec2 s = de + lambda * e;
    Regressor Y;
    ControlOutput out;
    out.u_model = model_->torque(in.q, in.dq, dq_r, ddq_r, theta_.value(), Y);
    out.u_robust = -params_.kd.cwiseProduct(s);
    out.u = out.u_model + out.u_robust;
    out.s_norm = s.norm();
    out.w_norm = theta_.value().norm();
    theta_.value() -= (params_.dt * params_.gamma) * (Y.transpose() * s);
    return out;
}

}  // namespace exo
