#pragma once
// The robust adaptive controller of seed 001 (Berghuis, Ortega, Nijmeijer 1993), in its
// paper's convention e = q - q_d:
//   lambda = lambda0 / (1 + ||e||)                                          (3)
//   tau = Y(q, dq - lambda e, dq_d, ddq_d) theta_hat - Kd de - Kp e          (30)
//   dtheta_hat = -Gamma Y^T(q, dq - lambda e, dq_d, ddq_d) s, s = de + lambda e (31)
// The known-parameter law (2) is the same torque with theta_hat fixed at the plant's
// parameters (kind "berghuis-known"). The regressor is fed the desired velocity and
// acceleration, not the measured ones: velocity noise enters the adaptation only
// through s, which is why the estimate does not drift once the task stops exciting it.
// Step semantics: the output at t_k uses theta_hat(t_k); then theta_hat advances to
// t_{k+1} with the signals held (its rate does not depend on theta_hat: Euler is exact).
#include <memory>

#include "core/control/controller.h"
#include "core/control/learned_parameters.h"
#include "core/control/model_based_params.h"

namespace exo {

class BerghuisController final : public Controller {
  public:
    static constexpr std::string_view kAdaptiveKind = "berghuis";
    static constexpr std::string_view kKnownKind = "berghuis-known";

    // adaptive = false: the known-parameter law with theta fixed at `theta`.
    // Throws std::invalid_argument when the parameters are invalid.
    BerghuisController(const BerghuisParams& params, std::shared_ptr<const LinearModel> model,
                       const ParamVector& theta, bool adaptive);

    std::string_view kind() const noexcept override {
        return adaptive_ ? kAdaptiveKind : kKnownKind;
    }
    void reset() noexcept override {}
    ControlOutput step(const ControlInput& in) noexcept override;

    std::span<const double> parameters() const noexcept override;
    std::string_view parameterLabel() const noexcept override { return "param"; }

    // The known-parameter law keeps its parameters: load only checks the blob.
    std::vector<std::uint8_t> saveLearnedState() const override { return theta_.save(); }
    void loadLearnedState(std::span<const std::uint8_t> blob) override;
    void clearLearnedState() noexcept override {
        if (adaptive_) theta_.clear();
    }

    const BerghuisParams& params() const noexcept { return params_; }
    const ParamVector& estimate() const noexcept { return theta_.value(); }

  private:
    BerghuisParams params_;
    std::shared_ptr<const LinearModel> model_;
    LearnedParameters theta_;
    bool adaptive_;
};

}  // namespace exo
