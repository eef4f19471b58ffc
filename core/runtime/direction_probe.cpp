#include "core/runtime/direction_probe.h"

#include <cmath>

namespace exo {

DirectionProbe::DirectionProbe(int joint, const DirectionProbeSettings& settings,
                               double period) noexcept
    : joint_(joint), settings_(settings), period_(period) {}

bool DirectionProbe::step(const HardwareReading& reading, double t, Vec2& torque) noexcept {
    torque.setZero();
    const double dq = reading.dq[joint_];
    if (!probing_) {
        if (reading.brake != BrakeState::Released) return true;  // the enable sequence first
        probing_ = true;
        started_ = t;
        last_dq_ = dq;
    }
    // What the last cycle's torque did to the velocity.
    correlation_ += last_torque_ * (dq - last_dq_);
    energy_ += last_torque_ * last_torque_ * period_;
    last_dq_ = dq;
    const double elapsed = t - started_;
    const double segment = settings_.segment;
    if (elapsed >= 4.0 * segment - 1e-9) {
        done_ = true;
        last_torque_ = 0.0;
        return false;
    }
    const bool pushing_back = elapsed >= segment - 1e-9 && elapsed < 3.0 * segment - 1e-9;
    last_torque_ = pushing_back ? -settings_.torque[joint_] : settings_.torque[joint_];
    torque[joint_] = last_torque_;
    return true;
}

double DirectionProbe::response() const noexcept {
    return energy_ > 0.0 ? correlation_ / energy_ : 0.0;
}

int DirectionProbe::measuredSign() const noexcept {
    const double r = response();
    if (r > settings_.min_response) return 1;
    if (r < -settings_.min_response) return -1;
    return 0;
}

const char* DirectionProbe::failure() const noexcept {
    if (done_ && measuredSign() == 0) {
        return "the direction check saw no motion: is the brake released and the motor "
               "connected?";
    }
    return nullptr;
}

}  // namespace exo
