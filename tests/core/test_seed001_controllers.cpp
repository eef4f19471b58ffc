// Each seed-001 control law against the formula computed by hand from the plant model,
// its adaptation step, its parameter checks and its learned state.
#include <memory>

#include <gtest/gtest.h>

#include "core/config/controller_factory.h"
#include "core/control/berghuis_controller.h"
#include "core/control/learned_state_blob.h"
#include "core/control/pd_gravity_controller.h"
#include "core/control/slotine_li_controller.h"
#include "core/model/arm_dynamics.h"
#include "core/model/payload_arm_regressor.h"

namespace exo {
namespace {

ControlInput sampleInput() {
    ControlInput in;
    in.t = 0.3;
    in.q = Vec2(0.4, 1.2);
    in.dq = Vec2(-0.3, 0.8);
    in.desired.q = Vec2(0.35, 1.27);
    in.desired.dq = Vec2(-0.1, 0.6);
    in.desired.ddq = Vec2(0.9, -1.4);
    return in;
}

std::shared_ptr<const LinearModel> payloadModel() {
    return std::make_shared<const PayloadArmRegressor>();
}

// Y of the payload: Mp(q) z + Cp(q, x) y.
Vec2 payloadColumn(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z) {
    return kPayloadArmPerKg.inertia(q[1]) * z + kPayloadArmPerKg.coriolis(q[1], x) * y;
}

TEST(BerghuisController, TorqueAndAdaptationAreThePapers) {
    BerghuisParams p;  // Kp = 75, Kd = 40, lambda0 = 0.5, Gamma = 15
    const double m_hat = 1.3;
    BerghuisController c(p, payloadModel(), ParamVector::Constant(1, m_hat), true);
    const ControlInput in = sampleInput();
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const double lambda = 0.5 / (1.0 + e.norm());
    const Vec2 x = in.dq - lambda * e;
    const PayloadArmDynamics arm(m_hat);  // the model with the estimated payload
    const Vec2 expected = arm.inertia(in.q) * in.desired.ddq +
                          arm.coriolis(in.q, x) * in.desired.dq - 40.0 * de - 75.0 * e;
    const ControlOutput out = c.step(in);
    EXPECT_NEAR((out.u - expected).norm(), 0.0, 1e-12);
    EXPECT_NEAR((out.u_robust - (-40.0 * de - 75.0 * e)).norm(), 0.0, 1e-12);
    const Vec2 s = de + lambda * e;
    EXPECT_NEAR(out.s_norm, s.norm(), 1e-15);
    const double rate = -15.0 * payloadColumn(in.q, x, in.desired.dq, in.desired.ddq).dot(s);
    EXPECT_NEAR(c.estimate()[0], m_hat + 0.001 * rate, 1e-14);
    ASSERT_EQ(c.parameters().size(), 1u);
    EXPECT_EQ(c.parameters()[0], c.estimate()[0]);
    EXPECT_EQ(c.parameterLabel(), "param");
}

TEST(BerghuisController, KnownParameterLawOnTheExoskeleton) {
    PlantChoice plant;
    plant.subject = parseSubject("s2");
    const ArmDynamics arm(plant.params, plant.subject.body);
    BerghuisParams p;
    p.kp = Vec2(150.0, 100.0);
    p.kd = Vec2(30.0, 20.0);
    p.lambda0 = 1.0;
    BerghuisController c(p, makeLinearModel(plant), trueParameters(plant), false);
    EXPECT_EQ(c.kind(), "berghuis-known");
    const ControlInput in = sampleInput();
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const Vec2 x = in.dq - (1.0 / (1.0 + e.norm())) * e;
    // (2): M qdd_d + C(q, dq - lambda e) dq_d + G(q) (+ friction at dq_d) - Kd de - Kp e.
    const Vec2 expected = arm.inertia(in.q) * in.desired.ddq +
                          arm.coriolis(in.q, x) * in.desired.dq + arm.potentialTorque(in.q) +
                          arm.dissipation(in.desired.dq) - p.kd.cwiseProduct(de) -
                          p.kp.cwiseProduct(e);
    const ControlOutput out = c.step(in);
    EXPECT_NEAR((out.u - expected).norm(), 0.0, 1e-10);
    EXPECT_TRUE(c.parameters().empty());
    EXPECT_TRUE(c.estimate().isApprox(trueParameters(plant)));  // nothing adapts
}

TEST(SlotineLiController, TorqueAndAdaptationAreTheUsualForm) {
    SlotineLiParams p;  // Kd = 25, lambda0 = 1, Gamma = 15
    const double m_hat = 0.8;
    SlotineLiController c(p, payloadModel(), ParamVector::Constant(1, m_hat));
    const ControlInput in = sampleInput();
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const Vec2 dq_r = in.desired.dq - e;
    const Vec2 ddq_r = in.desired.ddq - de;
    const Vec2 s = de + e;
    const PayloadArmDynamics arm(m_hat);
    const Vec2 expected = arm.inertia(in.q) * ddq_r + arm.coriolis(in.q, in.dq) * dq_r - 25.0 * s;
    const ControlOutput out = c.step(in);
    EXPECT_NEAR((out.u - expected).norm(), 0.0, 1e-12);
    const double rate = -15.0 * payloadColumn(in.q, in.dq, dq_r, ddq_r).dot(s);
    EXPECT_NEAR(c.estimate()[0], m_hat + 0.001 * rate, 1e-14);
}

TEST(PdGravityController, CompensatesThePotentialTorque) {
    PlantChoice plant;
    plant.subject = parseSubject("s1");
    const ArmDynamics arm(plant.params, plant.subject.body);
    PdGravityParams p;
    PdGravityController c(p, makeLinearModel(plant), trueParameters(plant));
    const ControlInput in = sampleInput();
    const Vec2 e = in.q - in.desired.q;
    const Vec2 de = in.dq - in.desired.dq;
    const Vec2 expected = arm.potentialTorque(in.q) - 75.0 * e - 40.0 * de;
    EXPECT_NEAR((c.step(in).u - expected).norm(), 0.0, 1e-12);
    EXPECT_TRUE(c.parameters().empty());
}

TEST(Seed001Params, InvalidValuesAreRefusedWithTheKey) {
    BerghuisParams b;
    b.kp[1] = -1.0;
    try {
        BerghuisController c(b, payloadModel(), ParamVector::Zero(1), true);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("controller.berghuis.kp[1] must be a positive"),
                  std::string::npos)
            << e.what();
    }
    SlotineLiParams s;
    s.lambda0 = 0.0;
    EXPECT_THROW(SlotineLiController(s, payloadModel(), ParamVector::Zero(1)),
                 std::invalid_argument);
    EXPECT_THROW(SlotineLiController(SlotineLiParams{}, payloadModel(), ParamVector::Zero(3)),
                 std::invalid_argument);
    EXPECT_THROW(SlotineLiController(SlotineLiParams{}, nullptr, ParamVector::Zero(1)),
                 std::invalid_argument);
    EXPECT_THROW(parseModelEstimate("guess"), std::invalid_argument);
}

// verifies: RC-28
TEST(Seed001LearnedState, RoundTripsAndRefusesAnotherPlantOrKind) {
    RunConfig config;
    config.controller_kind = "berghuis";
    PlantChoice arm;
    arm.kind = PlantKind::PayloadArm;
    auto first = makeController(config, arm);
    const ControlInput in = sampleInput();
    for (int k = 0; k < 10; ++k) first->step(in);
    const double learned = first->parameters()[0];
    EXPECT_NE(learned, 0.0);
    auto second = makeController(config, arm);
    second->loadLearnedState(first->saveLearnedState());
    EXPECT_EQ(second->parameters()[0], learned);
    second->clearLearnedState();
    EXPECT_EQ(second->parameters()[0], 0.0);  // back to the device: no payload

    PlantChoice exo_plant;
    auto on_exo = makeController(config, exo_plant);
    EXPECT_THROW(on_exo->loadLearnedState(first->saveLearnedState()), LearnedStateError);
    config.controller_kind = "slotine-li";
    auto other_kind = makeController(config, arm);
    try {
        other_kind->loadLearnedState(first->saveLearnedState());
        FAIL();
    } catch (const LearnedStateError& e) {
        EXPECT_NE(std::string(e.what()).find("'berghuis', not 'slotine-li'"), std::string::npos);
    }
}

}  // namespace
}  // namespace exo
