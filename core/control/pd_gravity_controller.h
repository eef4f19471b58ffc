#pragma once
// The baseline a clinic's existing device runs: PD with the model's potential torque
// compensated (gravity, and on the exoskeleton the subject's passive springs),
//   tau = G_hat(q) - Kp e - Kd de,  e = q - q_d,
// where G_hat(q) = known(q, 0, 0, 0) + Y(q, 0, 0, 0) theta for a fixed theta. Nothing is
// learned (its blob holds the fixed model); s_norm is reported as ||de + e||, the plain filtered
// error.
#include <memory>

#include "core/control/controller.h"
#include "core/control/learned_parameters.h"
#include "core/control/model_based_params.h"

namespace exo {

class PdGravityController final : public Controller {
  public:
    static constexpr std::string_view kKind = "pd";

    PdGravityController(const PdGravityParams& params, std::shared_ptr<const LinearModel> model,
                        const ParamVector& theta);

    std::string_view kind() const noexcept override { return kKind; }
    void reset() noexcept override {}
    ControlOutput step(const ControlInput& in) noexcept override;

    std::span<const double> parameters() const noexcept override { return {}; }
    std::string_view parameterLabel() const noexcept override { return "param"; }

    std::vector<std::uint8_t> saveLearnedState() const override { return theta_.save(); }
    // Checks that the blob is a PD blob of this plant; the fixed model stays as it is.
    void loadLearnedState(std::span<const std::uint8_t> blob) override;
    void clearLearnedState() noexcept override {}

  private:
    PdGravityParams params_;
    std::shared_ptr<const LinearModel> model_;
    LearnedParameters theta_;
};

}  // namespace exo
