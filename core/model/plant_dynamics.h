#pragma once
// What the simulator integrates: a 2-DOF rigid arm
//   M(q) ddq + C(q, dq) dq + P(q) + D(dq) = tau
// with C from Christoffel symbols. ArmDynamics (the exoskeleton + subject) and
// PayloadArmDynamics (seed 001, Appendix II) implement it.
#include "core/math/types.h"

namespace exo {

class PlantDynamics {
  public:
    virtual ~PlantDynamics() = default;

    virtual Mat2 inertia(const Vec2& q) const noexcept = 0;
    virtual Mat2 coriolis(const Vec2& q, const Vec2& dq) const noexcept = 0;
    virtual Vec2 potentialTorque(const Vec2& q) const noexcept = 0;  // dV/dq
    virtual Vec2 dissipation(const Vec2& dq) const noexcept = 0;     // friction, damping
    // ddq for the applied torque tau.
    virtual Vec2 acceleration(const Vec2& q, const Vec2& dq, const Vec2& tau) const noexcept = 0;

    virtual double kineticEnergy(const Vec2& q, const Vec2& dq) const noexcept {
        return 0.5 * dq.dot(inertia(q) * dq);
    }
    virtual double potentialEnergy(const Vec2& q) const noexcept = 0;
};

}  // namespace exo
