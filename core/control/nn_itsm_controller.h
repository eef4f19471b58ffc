#pragma once
// The neural-network + adaptive integral terminal sliding mode controller of seed 000
// (Jebri, Madani, Djouani, Benallegue 2020), as DESIGN.md section 3 reads it:
//   e = q_d - q,  s = de + alpha I1 + beta I2 + eta                     (13)
//   I1 = int sig(e)^gamma1,  I2 = int sig(de)^gamma2,  eta = -de(0)
//   dq_r = dq_d + alpha I1 + beta I2 + eta,
//   ddq_r = ddq_d + alpha sig(e)^gamma1 + beta sig(de)^gamma2          (18)
//   u = u_NN + u_SM,  u_SM = (theta_hat^T Psi) K s / (||s|| + delta)   (24), (62)
//   dtheta_hat = Gamma_theta Psi ||s||                                   (27)
// with the weights adapted by (56) and everything frozen while ||s|| < delta.
// Step semantics: the output at t_k uses the state at t_k; then the weights and
// theta_hat advance to t_{k+1} by one RK4 step with the measured signals held.
#include "core/control/controller.h"
#include "core/control/nn_itsm_networks.h"
#include "core/control/nn_itsm_params.h"

namespace exo {

class NnItsmController final : public Controller {
  public:
    static constexpr std::string_view kKind = "nn-itsm";

    // Throws std::invalid_argument when the parameters are invalid.
    explicit NnItsmController(const NnItsmParams& params);

    std::string_view kind() const noexcept override { return kKind; }
    void reset() noexcept override;
    ControlOutput step(const ControlInput& in) noexcept override;

    std::span<const double> parameters() const noexcept override;
    std::string_view parameterLabel() const noexcept override { return "theta"; }

    std::vector<std::uint8_t> saveLearnedState() const override;
    void loadLearnedState(std::span<const std::uint8_t> blob) override;
    void clearLearnedState() noexcept override;

    const NnItsmParams& params() const noexcept { return params_; }
    const AdaptiveState& adaptiveState() const noexcept { return state_; }
    // The components of Psi (26) for the given signals and weight norm.
    static Eigen::Matrix<double, kThetaSize, 1> psi(const HeldSignals& held,
                                                    double weight_norm) noexcept;

  private:
    bool adaptationFrozen(double s_norm) const noexcept;
    // dx/dt of weights and theta_hat at x; act holds the hidden layer at x.
    void rate(const AdaptiveState& x, const HeldSignals& held, const NetActivations& act,
              double s_norm, AdaptiveState& dx) const noexcept;
    void advanceAdaptation(const HeldSignals& held, const NetActivations& act_now,
                           double s_norm) noexcept;

    NnItsmParams params_;
    NnItsmNetworks nets_;
    AdaptiveState state_;  // all W_hat then theta_hat
    // RK4 scratch, allocated once at construction.
    AdaptiveState k1_, k2_, k3_, k4_, stage_;
    NetActivations stage_act_;

    Vec2 i1_ = Vec2::Zero();
    Vec2 i2_ = Vec2::Zero();
    Vec2 eta_ = Vec2::Zero();
    bool first_step_ = true;
};

}  // namespace exo
