#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/math/odd_power.h"
#include "core/math/sigmoid.h"
#include "nn_itsm_test_support.h"

namespace exo {
namespace {

using test::inputAt;
using test::loadRandomState;

std::string paramsError(const NnItsmParams& p) {
    try {
        NnItsmController c(p);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(NnItsm, StartsOnTheSlidingSurfaceWithZeroTorque) {
    NnItsmController c(NnItsmParams{});
    const ControlOutput out = c.step(inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero()));
    EXPECT_EQ(out.s_norm, 0.0);    // eta = -de(0)
    EXPECT_EQ(out.u.norm(), 0.0);  // all weights and theta_hat start at zero
    EXPECT_EQ(out.u, out.u_model + out.u_robust);
}

TEST(NnItsm, IntegralsAlwaysRunEvenWhenFrozen) {
    NnItsmParams p;
    NnItsmController c(p);
    const Vec2 q(0.0, 0.785);
    // Hold the arm still at a constant error: s grows by alpha sig(e)^gamma1 dt + beta ...
    const ControlInput first = inputAt(0.0, q, Vec2::Zero());
    c.step(first);
    ControlInput in = first;
    const ControlOutput second = c.step(in);
    const Vec2 e = first.desired.q - q;
    const Vec2 de = first.desired.dq;
    const Vec2 expected_s = p.dt * (p.alpha.cwiseProduct(oddPower(e, p.gamma1)) +
                                    p.beta.cwiseProduct(oddPower(de, p.gamma2)));
    EXPECT_NEAR(second.s_norm, expected_s.norm(), 1e-15);
    EXPECT_LT(second.s_norm, p.delta);  // frozen, yet s moved
}

TEST(NnItsm, FreezesWeightsAndThetaWhileSBelowDelta) {
    NnItsmController c(NnItsmParams{});
    loadRandomState(c, 3, 0.5);
    const AdaptiveState before = c.adaptiveState();
    // ||s|| stays tiny over a few steps near the trajectory.
    for (int k = 0; k < 5; ++k) {
        const double t = k * 0.001;
        const DesiredState d = desiredAt(paperProtocol(), t);
        const ControlOutput out = c.step({t, d.q, d.dq, d});
        ASSERT_LT(out.s_norm, 0.2);
    }
    EXPECT_EQ((c.adaptiveState() - before).norm(), 0.0);
}

TEST(NnItsm, AdaptsWhenSAboveDeltaOrFreezeDisabled) {
    NnItsmController adapting(NnItsmParams{});
    adapting.step(inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero()));
    // A velocity jump moves s out of the dead zone: ||s|| = ||de - de(0)|| >= delta.
    const ControlOutput out = adapting.step(inputAt(0.001, Vec2(0.0, 0.785), Vec2(-0.5, 0.3)));
    ASSERT_GE(out.s_norm, 0.2);
    EXPECT_GT(adapting.adaptiveState().norm(), 0.0);
    EXPECT_GT(adapting.parameters()[0], 0.0);  // dtheta_1 = Gamma_theta * 1 * ||s||

    NnItsmParams no_freeze;
    no_freeze.freeze_below_delta = false;
    NnItsmController always(no_freeze);
    always.step(inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero()));
    const ControlOutput small = always.step(inputAt(0.001, Vec2(0.0, 0.785), Vec2(-0.01, 0.0)));
    ASSERT_LT(small.s_norm, 0.2);
    EXPECT_GT(always.adaptiveState().norm(), 0.0);
}

TEST(NnItsm, ModelTorqueIsTheFourNetworksOfTheDesign) {
    NnItsmParams p;
    p.hidden = {3, 4, 2, 5};
    NnItsmController c(p);
    loadRandomState(c, 11, 0.8);
    const AdaptiveState x = c.adaptiveState();
    const ControlInput in = inputAt(0.0, Vec2(0.2, 0.9), Vec2(0.1, -0.3));
    const ControlOutput out = c.step(in);
    // Rebuild u_NN by hand from the flat layout: M_1, M_2, C_1, C_2, G, D.
    const Vec2 de = in.desired.dq - in.dq;
    const Vec2 e = in.desired.q - in.q;
    const Vec2 dq_r = in.desired.dq - de;  // eta = -de(0), integrals zero
    const Vec2 ddq_r = in.desired.ddq + p.alpha.cwiseProduct(oddPower(e, p.gamma1)) +
                       p.beta.cwiseProduct(oddPower(de, p.gamma2));
    int offset = 0;
    auto net = [&](const Eigen::VectorXd& input, int hidden) {
        const int n_in = static_cast<int>(input.size());
        Eigen::Vector2d y = Eigen::Vector2d::Zero();
        for (int k = 0; k < hidden; ++k) {
            double z = 0.0;
            for (int i = 0; i < n_in; ++i) z += x[offset + k * n_in + i] * input[i];
            const double a = logistic(z);
            for (int j = 0; j < 2; ++j) y[j] += x[offset + n_in * hidden + j * hidden + k] * a;
        }
        offset += n_in * hidden + hidden * 2;
        return y;
    };
    Eigen::VectorXd qv(2), qdq(4), dqv(2);
    qv << in.q;
    qdq << in.q, in.dq;
    dqv << in.dq;
    Mat2 m_hat, c_hat;
    m_hat.col(0) = net(qv, 3);
    m_hat.col(1) = net(qv, 3);
    c_hat.col(0) = net(qdq, 4);
    c_hat.col(1) = net(qdq, 4);
    const Vec2 g_hat = net(qv, 2);
    const Vec2 d_hat = net(dqv, 5);
    const Vec2 u_nn = m_hat * ddq_r + c_hat * dq_r + g_hat + d_hat;
    EXPECT_LT((out.u_model - u_nn).norm(), 1e-12);
    EXPECT_EQ(out.s_norm, 0.0);
    EXPECT_EQ(out.u_robust.norm(), 0.0);  // u_SM is proportional to s
}

TEST(NnItsm, RobustTermFollowsEquation62) {
    NnItsmParams p;
    p.K = Vec2(0.7, 1.3);
    NnItsmController c(p);
    loadRandomState(c, 5, 0.3);
    c.step(inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero()));
    const AdaptiveState x = c.adaptiveState();
    const ControlInput in = inputAt(0.001, Vec2(0.01, 0.78), Vec2(0.2, -0.1));
    const ControlOutput out = c.step(in);
    // Recompute s (second step: integrals hold one dt of the first step's integrands).
    const ControlInput in0 = inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero());
    const Vec2 e0 = in0.desired.q - in0.q, de0 = in0.desired.dq - in0.dq;
    const Vec2 i1 = p.dt * oddPower(e0, p.gamma1), i2 = p.dt * oddPower(de0, p.gamma2);
    const Vec2 e = in.desired.q - in.q, de = in.desired.dq - in.dq;
    HeldSignals h;
    h.q = in.q;
    h.dq = in.dq;
    h.s = de + p.alpha.cwiseProduct(i1) + p.beta.cwiseProduct(i2) - de0;
    h.dq_r = in.desired.dq + p.alpha.cwiseProduct(i1) + p.beta.cwiseProduct(i2) - de0;
    h.ddq_r = in.desired.ddq + p.alpha.cwiseProduct(oddPower(e, p.gamma1)) +
              p.beta.cwiseProduct(oddPower(de, p.gamma2));
    const int nw = static_cast<int>(x.size()) - kThetaSize;
    const double w_norm = x.head(nw).norm();
    const double gain = x.tail(kThetaSize).dot(NnItsmController::psi(h, w_norm));
    const Vec2 u_sm = gain * p.K.cwiseProduct(h.s) / (h.s.norm() + p.delta);
    EXPECT_NEAR(out.s_norm, h.s.norm(), 1e-14);
    EXPECT_LT((out.u_robust - u_sm).norm(), 1e-12);
    EXPECT_NEAR(out.w_norm, w_norm, 1e-12);
}

TEST(NnItsm, Rk4StepMatchesAFineIntegrationOfTheAdaptationLaws) {
    NnItsmParams p;
    p.freeze_below_delta = false;
    NnItsmController c(p);
    loadRandomState(c, 9, 0.6);
    c.step(inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero()));
    const AdaptiveState x0 = c.adaptiveState();
    const ControlInput in = inputAt(0.001, Vec2(0.02, 0.77), Vec2(-0.4, 0.6));
    c.step(in);
    // Reference: the same held signals, 2000 explicit midpoint sub-steps.
    const ControlInput in0 = inputAt(0.0, Vec2(0.0, 0.785), Vec2::Zero());
    const Vec2 e0 = in0.desired.q - in0.q, de0 = in0.desired.dq - in0.dq;
    const Vec2 i1 = p.dt * oddPower(e0, p.gamma1), i2 = p.dt * oddPower(de0, p.gamma2);
    const Vec2 e = in.desired.q - in.q, de = in.desired.dq - in.dq;
    HeldSignals h;
    h.q = in.q;
    h.dq = in.dq;
    h.s = de + p.alpha.cwiseProduct(i1) + p.beta.cwiseProduct(i2) - de0;
    h.dq_r = in.desired.dq + p.alpha.cwiseProduct(i1) + p.beta.cwiseProduct(i2) - de0;
    h.ddq_r = in.desired.ddq + p.alpha.cwiseProduct(oddPower(e, p.gamma1)) +
              p.beta.cwiseProduct(oddPower(de, p.gamma2));
    const NnItsmNetworks nets(p);
    auto f = [&](const AdaptiveState& x) {
        NetActivations act;
        nets.activate(x, h, act);
        AdaptiveState dx(x.size());
        nets.weightRate(x, h, act, dx);
        dx.tail(kThetaSize) =
            p.gamma_theta * h.s.norm() * NnItsmController::psi(h, nets.weightNorm(x));
        return dx;
    };
    AdaptiveState x = x0;
    const int n = 2000;
    const double dt = p.dt / n;
    for (int k = 0; k < n; ++k) {
        const AdaptiveState mid = x + 0.5 * dt * f(x);
        x += dt * f(mid);
    }
    const double change = (x - x0).norm();
    ASSERT_GT(change, 1e-5);
    EXPECT_LT((c.adaptiveState() - x).norm(), 1e-6 * change);
}

TEST(NnItsm, WeightRateOfAFreshNetIsGammaTimesHalfS) {
    // With W = 0: z = 0, S = 1/2, so dW2_G = Gamma2 * (1/2) s^T and dW1 = 0.
    NnItsmParams p;
    const NnItsmNetworks nets(p);
    AdaptiveState x = AdaptiveState::Zero(nets.stateSize());
    HeldSignals h;
    h.s = Vec2(0.3, -0.2);
    NetActivations act;
    nets.activate(x, h, act);
    AdaptiveState dx = AdaptiveState::Zero(nets.stateSize());
    nets.weightRate(x, h, act, dx);
    // G is the fifth net: after M_1, M_2 (2*5 + 5*2 each) and C_1, C_2 (4*5 + 5*2 each).
    const int g_w2 = 2 * 20 + 2 * 30 + 2 * 5;
    for (int k = 0; k < 5; ++k) {
        EXPECT_DOUBLE_EQ(dx[g_w2 + k], 2.0 * 0.5 * 0.3);
        EXPECT_DOUBLE_EQ(dx[g_w2 + 5 + k], 2.0 * 0.5 * -0.2);
    }
    EXPECT_EQ(dx.segment(100, 10).norm(), 0.0);  // dW1_G
}

// verifies: RC-39
TEST(NnItsm, InvalidParametersAreClearErrors) {
    NnItsmParams p;
    p.hidden.C = 0;
    EXPECT_NE(paramsError(p).find("controller.hidden.C"), std::string::npos);
    p = NnItsmParams{};
    p.hidden.M = 99;
    EXPECT_NE(paramsError(p).find("between 1 and 16"), std::string::npos);
    p = NnItsmParams{};
    p.K[1] = -1.0;
    EXPECT_NE(paramsError(p).find("controller.K[1] must be a positive number (got -1)"),
              std::string::npos);
    p = NnItsmParams{};
    p.gamma1 = 1.5;
    EXPECT_NE(paramsError(p).find("gamma1"), std::string::npos);
    p = NnItsmParams{};
    p.learning_rate.D2 = 0.0;
    EXPECT_NE(paramsError(p).find("learning_rate.D2"), std::string::npos);
    p = NnItsmParams{};
    p.delta = std::nan("");
    EXPECT_NE(paramsError(p).find("delta"), std::string::npos);
}

}  // namespace exo
