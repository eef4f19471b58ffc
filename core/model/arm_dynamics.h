#pragma once
// Rigid-body dynamics of the exoskeleton + subject arm in the sagittal plane:
//   M(q) ddq + C(q, dq) dq + P(q) + D(dq) = u + tau_ext
// q = (shoulder, elbow) measured from the downward vertical (q = 0: arm hanging),
// the elbow angle relative to the upper arm. P(q) = dV/dq is gravity plus the
// subject's passive joint springs; D(dq) is gearbox friction plus passive damping. A
// simulated subject's impedance (SubjectSpec::impedance) adds its spring to P and its
// damping and reflex to D (core/model/subject_impedance.h).
// C is built from Christoffel symbols, so dM/dt - 2C is skew symmetric.
#include <optional>

#include "core/math/types.h"
#include "core/model/body_segments.h"
#include "core/model/plant_dynamics.h"
#include "core/model/plant_params.h"

namespace exo {

// The two links with exoskeleton and subject segments lumped together.
struct LumpedArm {
    double l1 = 0.0;            // m, shoulder to elbow
    double m1c1 = 0.0;          // kg m, first moment of link 1 about the shoulder
    double m2 = 0.0;            // kg, mass of link 2
    double m2c2 = 0.0;          // kg m, first moment of link 2 about the elbow
    double j1 = 0.0;            // kg m^2, link 1 about the shoulder
    double j2 = 0.0;            // kg m^2, link 2 about the elbow
    Vec2 rotor = Vec2::Zero();  // kg m^2, reflected motor inertia on each joint
};

// `segment_mass_scale`: the subject's segments weigh this many times what Winter's tables say.
LumpedArm lumpArm(const PlantParams& plant, const std::optional<Anthropometry>& subject,
                  double segment_mass_scale = 1.0);

class ArmDynamics final : public PlantDynamics {
  public:
    ArmDynamics(const PlantParams& plant, const std::optional<Anthropometry>& subject);
    // The subject with its joint impedance and its true segment masses: the plant a
    // simulator runs.
    ArmDynamics(const PlantParams& plant, const SubjectSpec& subject);
    // The exoskeleton's own model as this subject wears it: its links and rotors (the upper
    // link slid to the subject's upper-arm length) and its gearbox friction, without the
    // subject's segments or joints. What a controller or an estimate knows beforehand.
    static ArmDynamics exoAlone(const PlantParams& plant, const SubjectSpec& subject);

    Mat2 inertia(const Vec2& q) const noexcept override;
    Mat2 coriolis(const Vec2& q, const Vec2& dq) const noexcept override;
    Vec2 potentialTorque(const Vec2& q) const noexcept override;  // gravity + passive springs
    Vec2 dissipation(const Vec2& dq) const noexcept override;     // friction + passive damping
    Vec2 acceleration(const Vec2& q, const Vec2& dq, const Vec2& tau) const noexcept override;

    double kineticEnergy(const Vec2& q, const Vec2& dq) const noexcept override;
    double potentialEnergy(const Vec2& q) const noexcept override;

    double gravity() const noexcept { return gravity_; }
    const std::array<JointFriction, kJoints>& friction() const noexcept { return friction_; }
    const std::array<PassiveJoint, kJoints>& passive() const noexcept { return passive_; }
    const std::array<JointImpedanceSpec, kJoints>& impedance() const noexcept { return impedance_; }

    const LumpedArm& lumped() const noexcept { return arm_; }
    bool hasSubject() const noexcept { return has_subject_; }

  private:
    ArmDynamics(const LumpedArm& arm, const PlantParams& plant, bool has_subject);

    LumpedArm arm_;
    double gravity_;
    bool has_subject_;
    std::array<JointFriction, kJoints> friction_;
    std::array<PassiveJoint, kJoints> passive_;
    std::array<JointImpedanceSpec, kJoints> impedance_{};
    bool has_impedance_ = false;  // any term non-zero: else P and D are exactly as without
};

}  // namespace exo
