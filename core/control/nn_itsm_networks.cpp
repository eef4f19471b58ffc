#include "core/control/nn_itsm_networks.h"

#include "core/math/sigmoid.h"

namespace exo {
namespace {

enum Net { kM1 = 0, kM2, kC1, kC2, kG, kD };

using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd>;
using MatrixMap = Eigen::Map<Eigen::MatrixXd>;

}  // namespace

NnItsmNetworks::NnItsmNetworks(const NnItsmParams& params) {
    const auto& h = params.hidden;
    const auto& lr = params.learning_rate;
    const std::array<int, kNetCount> inputs{kJoints,     kJoints, 2 * kJoints,
                                            2 * kJoints, kJoints, kJoints};
    const std::array<int, kNetCount> hidden{h.M, h.M, h.C, h.C, h.G, h.D};
    const std::array<double, kNetCount> rate1{lr.M1, lr.M1, lr.C1, lr.C1, lr.G1, lr.D1};
    const std::array<double, kNetCount> rate2{lr.M2, lr.M2, lr.C2, lr.C2, lr.G2, lr.D2};
    int offset = 0;
    for (int n = 0; n < kNetCount; ++n) {
        Block& b = blocks_[n];
        b.inputs = inputs[n];
        b.hidden = hidden[n];
        b.rate1 = rate1[n];
        b.rate2 = rate2[n];
        b.w1 = offset;
        offset += b.inputs * b.hidden;
        b.w2 = offset;
        offset += b.hidden * kJoints;
    }
    weight_count_ = offset;
}

NetInput NnItsmNetworks::inputOf(int net, const HeldSignals& held) const noexcept {
    NetInput x(blocks_[net].inputs);
    switch (net) {
        case kC1:
        case kC2:
            x << held.q, held.dq;
            break;
        case kD:
            x = held.dq;
            break;
        default:
            x = held.q;
    }
    return x;
}

double NnItsmNetworks::scaleOf(int net, const HeldSignals& held) noexcept {
    switch (net) {
        case kM1:
            return held.ddq_r[0];
        case kM2:
            return held.ddq_r[1];
        case kC1:
            return held.dq_r[0];
        case kC2:
            return held.dq_r[1];
        default:
            return 1.0;
    }
}

void NnItsmNetworks::activate(const AdaptiveState& x, const HeldSignals& held,
                              NetActivations& act) const noexcept {
    for (int n = 0; n < kNetCount; ++n) {
        const Block& b = blocks_[n];
        const ConstMatrixMap w1(x.data() + b.w1, b.inputs, b.hidden);
        const NetInput input = inputOf(n, held);
        HiddenVector& z = act.z[n];
        HiddenVector& s = act.S[n];
        z.resize(b.hidden);
        s.resize(b.hidden);
        z.noalias() = w1.transpose() * input;
        for (int i = 0; i < b.hidden; ++i) s[i] = logistic(z[i]);
    }
}

Vec2 NnItsmNetworks::output(const AdaptiveState& x, const HeldSignals& held,
                            const NetActivations& act) const noexcept {
    Vec2 u = Vec2::Zero();
    for (int n = 0; n < kNetCount; ++n) {
        const Block& b = blocks_[n];
        const ConstMatrixMap w2(x.data() + b.w2, b.hidden, kJoints);
        u.noalias() += scaleOf(n, held) * (w2.transpose() * act.S[n]);
    }
    return u;
}

void NnItsmNetworks::weightRate(const AdaptiveState& x, const HeldSignals& held,
                                const NetActivations& act, AdaptiveState& dx) const noexcept {
    for (int n = 0; n < kNetCount; ++n) {
        const Block& b = blocks_[n];
        const ConstMatrixMap w2(x.data() + b.w2, b.hidden, kJoints);
        MatrixMap dw1(dx.data() + b.w1, b.inputs, b.hidden);
        MatrixMap dw2(dx.data() + b.w2, b.hidden, kJoints);
        const double r = scaleOf(n, held);
        const HiddenVector& z = act.z[n];
        const HiddenVector& s = act.S[n];
        const HiddenVector slope = s.cwiseProduct((1.0 - s.array()).matrix());  // S'
        const HiddenVector back = slope.cwiseProduct(w2 * held.s);              // S' .* (W2 s)
        const HiddenVector linearised = s - slope.cwiseProduct(z);              // S - S' z
        const NetInput input = inputOf(n, held);
        dw1.noalias() = (b.rate1 * r) * input * back.transpose();
        dw2.noalias() = (b.rate2 * r) * linearised * held.s.transpose();
    }
}

double NnItsmNetworks::weightNorm(const AdaptiveState& x) const noexcept {
    return x.head(weight_count_).norm();
}

}  // namespace exo
