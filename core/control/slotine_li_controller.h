#pragma once
// The adaptive controller of Slotine and Li (1987), which seed 001 compares with, in its
// usual form (the printed (39) has typos) and the convention e = q - q_d:
//   dq_r = dq_d - lambda0 e,  ddq_r = ddq_d - lambda0 de,  s = de + lambda0 e
//   tau = Y(q, dq, dq_r, ddq_r) theta_hat - Kd s
//   dtheta_hat = -Gamma Y^T(q, dq, dq_r, ddq_r) s
// The regressor sees the measured velocity (through C(q, dq) and ddq_r): with velocity
// noise and no excitation, E[Y^T s] != 0 and the estimate drifts (seed 001, (36)-(37)).
// Same step semantics as BerghuisController.
#include <memory>

#include "core/control/controller.h"
#include "core/control/learned_parameters.h"
#include "core/control/model_based_params.h"

namespace exo {

class SlotineLiController final : public Controller {
  public:
    static constexpr std::string_view kKind = "slotine-li";

    // Throws std::invalid_argument when the parameters are invalid.
    SlotineLiController(const SlotineLiParams& params, std::shared_ptr<const LinearModel> model,
                        const ParamVector& initial_estimate);

    std::string_view kind() const noexcept override { return kKind; }
    void reset() noexcept override {}
    ControlOutput step(const ControlInput& in) noexcept override;

    std::span<const double> parameters() const noexcept override { return theta_.span(); }
    std::string_view parameterLabel() const noexcept override { return "param"; }

    std::vector<std::uint8_t> saveLearnedState() const override { return theta_.save(); }
    void loadLearnedState(std::span<const std::uint8_t> blob) override { theta_.load(blob); }
    void clearLearnedState() noexcept override { theta_.clear(); }

    const SlotineLiParams& params() const noexcept { return params_; }
    const ParamVector& estimate() const noexcept { return theta_.value(); }

  private:
    SlotineLiParams params_;
    std::shared_ptr<const LinearModel> model_;
    LearnedParameters theta_;
};

}  // namespace exo
