#pragma once
// The four networks of seed 000 (4)-(9), (24) and their adaptation laws (56), over one
// flat, fixed-capacity state vector so that RK4 can treat all weights and theta_hat as
// a single state. Because X_M = I (x) q and W_1M is block diagonal, column j of M_hat
// is its own 3-layer net W2M_j^T sigma(W1M_j^T q); likewise C_hat with input [q; dq].
// So there are six small nets, each with an input x, a hidden layer and a scalar r
// that multiplies its output in u_NN:
//   net    input     r          net    input     r
//   M_1    q         ddq_r[0]   C_2    [q; dq]   dq_r[1]
//   M_2    q         ddq_r[1]   G      q         1
//   C_1    [q; dq]   dq_r[0]    D      dq        1
// For each: z = W1^T x, S = sigma(z), S' = S (1 - S), output W2^T S r, and
//   dW1 = Gamma1 x (S' .* (W2 s))^T r,   dW2 = Gamma2 (S - S' .* z) r s^T.
#include <array>

#include <Eigen/Core>

#include "core/control/nn_itsm_params.h"
#include "core/math/types.h"

namespace exo {

inline constexpr int kNetCount = 6;
inline constexpr int kMaxNetInput = 2 * kJoints;
inline constexpr int kMaxWeightCount =
    2 * (kJoints * kMaxHidden + kMaxHidden * kJoints) +       // M_1, M_2
    2 * (kMaxNetInput * kMaxHidden + kMaxHidden * kJoints) +  // C_1, C_2
    2 * (kJoints * kMaxHidden + kMaxHidden * kJoints);        // G, D
inline constexpr int kMaxAdaptiveState = kMaxWeightCount + kThetaSize;

// Runtime-sized but with fixed capacity: lives inline, never on the heap.
using AdaptiveState = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAdaptiveState, 1>;
using HiddenVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHidden, 1>;
using NetInput = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxNetInput, 1>;

// The measured and reference signals of one control step, held over its RK4 stages.
struct HeldSignals {
    Vec2 q = Vec2::Zero();
    Vec2 dq = Vec2::Zero();
    Vec2 s = Vec2::Zero();
    Vec2 dq_r = Vec2::Zero();
    Vec2 ddq_r = Vec2::Zero();
};

struct NetActivations {
    std::array<HiddenVector, kNetCount> z;
    std::array<HiddenVector, kNetCount> S;
};

class NnItsmNetworks {
  public:
    explicit NnItsmNetworks(const NnItsmParams& params);

    int weightCount() const noexcept { return weight_count_; }
    int stateSize() const noexcept { return weight_count_ + kThetaSize; }

    void activate(const AdaptiveState& x, const HeldSignals& held,
                  NetActivations& act) const noexcept;
    // u_NN = M_hat ddq_r + C_hat dq_r + G_hat + D_hat (24).
    Vec2 output(const AdaptiveState& x, const HeldSignals& held,
                const NetActivations& act) const noexcept;
    // Writes the weight part of dx/dt (56); the theta part is left untouched.
    void weightRate(const AdaptiveState& x, const HeldSignals& held, const NetActivations& act,
                    AdaptiveState& dx) const noexcept;
    // ||W_hat||_F over all eight weight matrices together.
    double weightNorm(const AdaptiveState& x) const noexcept;

  private:
    struct Block {
        int inputs = 0;
        int hidden = 0;
        int w1 = 0;  // offset of W1 (inputs x hidden, column-major)
        int w2 = 0;  // offset of W2 (hidden x joints, column-major)
        double rate1 = 0.0;
        double rate2 = 0.0;
    };

    NetInput inputOf(int net, const HeldSignals& held) const noexcept;
    static double scaleOf(int net, const HeldSignals& held) noexcept;

    std::array<Block, kNetCount> blocks_;
    int weight_count_ = 0;
};

}  // namespace exo
