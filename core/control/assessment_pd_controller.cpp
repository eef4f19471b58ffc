#include "core/control/assessment_pd_controller.h"

#include <fmt/format.h>

#include "core/control/learned_state_blob.h"

namespace exo {
namespace {

const AssessmentPdParams& validated(const AssessmentPdParams& p) {
    p.validate();
    return p;
}

}  // namespace

void AssessmentPdParams::validate() const {
    // Above ~ (0.2 / dt)^2 the discrete loop at 1 kHz would no longer be a continuous PD.
    constexpr double kMaxKp = 40000.0, kMaxKd = 400.0;
    for (int j = 0; j < kJoints; ++j) {
        if (!(kp[j] > 0.0 && kp[j] <= kMaxKp)) {
            throw std::invalid_argument(
                fmt::format("controller.assessment-pd.kp[{}] must be in (0, {}] 1/s^2 (got {})", j,
                            kMaxKp, kp[j]));
        }
        if (!(kd[j] > 0.0 && kd[j] <= kMaxKd)) {
            throw std::invalid_argument(
                fmt::format("controller.assessment-pd.kd[{}] must be in (0, {}] 1/s (got {})", j,
                            kMaxKd, kd[j]));
        }
    }
}

AssessmentPdController::AssessmentPdController(const AssessmentPdParams& params,
                                               const ArmDynamics& exo)
    : params_(validated(params)), exo_(exo) {}

ControlOutput AssessmentPdController::step(const ControlInput& in) noexcept {
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const Vec2& v = in.desired.dq;
    const Mat2 m = exo_.inertia(in.q);
    ControlOutput out;
    out.u_model = m * in.desired.ddq + exo_.coriolis(in.q, v) * v + exo_.potentialTorque(in.q) +
                  exo_.dissipation(v);
    out.u_robust = -(m * (params_.kp.cwiseProduct(e) + params_.kd.cwiseProduct(de)));
    out.u = out.u_model + out.u_robust;
    out.s_norm = (de + e).norm();
    return out;
}

std::vector<std::uint8_t> AssessmentPdController::saveLearnedState() const {
    LearnedState state;
    state.kind = std::string(kKind);
    state.joints = kJoints;
    return encodeLearnedState(state);
}

void AssessmentPdController::loadLearnedState(std::span<const std::uint8_t> blob) {
    const LearnedState state = decodeLearnedState(blob);
    if (state.kind != kKind) {
        throw LearnedStateError(fmt::format(
            "these weights are for controller '{}', not '{}': the assessment learns nothing",
            state.kind, kKind));
    }
}

}  // namespace exo
