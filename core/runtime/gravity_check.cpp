#include "core/runtime/gravity_check.h"

#include <cmath>

namespace exo {

GravityCheck::GravityCheck(int joint, int expected_sign,
                           const GravityCheckSettings& settings) noexcept
    : joint_(joint), expected_(expected_sign), settings_(settings) {}

bool GravityCheck::step(const HardwareReading& reading, double t, Vec2& torque) noexcept {
    torque.setZero();
    if (!released_) {
        if (reading.brake != BrakeState::Released) return true;
        released_ = true;
        released_at_ = t;
        start_q_ = reading.q[joint_];
        return true;
    }
    motion_ = reading.q[joint_] - start_q_;
    return t - released_at_ < settings_.duration - 1e-9;
}

int GravityCheck::agreement() const noexcept {
    if (std::fabs(motion_) < settings_.min_motion) return 0;
    return (motion_ > 0.0) == (expected_ > 0) ? 1 : -1;
}

}  // namespace exo
