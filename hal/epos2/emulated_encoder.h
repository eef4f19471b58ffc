#pragma once
// The drive's incremental encoder: quadrature counts of the motor's angle, fixed edges on
// the disc (a count boundary every 2 pi / counts_per_turn of motor angle from angle 0),
// counted from wherever the motor was at power-on, and an index pulse once a turn at a
// fixed angle. The drive re-references the count at the end of a homing.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace exo::hal {

class EmulatedEncoder {
  public:
    EmulatedEncoder(double counts_per_turn, double index_angle) noexcept
        : per_rad_(counts_per_turn / (2.0 * std::numbers::pi)), index_(index_angle) {}

    // Counting starts: this angle reads 0.
    void powerOn(double motor_angle) noexcept { zero_ = raw(motor_angle); }
    // From now on `index_motor_angle` (an index pulse's angle) reads `value`.
    void reference(double index_motor_angle, std::int32_t value) noexcept {
        zero_ = raw(index_motor_angle) - value;
    }
    // A disturbance of the count (the encoder-jump fault).
    void jump(std::int64_t counts) noexcept { zero_ -= counts; }

    std::int32_t counts(double motor_angle) const noexcept {
        return static_cast<std::int32_t>(raw(motor_angle) - zero_);
    }
    double countsPerRadian() const noexcept { return per_rad_; }

    // The first index pulse passed moving from `from` to `to` (motor angles, rad), in
    // the direction of the motion: true and its angle in `at`.
    bool indexBetween(double from, double to, double& at) const noexcept {
        constexpr double turn = 2.0 * std::numbers::pi;
        if (to > from) {
            at = index_ + turn * (std::floor((from - index_) / turn) + 1.0);
            return at <= to;
        }
        if (to < from) {
            at = index_ + turn * (std::ceil((from - index_) / turn) - 1.0);
            return at >= to;
        }
        return false;
    }

  private:
    std::int64_t raw(double motor_angle) const noexcept {
        return static_cast<std::int64_t>(std::floor(motor_angle * per_rad_));
    }

    double per_rad_;
    double index_;
    std::int64_t zero_ = 0;
};

}  // namespace exo::hal
