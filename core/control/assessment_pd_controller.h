#pragma once
// The assessment's controller (issue 21): computed torque on the exoskeleton's own model only,
// with fixed gains and nothing learned, so that what the drives measure beyond that model is
// the subject's arm (its gravity, inertia and joint impedance):
//   u = M_exo(q) (ddq_d - Kp e - Kd de) + C_exo(q, dq_d) dq_d + P_exo(q) + D_exo(dq_d),
// e = q - q_d. The feed-forward uses the desired velocity, not the noisy measured one, so the
// gearbox friction's compensation does not chatter at the holds.
#include "core/control/assessment_pd_params.h"
#include "core/control/controller.h"
#include "core/model/arm_dynamics.h"

namespace exo {

class AssessmentPdController final : public Controller {
  public:
    static constexpr std::string_view kKind = "assessment-pd";

    // `exo`: the exoskeleton's model as the subject wears it (ArmDynamics::exoAlone).
    AssessmentPdController(const AssessmentPdParams& params, const ArmDynamics& exo);

    std::string_view kind() const noexcept override { return kKind; }
    void reset() noexcept override {}
    ControlOutput step(const ControlInput& in) noexcept override;

    std::span<const double> parameters() const noexcept override { return {}; }
    std::string_view parameterLabel() const noexcept override { return "param"; }

    // Nothing is learned: the blob names the controller and holds no values; a blob of
    // another controller is refused.
    std::vector<std::uint8_t> saveLearnedState() const override;
    void loadLearnedState(std::span<const std::uint8_t> blob) override;
    void clearLearnedState() noexcept override {}

  private:
    AssessmentPdParams params_;
    ArmDynamics exo_;
};

}  // namespace exo
