#include "core/control/nn_itsm_controller.h"

#include <cmath>

#include <fmt/format.h>

#include "core/control/learned_state_blob.h"
#include "core/math/odd_power.h"

namespace exo {

namespace {

NnItsmParams validated(const NnItsmParams& params) {
    params.validate();
    return params;
}

}  // namespace

NnItsmController::NnItsmController(const NnItsmParams& params)
    : params_(validated(params)), nets_(params_) {
    const int n = nets_.stateSize();
    for (AdaptiveState* v : {&state_, &k1_, &k2_, &k3_, &k4_, &stage_}) v->setZero(n);
    reset();
}

void NnItsmController::reset() noexcept {
    i1_.setZero();
    i2_.setZero();
    eta_.setZero();
    first_step_ = true;
}

void NnItsmController::clearLearnedState() noexcept { state_.setZero(); }

std::span<const double> NnItsmController::parameters() const noexcept {
    return {state_.data() + nets_.weightCount(), static_cast<std::size_t>(kThetaSize)};
}

Eigen::Matrix<double, kThetaSize, 1> NnItsmController::psi(const HeldSignals& held,
                                                           double weight_norm) noexcept {
    const double nq = held.q.norm();
    const double ndq = held.dq.norm();
    const double ndqr = held.dq_r.norm();
    const double nddqr = held.ddq_r.norm();
    Eigen::Matrix<double, kThetaSize, 1> p;
    p << 1.0, ndqr, nddqr, weight_norm * nq, weight_norm * ndq, weight_norm * nq * ndqr,
        weight_norm * ndq * ndqr, weight_norm * nq * nddqr;
    return p;
}

bool NnItsmController::adaptationFrozen(double s_norm) const noexcept {
    return params_.freeze_below_delta && s_norm < params_.delta;
}

void NnItsmController::rate(const AdaptiveState& x, const HeldSignals& held,
                            const NetActivations& act, double s_norm,
                            AdaptiveState& dx) const noexcept {
    nets_.weightRate(x, held, act, dx);
    const double w_norm = nets_.weightNorm(x);
    dx.tail(kThetaSize) = (params_.gamma_theta * s_norm) * psi(held, w_norm);
}

void NnItsmController::advanceAdaptation(const HeldSignals& held, const NetActivations& act_now,
                                         double s_norm) noexcept {
    const double h = params_.dt;
    rate(state_, held, act_now, s_norm, k1_);
    stage_ = state_ + (0.5 * h) * k1_;
    nets_.activate(stage_, held, stage_act_);
    rate(stage_, held, stage_act_, s_norm, k2_);
    stage_ = state_ + (0.5 * h) * k2_;
    nets_.activate(stage_, held, stage_act_);
    rate(stage_, held, stage_act_, s_norm, k3_);
    stage_ = state_ + h * k3_;
    nets_.activate(stage_, held, stage_act_);
    rate(stage_, held, stage_act_, s_norm, k4_);
    state_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
}

ControlOutput NnItsmController::step(const ControlInput& in) noexcept {
    const Vec2 e = in.desired.q - in.q;
    const Vec2 de = in.desired.dq - in.dq;
    if (first_step_) {
        eta_ = -de;  // s(0) = 0: start on the sliding surface
        first_step_ = false;
    }
    const Vec2 e_power = oddPower(e, params_.gamma1);
    const Vec2 de_power = oddPower(de, params_.gamma2);
    const Vec2 integral_terms =
        params_.alpha.cwiseProduct(i1_) + params_.beta.cwiseProduct(i2_) + eta_;

    HeldSignals held;
    held.q = in.q;
    held.dq = in.dq;
    held.s = de + integral_terms;
    held.dq_r = in.desired.dq + integral_terms;
    held.ddq_r =
        in.desired.ddq + params_.alpha.cwiseProduct(e_power) + params_.beta.cwiseProduct(de_power);
    const double s_norm = held.s.norm();

    NetActivations act;
    nets_.activate(state_, held, act);
    ControlOutput out;
    out.u_model = nets_.output(state_, held, act);
    out.w_norm = nets_.weightNorm(state_);
    const auto theta = state_.tail(kThetaSize);
    const double robust_gain = theta.dot(psi(held, out.w_norm));
    out.u_robust = (robust_gain / (s_norm + params_.delta)) * params_.K.cwiseProduct(held.s);
    out.u = out.u_model + out.u_robust;
    out.s_norm = s_norm;

    if (!adaptationFrozen(s_norm)) advanceAdaptation(held, act, s_norm);
    // The integrals of (13) always run: their integrands are held over the step.
    i1_ += params_.dt * e_power;
    i2_ += params_.dt * de_power;
    return out;
}

std::vector<std::uint8_t> NnItsmController::saveLearnedState() const {
    LearnedState s;
    s.kind = std::string(kKind);
    s.joints = kJoints;
    const auto& h = params_.hidden;
    s.shape = {static_cast<std::uint32_t>(h.M), static_cast<std::uint32_t>(h.C),
               static_cast<std::uint32_t>(h.G), static_cast<std::uint32_t>(h.D)};
    s.values.assign(state_.data(), state_.data() + state_.size());
    return encodeLearnedState(s);
}

void NnItsmController::loadLearnedState(std::span<const std::uint8_t> blob) {
    const LearnedState s = decodeLearnedState(blob);
    if (s.kind != kKind) {
        throw LearnedStateError(
            fmt::format("learned state is for controller '{}', not '{}'", s.kind, kKind));
    }
    if (s.joints != kJoints) {
        throw LearnedStateError(fmt::format(
            "learned state is for {} joints; this controller drives {}", s.joints, kJoints));
    }
    const auto& h = params_.hidden;
    const std::vector<std::uint32_t> expected{
        static_cast<std::uint32_t>(h.M), static_cast<std::uint32_t>(h.C),
        static_cast<std::uint32_t>(h.G), static_cast<std::uint32_t>(h.D)};
    if (s.shape != expected) {
        std::string found;
        for (std::size_t i = 0; i < s.shape.size(); ++i) {
            found += fmt::format("{}{}={}", i ? ", " : "", "MCGD"[i % 4], s.shape[i]);
        }
        throw LearnedStateError(fmt::format(
            "learned state has hidden sizes {}; this controller has M={}, C={}, G={}, D={}", found,
            h.M, h.C, h.G, h.D));
    }
    if (static_cast<int>(s.values.size()) != nets_.stateSize()) {
        throw LearnedStateError(fmt::format("learned state holds {} values where {} are needed",
                                            s.values.size(), nets_.stateSize()));
    }
    for (std::size_t i = 0; i < s.values.size(); ++i) {
        if (!std::isfinite(s.values[i])) {
            throw LearnedStateError(
                fmt::format("learned state holds a non-finite value at index {}", i));
        }
    }
    for (std::size_t i = 0; i < s.values.size(); ++i)
        state_[static_cast<Eigen::Index>(i)] = s.values[i];
}

}  // namespace exo
