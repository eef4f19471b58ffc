#include "core/control/berghuis_controller.h"

#include <stdexcept>

namespace exo {
namespace {

const BerghuisParams& validated(const BerghuisParams& p, bool adaptive) {
    p.validate(adaptive ? "berghuis" : "berghuis-known");
    return p;
}

const LinearModel& required(const std::shared_ptr<const LinearModel>& model) {
    if (!model) throw std::invalid_argument("the Berghuis controller needs a plant model");
    return *model;
}

}  // namespace

BerghuisController::BerghuisController(const BerghuisParams& params,
                                       std::shared_ptr<const LinearModel> model,
                                       const ParamVector& theta, bool adaptive)
    : params_(validated(params, adaptive)),
      model_(std::move(model)),
      theta_(adaptive ? kAdaptiveKind : kKnownKind, required(model_), theta),
      adaptive_(adaptive) {}

std::span<const double> BerghuisController::parameters() const noexcept {
    if (!adaptive_) return {};  // nothing is estimated
    return theta_.span();
}

void BerghuisController::loadLearnedState(std::span<const std::uint8_t> blob) {
    if (adaptive_) {
        theta_.load(blob);
        return;
    }
    LearnedParameters check = theta_;  // the known parameters stay as they are
    check.load(blob);
}

ControlOutput BerghuisController::step(const ControlInput& in) noexcept {
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const double lambda = params_.lambda0 / (1.0 + e.norm());
    const Vec2 x = in.dq - lambda * e;
    const Vec2 s = de + lambda * e;
    Regressor Y;
    ControlOutput out;
    out.u_model = model_->torque(in.q, x, in.desired.dq, in.desired.ddq, theta_.value(), Y);
    out.u_robust = -params_.kd.cwiseProduct(de) - params_.kp.cwiseProduct(e);
    out.u = out.u_model + out.u_robust;
    out.s_norm = s.norm();
    if (adaptive_) {
        out.w_norm = theta_.value().norm();
        theta_.value() -= (params_.dt * params_.gamma) * (Y.transpose() * s);
    }
    return out;
}

}  // namespace exo
