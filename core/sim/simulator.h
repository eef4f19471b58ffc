#pragma once
// The simulated plant: a PlantDynamics (the exoskeleton + subject, or the payload arm
// of seed 001) integrated by classical RK4 at a sub-step of the control period, the
// torque held constant over the period (zero-order hold) after the actuators' torque
// limits, plus the sensor model and a disturbance torque. The exoskeleton's mechanical
// stops (PlantParams::stops) push back as stiff springs inside every RK4 evaluation; a
// braked joint is held where it is while the other moves (its acceleration with the
// braked joint's held at zero).
#include <array>
#include <cstdint>
#include <memory>

#include "core/math/types.h"
#include "core/model/arm_dynamics.h"
#include "core/model/plant_choice.h"
#include "core/model/plant_params.h"
#include "core/sim/sensor_model.h"

namespace exo {

class Simulator {
  public:
    Simulator(const PlantParams& plant, const SubjectSpec& subject, double dt, std::uint64_t seed);
    // Either plant. The payload arm reads an ideal sensor (true angles, true velocity plus
    // plant.params.sensor.velocity_noise_sigma) and has payload_arm.torque_limit.
    Simulator(const PlantChoice& plant, double dt, std::uint64_t seed);

    void reset(const Vec2& q0, const Vec2& dq0) noexcept;
    // The sensors' reading at the current time.
    Measurement measure() noexcept;
    // Saturates the command, holds it for one control period and integrates.
    // Returns the torque actually applied.
    Vec2 step(const Vec2& u_command) noexcept;
    // The safe state: the brakes hold the joints where they are.
    void setBrake(bool engaged) noexcept;
    // Someone puts the device on, or takes it off (a subject "exo": nobody): the dynamics
    // change, the posture and the velocity stay. Not real-time (it allocates).
    void setSubject(const PlantParams& plant, const SubjectSpec& subject);
    // One joint's brake (each joint has its own).
    void setBrake(int joint, bool engaged) noexcept;
    bool braked(int joint) const noexcept { return braked_[joint]; }

    double time() const noexcept { return time_; }
    const Vec2& position() const noexcept { return q_; }
    const Vec2& velocity() const noexcept { return dq_; }
    const Vec2& torqueLimits() const noexcept { return torque_limits_; }
    const PlantDynamics& dynamics() const noexcept { return *dynamics_; }
    double dt() const noexcept { return dt_; }

  private:
    Vec2 disturbance(double t) const noexcept;
    Vec2 stopTorque(const Vec2& q, const Vec2& dq) const noexcept;
    Vec2 acceleration(const Vec2& q, const Vec2& dq, const Vec2& tau) const noexcept;

    std::shared_ptr<const PlantDynamics> dynamics_;  // immutable: copies may share it
    SensorModel sensor_;
    Disturbance disturbance_;
    Vec2 torque_limits_;
    double dt_;
    int substeps_;
    std::array<MechanicalStop, kJoints> stops_{};  // stiffness 0: none (the payload arm)
    double time_ = 0.0;
    std::array<bool, kJoints> braked_{};
    Vec2 q_ = Vec2::Zero();
    Vec2 dq_ = Vec2::Zero();
};

}  // namespace exo
