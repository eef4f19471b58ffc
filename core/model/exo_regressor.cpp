#include "core/model/exo_regressor.h"

#include <cmath>

namespace exo {

ExoRegressor::ExoRegressor(double gravity, const std::array<JointFriction, kJoints>& friction)
    : gravity_(gravity),
      smoothing_velocity_(friction[0].smoothing_velocity, friction[1].smoothing_velocity) {}

std::vector<std::string> ExoRegressor::parameterNames() const {
    return {"j1+j2+m2*l1^2+r1",
            "j2",
            "j2+r2",
            "m2c2*l1",
            "m1c1+m2*l1",
            "m2c2",
            "viscous_1",
            "viscous_2",
            "coulomb_1",
            "coulomb_2",
            "stiffness_1",
            "stiffness_2",
            "spring_offset_1",
            "spring_offset_2"};
}

void ExoRegressor::regressor(const Vec2& q, const Vec2& x, const Vec2& y, const Vec2& z,
                             Regressor& Y) const noexcept {
    const double c2 = std::cos(q[1]);
    const double s2 = std::sin(q[1]);
    const double g1 = gravity_ * std::sin(q[0]);
    const double g12 = gravity_ * std::sin(q[0] + q[1]);
    Y.setZero(kJoints, kParameters);
    Y(0, 0) = z[0];
    Y(0, 1) = z[1];
    Y(1, 1) = z[0];
    Y(1, 2) = z[1];
    // theta_4: the coupling in M and the Coriolis/centrifugal terms C(q, x) y.
    Y(0, 3) = c2 * (2.0 * z[0] + z[1]) - s2 * (x[1] * y[0] + (x[0] + x[1]) * y[1]);
    Y(1, 3) = c2 * z[0] + s2 * x[0] * y[0];
    Y(0, 4) = g1;
    Y(0, 5) = g12;
    Y(1, 5) = g12;
    for (int j = 0; j < kJoints; ++j) {
        Y(j, 6 + j) = y[j];
        Y(j, 8 + j) = std::tanh(y[j] / smoothing_velocity_[j]);
        Y(j, 10 + j) = q[j];
        Y(j, 12 + j) = 1.0;
    }
}

Mat2 ExoRegressor::inertia(const Vec2& q, const ParamVector& theta) const noexcept {
    const double c2 = std::cos(q[1]);
    Mat2 m;
    m(0, 0) = theta[0] + 2.0 * theta[3] * c2;
    m(0, 1) = theta[1] + theta[3] * c2;
    m(1, 0) = m(0, 1);
    m(1, 1) = theta[2];
    return m;
}

Mat2 ExoRegressor::coriolis(const Vec2& q, const Vec2& x, const ParamVector& theta) const noexcept {
    const double h = theta[3] * std::sin(q[1]);
    Mat2 c;
    c << -h * x[1], -h * (x[0] + x[1]), h * x[0], 0.0;
    return c;
}

ParamVector ExoRegressor::parametersOf(const ArmDynamics& arm) {
    const LumpedArm& a = arm.lumped();
    ParamVector theta = ParamVector::Zero(kParameters);
    theta[0] = a.j1 + a.j2 + a.m2 * a.l1 * a.l1 + a.rotor[0];
    theta[1] = a.j2;
    theta[2] = a.j2 + a.rotor[1];
    theta[3] = a.m2c2 * a.l1;
    theta[4] = a.m1c1 + a.m2 * a.l1;
    theta[5] = a.m2c2;
    for (int j = 0; j < kJoints; ++j) {
        theta[6 + j] = arm.friction()[j].viscous;
        theta[8 + j] = arm.friction()[j].coulomb;
        if (arm.hasSubject()) {
            const PassiveJoint& p = arm.passive()[j];
            theta[6 + j] += p.damping;
            theta[10 + j] = p.stiffness;
            theta[12 + j] = -p.stiffness * p.rest_angle;
        }
    }
    return theta;
}

}  // namespace exo
