#include "hal/epos2/emulated_plant.h"

#include <algorithm>

namespace exo::hal {
namespace {

EmulatedDevice deviceAt(const Vec2& posture) {
    EmulatedDevice d;
    d.power_on_posture = posture;
    return d;
}

}  // namespace

EmulatedPlant::EmulatedPlant(const PlantParams& plant, const SubjectSpec& subject, double dt,
                             std::uint64_t seed, const EmulatedDevice& device)
    : params_(plant),
      device_(device),
      sim_(plant, subject, dt, seed),
      brakes_{EmulatedBrake(device.brake_release_delay_s, device.brake_engage_delay_s),
              EmulatedBrake(device.brake_release_delay_s, device.brake_engage_delay_s)} {
    sim_.reset(device.power_on_posture, Vec2::Zero());
    sim_.setBrake(true);
    measured_ = sim_.measure();
}

EmulatedPlant::EmulatedPlant(const PlantParams& plant, const SubjectSpec& subject, double dt,
                             std::uint64_t seed, const Vec2& power_on_posture)
    : EmulatedPlant(plant, subject, dt, seed, deviceAt(power_on_posture)) {}

double EmulatedPlant::effective(int joint) const noexcept {
    if (!enabled_[joint]) return 0.0;
    const double limit = params_.actuators[joint].current_limit;
    return std::clamp(current_[joint], -limit, limit);
}

double EmulatedPlant::appliedCurrent(int joint) const noexcept { return effective(joint); }

double EmulatedPlant::jointTorque(int joint) const noexcept {
    return torquePolarity(joint) * effective(joint) * params_.actuators[joint].torquePerAmp();
}

double EmulatedPlant::motorAngle(int joint) const noexcept {
    return polarity(joint) * params_.actuators[joint].gear_ratio * sim_.position()[joint];
}

double EmulatedPlant::motorVelocity(int joint) const noexcept {
    return polarity(joint) * params_.actuators[joint].gear_ratio * measured_.dq[joint];
}

double EmulatedPlant::lowSwitchAngle(int joint) const noexcept {
    return params_.stops[joint].position_min + device_.joints[joint].low_switch_inset;
}
double EmulatedPlant::highSwitchAngle(int joint) const noexcept {
    return params_.stops[joint].position_max - device_.joints[joint].high_switch_inset;
}
bool EmulatedPlant::lowSwitch(int joint) const noexcept {
    return jointAngle(joint) <= lowSwitchAngle(joint);
}
bool EmulatedPlant::highSwitch(int joint) const noexcept {
    return jointAngle(joint) >= highSwitchAngle(joint);
}

double EmulatedPlant::jointInertia(int joint) const noexcept {
    return sim_.dynamics().inertia(sim_.position())(joint, joint);
}

void EmulatedPlant::accumulate(int joint, double time) noexcept {
    if (time > since_[joint]) {
        charge_[joint] += effective(joint) * (time - since_[joint]);
        since_[joint] = time;
    }
}

void EmulatedPlant::setMotorCurrent(int joint, double amps, double time) noexcept {
    accumulate(joint, time);
    current_[joint] = amps;
}

void EmulatedPlant::setTorqueEnabled(int joint, bool enabled, double time) noexcept {
    accumulate(joint, time);
    enabled_[joint] = enabled;
}

void EmulatedPlant::setBrakeCoil(int joint, bool energised, double time) noexcept {
    brakes_[joint].setCoil(energised, time);
}

void EmulatedPlant::onSync(long sync_index, double time) noexcept {
    if (sync_index <= last_sync_) return;  // the other drive already advanced this period
    const bool first = last_sync_ == 0;
    last_sync_ = sync_index;
    if (!first) {
        const double period = time - last_step_time_;
        Vec2 torque;
        for (int j = 0; j < kJoints; ++j) {
            accumulate(j, time);
            const double amps = period > 1e-12 ? charge_[j] / period : effective(j);
            torque[j] = torquePolarity(j) * amps * params_.actuators[j].torquePerAmp();
            // The brake as it was when the period began.
            sim_.setBrake(j, brakes_[j].engaged(last_step_time_));
        }
        sim_.step(torque);
    }
    for (int j = 0; j < kJoints; ++j) {
        charge_[j] = 0.0;
        since_[j] = std::max(since_[j], time);
        sim_.setBrake(j, brakes_[j].engaged(time));
    }
    last_step_time_ = time;
    measured_ = sim_.measure();
}

}  // namespace exo::hal
