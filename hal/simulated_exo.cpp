#include "hal/simulated_exo.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace exo::hal {

SimulatedExo::SimulatedExo(const PlantParams& plant, const SubjectSpec& subject, double dt,
                           std::uint64_t seed, const Vec2& initial_position)
    : sim_(plant, subject, dt, seed), initial_position_(initial_position) {}

SimulatedExo::SimulatedExo(const PlantChoice& plant, double dt, std::uint64_t seed,
                           const Vec2& initial_position)
    : sim_(plant, dt, seed), initial_position_(initial_position) {}

void SimulatedExo::commandBrake(bool engage) noexcept {
    const double delay = engage ? brake_engage_delay_ : brake_release_delay_;
    if (engage ? brake_ == BrakeState::Engaged || brake_ == BrakeState::Engaging
               : brake_ == BrakeState::Released || brake_ == BrakeState::Releasing) {
        return;
    }
    if (delay <= 0.0) {
        sim_.setBrake(engage);
        brake_ = engage ? BrakeState::Engaged : BrakeState::Released;
        return;
    }
    brake_ = engage ? BrakeState::Engaging : BrakeState::Releasing;
    brake_due_ = sim_.time() + delay;
}

void SimulatedExo::updateBrake() noexcept {
    if (brake_ != BrakeState::Releasing && brake_ != BrakeState::Engaging) return;
    if (sim_.time() < brake_due_ - 1e-9) return;
    const bool engage = brake_ == BrakeState::Engaging;
    sim_.setBrake(engage);
    brake_ = engage ? BrakeState::Engaged : BrakeState::Released;
}

void SimulatedExo::engageBrake() noexcept {
    if (state_ == HardwareState::Active) commandBrake(true);
}

void SimulatedExo::configure() {
    sim_.reset(initial_position_, Vec2::Zero());
    sim_.setBrake(true);
    brake_ = BrakeState::Engaged;
    held_torque_.setZero();
    applied_torque_.setZero();
    sampled_once_ = false;
    fault_ = HardwareFault{};
    state_ = HardwareState::Configured;
}

void SimulatedExo::activate() {
    if (state_ != HardwareState::Configured) {
        throw std::runtime_error(
            state_ == HardwareState::Error
                ? "simulated exoskeleton: activate() needs the Configured state, not Error "
                  "(configure() clears the fault first)"
                : "simulated exoskeleton: activate() needs the Configured state");
    }
    state_ = HardwareState::Active;
    commandBrake(false);
}

void SimulatedExo::deactivate() noexcept {
    held_torque_.setZero();
    sim_.setBrake(true);
    brake_ = BrakeState::Engaged;
    if (state_ == HardwareState::Active) state_ = HardwareState::Configured;
}

HwStatus SimulatedExo::read(HardwareReading& out) noexcept {
    if (state_ == HardwareState::Unconfigured) return HwStatus::NotActive;
    if (sampled_once_) applied_torque_ = sim_.step(held_torque_);
    sampled_once_ = true;
    updateBrake();
    const Measurement m = sim_.measure();
    out.time = sim_.time();
    out.q = m.q;
    out.dq = m.dq;
    out.current = Vec2::Zero();
    out.torque_measured = applied_torque_;
    out.statusword = {};
    out.brake = brake_;
    return state_ == HardwareState::Error ? HwStatus::Fault : HwStatus::Ok;
}

HwStatus SimulatedExo::write(const Vec2& torque) noexcept {
    if (state_ == HardwareState::Error) return HwStatus::Fault;
    if (state_ != HardwareState::Active) return HwStatus::NotActive;
    if (!torque.allFinite()) {
        enterSafeState(FaultCode::NonFiniteCommand, "non-finite torque command");
        return HwStatus::Fault;
    }
    held_torque_ = torque;
    return HwStatus::Ok;
}

void SimulatedExo::enterSafeState(FaultCode code, const char* reason) noexcept {
    held_torque_.setZero();
    commandBrake(true);
    if (code == FaultCode::None) {
        if (state_ == HardwareState::Active) state_ = HardwareState::Configured;
        return;
    }
    if (state_ == HardwareState::Error) return;  // the first reason stays
    fault_ = HardwareFault{};
    fault_.code = code;
    fault_.time = sim_.time();
    std::strncpy(fault_.message.data(), reason, fault_.message.size() - 1);
    fault_.message.back() = '\0';
    state_ = HardwareState::Error;
}

}  // namespace exo::hal
