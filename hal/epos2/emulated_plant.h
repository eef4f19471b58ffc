#pragma once
// The simulated plant as the two emulated drives see it, in motor coordinates: each
// drive sets its motor's current (A) and power stage and its brake's coil at the bus
// time it does so, and the first drive to see a new SYNC advances the (coupled, 2-DOF)
// plant one control period, then samples the sensors once for both. Over the period
// each joint gets the time average of the currents in effect (a current switched on
// half-way acts for half the period), times polarity * kt * N * efficiency; a joint
// whose brake holds (EmulatedBrake, its own coil and delays) does not move. Same timing
// as SimulatedExo: the first SYNC only samples.
#include <array>
#include <cstdint>

#include "core/sim/simulator.h"
#include "hal/epos2/emulated_brake.h"
#include "hal/epos2/emulated_device.h"

namespace exo::hal {

class EmulatedPlant {
  public:
    EmulatedPlant(const PlantParams& plant, const SubjectSpec& subject, double dt,
                  std::uint64_t seed, const EmulatedDevice& device);
    // The default device, powered on at `power_on_posture`.
    EmulatedPlant(const PlantParams& plant, const SubjectSpec& subject, double dt,
                  std::uint64_t seed, const Vec2& power_on_posture);

    // The drives' side, at bus time `time` (s). Current: the motor's, before the
    // amplifier's limit (PlantParams' current_limit, the hardware's maximum).
    void setMotorCurrent(int joint, double amps, double time) noexcept;
    void setTorqueEnabled(int joint, bool enabled, double time) noexcept;
    void setBrakeCoil(int joint, bool energised, double time) noexcept;
    // sync_index counts SYNCs from 1 as each drive sees them; `time` its arrival.
    void onSync(long sync_index, double time) noexcept;

    const Measurement& measured() const noexcept { return measured_; }
    // The motor current the amplifier makes now (A, motor coordinates): 0 when off.
    double appliedCurrent(int joint) const noexcept;
    // The joint torque it makes (N m).
    double jointTorque(int joint) const noexcept;
    // The true joint angle and the motor's angle (rad): polarity * N * q.
    double jointAngle(int joint) const noexcept { return sim_.position()[joint]; }
    double motorAngle(int joint) const noexcept;
    // The motor's speed from the sensors' velocity estimate (rad/s, motor).
    double motorVelocity(int joint) const noexcept;
    bool brakeEngaged(int joint) const noexcept { return sim_.braked(joint); }
    bool brakeCoil(int joint) const noexcept { return brakes_[joint].coil(); }
    int polarity(int joint) const noexcept { return device_.joints[joint].polarity; }
    // The sign from the motor's current to its torque in the encoder's direction.
    int torquePolarity(int joint) const noexcept {
        return device_.joints[joint].leads_swapped ? -polarity(joint) : polarity(joint);
    }
    // The limit switches' contacts (the joint's low / high end).
    bool lowSwitch(int joint) const noexcept;
    bool highSwitch(int joint) const noexcept;
    double lowSwitchAngle(int joint) const noexcept;
    double highSwitchAngle(int joint) const noexcept;

    double time() const noexcept { return sim_.time(); }
    double dt() const noexcept { return sim_.dt(); }
    const PlantParams& params() const noexcept { return params_; }
    const EmulatedDevice& device() const noexcept { return device_; }
    const Simulator& simulator() const noexcept { return sim_; }
    // A patient strapped in, or taken out (subject "exo"), where the arm is. Not real-time.
    void attachSubject(const SubjectSpec& subject) { sim_.setSubject(params_, subject); }
    // The joint's inertia about its axis at the present posture (kg m^2, rotor included).
    double jointInertia(int joint) const noexcept;

  private:
    double effective(int joint) const noexcept;
    void accumulate(int joint, double time) noexcept;

    PlantParams params_;
    EmulatedDevice device_;
    Simulator sim_;
    std::array<double, kJoints> current_{};
    std::array<bool, kJoints> enabled_{};
    std::array<double, kJoints> charge_{};  // A s of effective current since the last step
    std::array<double, kJoints> since_{};   // s: charge_ counted up to here
    std::array<EmulatedBrake, kJoints> brakes_;
    double last_step_time_ = 0.0;
    long last_sync_ = 0;
    Measurement measured_;
};

}  // namespace exo::hal
