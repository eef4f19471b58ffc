#pragma once
// The exoskeleton + subject plant (ArmDynamics) in linear-in-parameters form. With the
// lumped link parameters of LumpedArm and r1, r2 the reflected rotor inertias:
//   theta_1  = j1 + j2 + m2 l1^2 + r1   M11 = theta_1 + 2 theta_4 c2
//   theta_2  = j2                        M12 = theta_2 + theta_4 c2
//   theta_3  = j2 + r2                   M22 = theta_3
//   theta_4  = m2c2 l1                   C from h = theta_4 sin q2
//   theta_5  = m1c1 + m2 l1              gravity g theta_5 sin q1 (shoulder)
//   theta_6  = m2c2                      gravity g theta_6 sin(q1 + q2) (both)
//   theta_7,8  viscous friction + passive damping of joint 1, 2 (times y_j)
//   theta_9,10 Coulomb friction of joint 1, 2 (times tanh(y_j / v_s,j), v_s known)
//   theta_11,12 passive stiffness of joint 1, 2 (times q_j)
//   theta_13,14 -stiffness * rest angle of joint 1, 2 (a constant torque)
// Minimal: the 14 columns are independent functions; g and the friction smoothing
// velocities are known constants. Without a subject theta_11..14 are zero and the
// damping is the gearbox's alone.
#include <array>

#include "core/model/arm_dynamics.h"
#include "core/model/linear_model.h"

namespace exo {

class ExoRegressor final : public LinearModel {
  public:
    static constexpr int kParameters = 14;

    ExoRegressor(double gravity, const std::array<JointFriction, kJoints>& friction);

    const char* plantName() const noexcept override { return "exo"; }
    int parameterCount() const noexcept override { return kParameters; }
    std::vector<std::string> parameterNames() const override;

    void regressor(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z,
                   Regressor& Y) const noexcept override;
    Vec2 known(const Vec2&, const Vec2&, const Vec2&, const Vec2&) const noexcept override {
        return Vec2::Zero();
    }
    Mat2 inertia(const Vec2& q, const ParamVector& theta) const noexcept override;
    Mat2 coriolis(const Vec2& q, const Vec2& x, const ParamVector& theta) const noexcept override;

    // The parameters of an ArmDynamics (the plant a simulator runs).
    static ParamVector parametersOf(const ArmDynamics& arm);

  private:
    double gravity_;
    Vec2 smoothing_velocity_;
};

}  // namespace exo
